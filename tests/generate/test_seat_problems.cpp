// Seat problems with known answers (seat.md, SE-4): a foam cushion under three masses through a
// rigid plate against the curve's dead-load solution in both solvers; a rigid box on the full
// seat pan read through the pressure mat; a tilted seat pan under a rigid block with friction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "seatfe/measure/pressure_metrics.hpp"
#include "seatfe/measure/support_forces.hpp"
#include "seatfe/measure/tissue_roi.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "seatfe/study/seat_frame.hpp"
#include "support/block_model.hpp"
#include "support/foam_dead_load.hpp"
#include "support/seat_model.hpp"

using namespace seatfe;

namespace {

constexpr double kG = 9810.0;  // mm/s^2

/// A 200 x 200 x 50 mm seat-pan cushion (16 x 16 x 4 hexahedra, the seat's foam)
/// with a rigid plate of `kg` on it, free to move only vertically. The plate overhangs the
/// 200 x 200 mm loaded area by 10 mm on every side (220 x 220 x 10 mm, 5 x 5 elements, its nodes
/// off the foam's): flush edges put the foam's edge nodes on the plate's edge, where the
/// quasi-static solve cut back to a standstill (edge nodes slipping in and out of contact). Its
/// weight comes as a nodal load on the plate (the foam itself weightless, so the closed form is
/// exact).
struct ThreeMass {
  Model model;
  generate::Seat seat;
  double force_n;
};

ThreeMass three_mass(double kg, bool quasi_static) {
  ThreeMass p;
  p.force_n = kg * 9.81;
  // a rough loading plate (mu 0.5): with the seat pan's 0.1 the foam's edge nodes, lightly
  // loaded, slipped in and out of the friction limit and the quasi-static steps cut back to a
  // standstill at 40 kg
  generate::SeatSpec spec = test::seat_pan_only(0.0, 200.0, 200.0, 12.5, 0.5);
  p.seat = generate::add_seat(p.model, spec);
  Model& m = p.model;
  const BoxGrid g = test::add_rigid_box(m, 1, kg * 1e-3, Vec3(-10, -110, 0), Vec3::UnitX(),
                                        Vec3::UnitZ(), Vec3(220, 220, 10), {5, 5, 1}, 4, 7);
  generate::attach_body(m, p.seat, {{SurfaceRef::Kind::Part, 1}, 0});
  Curve c;
  c.id = 1;
  if (quasi_static) {
    c.a = {0.0, 1.0};
    c.o = {0.0, 1.0};
    m.controls.end_time = 1.0;
  } else {
    // ramped over 0.5 s and held to 1.5 s with critical mass damping for the final state,
    // c = 2 omega, omega^2 = (d tau / d eps) A / (h m): the foam loads monotonically and stays
    // on its loading curve (with HU 0.65 an overshoot would leave it on an unloading branch)
    c.a = {0.0, 0.5, 10.0};
    c.o = {0.0, 1.0, 1.0};
    m.controls.end_time = 1.5;
    Curve foam = test::shipped_foam_curve();
    foam.sfo = 1.15;
    const double eps = test::inverse_curve(foam, p.force_n / (200.0 * 200.0));
    const double slope = foam.slope(eps);
    m.controls.damping = 2.0 * std::sqrt(slope * 200.0 * 200.0 / (50.0 * kg * 1e-3));
  }
  m.curves.push_back(c);
  const auto top = g.face(2, 1);
  for (int n : top) m.nodal_loads.push_back({0, {n}, 3, 1, -p.force_n / double(top.size())});
  return p;
}

/// Mean downward displacement of the cushion's top nodes, mm.
double top_compression(const ThreeMass& p, const std::vector<double>& u) {
  const SegmentSet* ss = p.model.find_segment_set(p.seat.cushions[0].top_segment_set);
  std::set<int> nodes;
  for (const auto& s : ss->segments) nodes.insert(s.begin(), s.end());
  double sum = 0.0;
  for (int n : nodes) sum += -u[3 * std::size_t(n) + 2];
  return sum / double(nodes.size());
}

TEST(SeatProblems, FoamCushionUnderThreeMassesMatchesTheDeadLoadSolution) {
  const Curve curve = [] {
    Curve c = test::shipped_foam_curve();
    c.sfo = 1.15;
    return c;
  }();
  for (double kg : {10.0, 20.0, 40.0}) {
    const double eps = test::inverse_curve(curve, kg * 9.81 / (200.0 * 200.0));  // tau = m g / A
    for (bool qs : {true, false}) {
      const ThreeMass p = three_mass(kg, qs);
      double d = 0.0;
      if (qs) {
        solve::QuasiStaticSolver s(p.model);
        const auto r = s.run();
        ASSERT_TRUE(r.ok) << r.error;
        d = top_compression(p, s.displacement());
      } else {
        solve::ExplicitSolver s(p.model);
        const auto r = s.run();
        ASSERT_TRUE(r.ok) << r.error;
        d = top_compression(p, s.displacement());
      }
      std::printf("%s %4.0f kg: compression %.3f mm, dead-load solution %.3f mm (%+.2f %%)\n",
                  qs ? "quasi-static" : "explicit    ", kg, d, 50.0 * eps,
                  100.0 * (d / (50.0 * eps) - 1.0));
      EXPECT_NEAR(d, 50.0 * eps, 0.02 * 50.0 * eps) << kg << " kg, " << (qs ? "QS" : "explicit");
    }
  }
}

/// The seat pan's side of interface `id`'s loads (the cushion is the master side).
const contact::SurfaceLoad* cushion_load(const std::vector<contact::SurfaceLoad>& loads, Id id) {
  for (const auto& L : loads)
    if (L.interface_id == id && L.side == "master") return &L;
  return nullptr;
}

TEST(SeatProblems, RigidBoxOnTheSeatPanReadThroughTheMat) {
  // the full seat pan (609.6 x 609.6 x 50 mm, 48 x 48 x 4) under a rigid 10 kg box with a
  // 203.2 x 254 mm flat bottom (16 x 20 sensors), offset half a sensor so its edges fall
  // inside sensor cells, free to move vertically, under gravity. Explicit, with gravity ramped
  // over 0.5 s and critical mass damping for the settled state (omega^2 = (d tau / d eps) A /
  // (h m), as the three-mass problem): the quasi-static solve of this problem cut back to a
  // standstill at 15 % of the load with a third of the contact nodes slipping at the box's
  // edges, where the foam surface turns (contact.md, CT-11)
  const double kg = 10.0, W = kg * 9.81, lx = 203.2, ly = 254.0;
  generate::SeatSpec spec = test::seat_pan_only(0.0, 609.6, 609.6, 12.7, 0.1);
  Model m;
  const generate::Seat seat = generate::add_seat(m, spec);
  test::add_rigid_box(m, 1, kg * 1e-3, Vec3(16.5 * 12.7, -127.0 + 6.35, 0), Vec3::UnitX(),
                      Vec3::UnitZ(), Vec3(lx, ly, 50), {5, 6, 1}, 4, 7);
  const auto links = generate::attach_body(m, seat, {{SurfaceRef::Kind::Part, 1}, 0});
  Curve c;
  c.id = 1;
  c.a = {0.0, 0.5, 10.0};
  c.o = {0.0, 1.0, 1.0};
  m.curves.push_back(c);
  m.body_loads.push_back({2, 1, kG});  // gravity -z
  m.controls.end_time = 1.5;
  Curve foam = test::shipped_foam_curve();
  foam.sfo = 1.15;
  const double slope = foam.slope(test::inverse_curve(foam, W / (lx * ly)));
  m.controls.damping = 2.0 * std::sqrt(slope * lx * ly / (50.0 * kg * 1e-3));
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  const auto f = measure::seat_forces(r.contacts, links, seat.tilts(), W);
  EXPECT_NEAR(f.sum_fz, 0.0, 0.005 * W);  // the seat pan carries the box's weight
  EXPECT_NEAR(f.sp.g.fx, 0.0, 1e-3 * W);
  const auto loads = ex.contact()->surface_loads();
  const contact::SurfaceLoad* L = cushion_load(loads, links[0].id);
  ASSERT_NE(L, nullptr);
  const auto map = measure::pressure_map(seat.cushions[0].mat, *L, m.coords);
  const auto pm = measure::pressure_metrics(map);
  const double a = 12.7 * 12.7, A = lx * ly;
  // the footprint covers 17 x 21 cells in part (16 x 20 in whole): CA within one row of
  // sensors around it
  const double ring = 2.0 * (17 + 21) * a + 4.0 * a;
  std::printf(
      "box: Sum_Fz %.3f N (W %.2f N), CA %.0f mm^2 (footprint %.0f), PP %.2f kPa, "
      "MP %.2f kPa (W / A %.2f kPa), map force %.2f N\n",
      f.sum_fz, W, pm.ca_mm2, A, pm.pp_kpa, pm.mp_kpa, W / A * 1e3, pm.force_n);
  EXPECT_GE(pm.ca_mm2, A - ring);
  EXPECT_LE(pm.ca_mm2, 17 * 21 * a + ring);
  // the map carries the weight: all of it over every sensor, nearly all above the threshold
  // (the ring of sensors around the footprint gets shares of the edge nodes' forces)
  EXPECT_NEAR(map.force(), W, 0.005 * W);
  EXPECT_GT(pm.force_n, 0.95 * W);
  // MP is the loaded sensors' force over CA, near the weight over the footprint (CA exceeds
  // the footprint by the partly loaded ring)
  EXPECT_NEAR(pm.mp_kpa * pm.ca_mm2 * 1e-3, pm.force_n, 1e-9 * W);
  EXPECT_NEAR(pm.mp_kpa, W / A * 1e3, 0.25 * W / A * 1e3);
  EXPECT_GT(pm.pp_kpa, pm.mp_kpa);
  EXPECT_LT(pm.pp_kpa, 3.0 * W / A * 1e3);
  // the same through the seat's frame, with the experiment's field names
  const auto frame =
      study::seat_frame({&seat, &links, ex.contact(), &m.coords, W, "box", "t1", r.time});
  EXPECT_DOUBLE_EQ(*frame.get("CA_SP_mm2"), pm.ca_mm2);
  EXPECT_DOUBLE_EQ(*frame.get("PP_SP_kPa"), pm.pp_kpa);
  EXPECT_NEAR(*frame.get("P_I_pct") + *frame.get("P_II_pct") + *frame.get("P_III_pct") +
                  *frame.get("P_IV_pct"),
              100.0, 1e-9);
  EXPECT_DOUBLE_EQ(*frame.get("Sum_Fz"), f.sum_fz);
  EXPECT_EQ(frame.maps.at("SP").kpa, map.kpa);
}

/// A 24 x 24 cushion tilted by 15 degrees under a rigid 1 kg block (101.6 x 101.6 x 25 mm)
/// resting on its middle, free in the sagittal plane (x and z, no rotation).
struct TiltedSeat {
  Model model;
  generate::Seat seat;
  std::vector<measure::SupportLink> links;
  double W = 9.81;
};

TiltedSeat tilted(double mu) {
  TiltedSeat p;
  p.seat = generate::add_seat(p.model, test::seat_pan_only(15.0, 304.8, 304.8, 12.7, mu));
  const generate::Cushion& cu = p.seat.cushions[0];
  const Vec3 origin = 101.6 * cu.ex - 50.8 * Vec3::UnitY();
  test::add_rigid_box(p.model, 1, 1e-3, origin, cu.ex, cu.ez, Vec3(101.6, 101.6, 25), {4, 4, 1}, 2,
                      7);
  p.links = generate::attach_body(p.model, p.seat, {{SurfaceRef::Kind::Part, 1}, 0});
  return p;
}

/// Gravity on the tilted seat in two parts: the part normal to the pan settles by dynamic
/// relaxation (base accelerations a = -g: g cos t e_z,L), then the part along the pan (g sin t
/// e_x,L) comes on over 10 ms, as in the incline problem (contact tests).
void tilted_gravity(TiltedSeat& p, double end_time) {
  const double t = 15.0 * M_PI / 180.0;
  const generate::Cushion& cu = p.seat.cushions[0];
  Curve normal, slope;
  normal.id = 1;
  normal.sidr = 2;
  normal.a = {0.0, 1e6};
  normal.o = {1.0, 1.0};
  slope.id = 2;
  slope.a = {0.0, 0.01, 1e6};
  slope.o = {0.0, 1.0, 1.0};
  p.model.curves.push_back(normal);  // ids 1 and 2; the seat's curves are numbered from 9000
  p.model.curves.push_back(slope);
  for (int d : {0, 2}) {
    p.model.body_loads.push_back({d, 1, kG * std::cos(t) * cu.ez[d]});
    p.model.body_loads.push_back({d, 2, kG * std::sin(t) * cu.ex[d]});
  }
  p.model.controls.dynamic_relaxation = true;
  p.model.controls.dr_tolerance = 1e-4;
  p.model.controls.end_time = end_time;
}

TEST(SeatProblems, TiltedSeatPanBlockSticksWhenTanBelowMu) {
  // tan 15 = 0.268 < 0.4: the block stays; the seat pan carries the weight, which the
  // transforms split into -W sin t along the pan and -W cos t normal to it. Explicit, the
  // along-pan part held 0.2 s with mass damping (50 /s) so the foam's shear springs settle
  // (the quasi-static solve of this problem cut back to a standstill, quasi_static.md QS-8).
  // With 30 /s the block still rocked at 0.2 s: G fx -0.09 or -0.13 N (1 % of W) depending
  // on round-off in the foam's eigenvectors (Eigen's closed form or the Jacobi lanes); with
  // 50 /s 0.0006 and 0.008 N.
  TiltedSeat p = tilted(0.4);
  tilted_gravity(p, 0.2);
  p.model.controls.damping = 50.0;
  solve::ExplicitSolver ex(p.model);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  const auto f = measure::seat_forces(r.contacts, p.links, p.seat.tilts(), p.W);
  const double t = 15.0 * M_PI / 180.0;
  std::printf("stick: G (%.4f, %.4f) N, L (%.4f, %.4f) N, -W(sin, cos) = (%.4f, %.4f)\n", f.sp.g.fx,
              f.sp.g.fz, f.sp.l.fx, f.sp.l.fz, -p.W * std::sin(t), -p.W * std::cos(t));
  EXPECT_NEAR(f.sp.g.fx, 0.0, 0.01 * p.W);
  EXPECT_NEAR(f.sp.g.fz, -p.W, 0.01 * p.W);
  EXPECT_NEAR(f.sp.l.fx, -p.W * std::sin(t), 0.01 * p.W);
  EXPECT_NEAR(f.sp.l.fz, -p.W * std::cos(t), 0.01 * p.W);
  EXPECT_EQ(r.contacts[0].sliding_nodes, 0);
  // at rest: the block's speed along the pan under 1 mm/s (sliding reaches 80 mm/s by 50 ms)
  EXPECT_LT(std::abs(ex.rigid_bodies()[0].vc.dot(p.seat.cushions[0].ex)), 1.0);
}

TEST(SeatProblems, TiltedSeatPanBlockSlidesWhenTanAboveMu) {
  // tan 15 = 0.268 > 0.1. Quasi-static: no equilibrium, and the solver says so. Explicit: the
  // normal part of gravity settles by dynamic relaxation, then the part along the pan comes on
  // (ramped over 10 ms) and the block slides with the friction at its limit, F_x,L / F_z,L = mu
  const double t = 15.0 * M_PI / 180.0, mu = 0.1;
  {
    TiltedSeat p = tilted(mu);
    Curve c;
    c.id = 1;
    c.a = {0.0, 1.0};
    c.o = {0.0, 1.0};
    p.model.curves.push_back(c);
    p.model.body_loads.push_back({2, 1, kG});
    p.model.controls.end_time = 1.0;
    solve::QuasiStaticOptions o;
    o.max_cutbacks = 3;
    solve::QuasiStaticSolver qs(p.model, o);
    const auto r = qs.run();
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.error.find("sliding at the friction limit"), std::string::npos) << r.error;
  }
  // the seat pan's local forces averaged over the output states of the run's last 40 ms: the
  // sliding block still rocks on the foam, so one instant's normal force is off W cos t by a
  // few per cent either way (and by a different amount in each build)
  struct Average : solve::Observer {
    const solve::ExplicitSolver* ex = nullptr;
    const TiltedSeat* p = nullptr;
    double from = 0.0, fx = 0.0, fz = 0.0;
    int n = 0;
    void output(const solve::StateView& sv) override {
      if (sv.time < from) return;
      const auto f =
          measure::seat_forces(ex->contact()->results(), p->links, p->seat.tilts(), p->W);
      fx += f.sp.l.fx, fz += f.sp.l.fz, ++n;
    }
  };
  double v[2];
  for (int k = 0; k < 2; ++k) {
    TiltedSeat p = tilted(mu);
    const generate::Cushion& cu = p.seat.cushions[0];
    tilted_gravity(p, 0.05 * (k + 1));
    p.model.controls.output_interval = 1e-3;
    solve::ExplicitSolver ex(p.model);
    Average avg;
    avg.ex = &ex;
    avg.p = &p;
    avg.from = 0.06;
    const auto r = ex.run(&avg);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GT(r.contacts[0].sliding_nodes, 0);
    v[k] = -ex.rigid_bodies()[0].vc.dot(cu.ex);  // down the pan
    if (k == 1) {
      ASSERT_GE(avg.n, 30) << "the output states of the last 40 ms were averaged";
      const double fx = avg.fx / avg.n, fz = avg.fz / avg.n;
      std::printf("slide: L (%.4f, %.4f) N over %d states, ratio %.4f\n", fx, fz, avg.n, fx / fz);
      // the block drags the pan down-slope (-x_L) with mu times the normal force
      EXPECT_NEAR(fx / fz, mu, 0.1 * mu);
      EXPECT_NEAR(fz, -p.W * std::cos(t), 0.01 * p.W);
    }
  }
  const double a =
      9810.0 * (std::sin(t) - mu * std::cos(t));  // docs/reference/physics.md, block on incline
  std::printf("slide: acceleration %.1f mm/s^2, closed form %.1f\n", (v[1] - v[0]) / 0.05, a);
  EXPECT_NEAR((v[1] - v[0]) / 0.05, a, 0.1 * a);
}

TEST(SeatProblems, TissueUnderAFlatBonePressedOntoTheSeat) {
  // a 100 x 100 x 40 mm Neo-Hookean flesh slab bonded under a rigid flat "bone" plate, the bone
  // pushed 10 mm down onto a frictionless rigid floor (quasi-static): inside the 20 and 50 mm
  // cylinders the tissue is 40 mm before and 40 - 10 mm after loading (less the floor's
  // penalty penetration); with a flat bone the volume figure R equals the thickness figure
  Model m;
  m.sections.push_back({1, 2, 0.1});
  m.materials.push_back({1, "flesh", 1e-9, NeoHookean::from_moduli(0.003, 0.05)});
  m.materials.push_back({2, "bone", 1e-9, RigidMaterial{1.0, 0.3, 1, 4, 7}});
  m.parts.push_back({1, "flesh", 1, 1});
  m.parts.push_back({2, "bone", 1, 2});
  BoxSpec f;
  f.origin = Vec3(-50, -50, 0);
  f.size = Vec3(100, 100, 40);
  f.divisions = {10, 10, 4};
  add_box(m, f);
  BoxSpec b = f;
  b.origin = Vec3(-50, -50, 40);
  b.size = Vec3(100, 100, 10);
  b.divisions = {10, 10, 1};
  b.part_id = 2;
  b.first_node_id = 10000;
  b.first_element_id = 10000;
  add_box(m, b);
  test::merge_coincident_nodes(m);
  RigidWall w;
  w.id = 1;
  w.tail = Vec3::Zero();
  w.head = Vec3::UnitZ();
  m.rigid_walls.push_back(w);
  Curve c;
  c.id = 1;
  c.a = {0.0, 1.0};
  c.o = {0.0, -10.0};
  m.curves.push_back(c);
  m.rigid_motions.push_back({2, 3, 2, 1, 1.0});  // bone centre z follows the curve
  m.controls.end_time = 1.0;
  solve::QuasiStaticSolver qs(m);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  const std::vector<double> zero(3 * m.num_nodes(), 0.0);
  const auto& u = qs.displacement();
  const double pen = r.contacts.at(0).max_penetration;
  for (double d : {20.0, 50.0}) {
    const measure::Cylinder roi{0.0, 0.0, d};
    const auto before = measure::measure_tissue(measure::boundary_triangles(m, {1}, &zero),
                                                measure::boundary_triangles(m, {2}, &zero), roi);
    const auto after = measure::measure_tissue(measure::boundary_triangles(m, {1}, &u),
                                               measure::boundary_triangles(m, {2}, &u), roi);
    const auto ch = measure::tissue_change(before, after);
    std::printf(
        "tissue ROI %.0f: T %.3f -> %.3f mm, R %.2f %%, R_t %.2f %% (floor penetration "
        "%.3f mm)\n",
        d, before.mean_thickness_mm, after.mean_thickness_mm, ch.r_volume_pct, ch.r_thickness_pct,
        pen);
    EXPECT_NEAR(before.mean_thickness_mm, 40.0, 1e-9);
    EXPECT_NEAR(after.mean_thickness_mm, 30.0, pen + 1e-6);
    EXPECT_NEAR(ch.r_volume_pct, ch.r_thickness_pct, 1e-6);
    EXPECT_NEAR(ch.r_thickness_pct, 25.0, 100.0 * (pen + 1e-6) / 40.0);
  }
}

}  // namespace
