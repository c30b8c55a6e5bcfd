// Contact problems with known answers (docs/reference/physics.md, "Problems with known answers"): a
// flat punch carrying a uniform pressure across non-matching meshes, a block on an incline (stick
// and slide, explicit and quasi-static), the tiebreak-like sliding interface, and Hertz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

/// Two blocks of different stiffness stacked with non-matching meshes (4x4 under 3x3), quarter
/// symmetry, a uniform pressure p on the top: both are in uniaxial stress and the contact
/// pressure is p everywhere (frictionless, so they may expand differently).
struct Stack {
  Model m;
  BoxGrid lower, upper;
  double p = 0.01;  // MPa
};

Stack stacked_blocks(bool tiebreak = false, int upper_div = 3) {
  Stack s;
  Model& m = s.m;
  m.sections.push_back({1, 1, 0.1});
  m.materials.push_back({1, "soft", 1e-9, NeoHookean::from_moduli(0.4, 1.0)});
  m.materials.push_back({2, "stiff", 1e-9, NeoHookean::from_moduli(1.2, 3.0)});
  m.parts.push_back({1, "lower", 1, 1});
  m.parts.push_back({2, "upper", 1, 2});
  BoxSpec lo;
  lo.origin = Vec3(0, 0, -5);
  lo.size = Vec3(10, 10, 5);
  lo.divisions = {4, 4, 2};
  s.lower = add_box(m, lo);
  BoxSpec up;
  up.origin = Vec3(0, 0, 0);
  up.size = Vec3(10, 10, 5);
  up.divisions = {upper_div, upper_div, 2};
  up.part_id = 2;
  up.first_node_id = 1000;
  up.first_element_id = 1000;
  s.upper = add_box(m, up);
  for (const BoxGrid* g : {&s.lower, &s.upper}) {
    m.spcs.push_back({0, g->face(0, 0), {true, false, false}});  // symmetry planes
    m.spcs.push_back({0, g->face(1, 0), {false, true, false}});
  }
  m.spcs.push_back({0, s.lower.face(2, 0), {false, false, true}});
  // consistent nodal forces of a uniform pressure on the top face
  const int n = upper_div;
  const double h = 10.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n ? 0.5 : 1.0) * (j == 0 || j == n ? 0.5 : 1.0);
      m.nodal_loads.push_back({0, {s.upper.node(i, j, 2)}, 3, 0, -s.p * w * h * h});
    }
  ContactInterface ci;
  ci.id = 7;
  ci.slave = {SurfaceRef::Kind::Part, 2};
  ci.master = {SurfaceRef::Kind::Part, 1};
  ci.tiebreak = tiebreak;
  m.contacts.push_back(ci);
  return s;
}

/// Interface nodes away from the free edges (x, y = 10): their pressures.
std::vector<double> interior_pressures(const Stack& s, const contact::ContactSystem& cs) {
  std::vector<double> p;
  for (const auto& L : cs.surface_loads()) {
    const auto& S = *L.surface;
    for (std::size_t i = 0; i < S.nodes.size(); ++i) {
      const Vec3 X = s.m.coords[S.nodes[i]];
      if (std::abs(X.z()) < 1e-9 && X.x() < 7.0 && X.y() < 7.0) p.push_back(L.node_pressure[i]);
      if (std::getenv("SEATFE_PRINT") && std::abs(X.z()) < 1e-9)
        std::printf("%s node %ld X %g %g f %g %g %g A %g p %g\n", L.side.c_str(),
                    (long)s.m.node_ids[S.nodes[i]], X.x(), X.y(), L.node_force[3 * i],
                    L.node_force[3 * i + 1], L.node_force[3 * i + 2], S.node_area[i],
                    L.node_pressure[i]);
    }
  }
  return p;
}

// with the factorisation and with the multigrid GMRES (QS-3g; the contact tangent comes as its
// lower triangle)
TEST(FlatPunch, UniformPressureOnMatchingMeshes) {
  for (auto kind : {solve::LinearSolverKind::Direct, solve::LinearSolverKind::Iterative}) {
    Stack s = stacked_blocks(false, 4);
    solve::QuasiStaticOptions o;
    o.linear_solver = kind;
    solve::QuasiStaticSolver qs(s.m, o);
    const auto r = qs.run();
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.contacts.size(), 1u);
    // the resultant: p times the area, on the upper (slave) block upward
    EXPECT_NEAR(r.contacts[0].force_on_slave.z(), s.p * 100.0, 1e-5 * s.p * 100.0);
    EXPECT_NEAR(r.contacts[0].force_on_master.z(), -s.p * 100.0, 1e-5 * s.p * 100.0);
    const auto p = interior_pressures(s, *qs.contact());
    EXPECT_GE(p.size(), 18u);
    for (double v : p) EXPECT_NEAR(v, s.p, 0.01 * s.p);
  }
}

// the automatic choice (QS-3h) with contact: the flops limit does not apply (measured on the
// block alone), the memory limit does, and the memory-chosen multigrid keeps the pressure
TEST(FlatPunch, AutomaticChoiceWithContactGoesByMemoryAlone) {
  Stack s = stacked_blocks(false, 4);
  solve::QuasiStaticOptions o;
  o.direct_flops_per_equation = 1.0;
  {
    solve::QuasiStaticSolver qs(s.m, o);
    EXPECT_EQ(qs.linear_solver(), solve::LinearSolverKind::Direct) << qs.linear_solver_choice();
    EXPECT_NE(qs.linear_solver_choice().find("none with contact"), std::string::npos);
  }
  o.direct_memory_fraction = 1e-12;
  solve::QuasiStaticSolver qs(s.m, o);
  EXPECT_EQ(qs.linear_solver(), solve::LinearSolverKind::Iterative) << qs.linear_solver_choice();
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.contacts[0].force_on_slave.z(), s.p * 100.0, 1e-5 * s.p * 100.0);
}

// Node-to-segment penalty contact does not pass the contact patch test on non-matching meshes:
// the resultant is exact but nodal pressures scatter (measured up to 60 % here; a mortar
// formulation is the cure, docs/theory/contact.md CT-8). The resultant and the mean are tested.
TEST(FlatPunch, ResultantAcrossNonMatchingMeshes) {
  Stack s = stacked_blocks(false, 3);
  solve::QuasiStaticOptions o;
  o.tolerance = 1e-4;  // edge nodes switching in and out stall Newton below this
  solve::QuasiStaticSolver qs(s.m, o);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.contacts[0].force_on_slave.z(), s.p * 100.0, 1e-3 * s.p * 100.0);
  for (const auto& L : qs.contact()->surface_loads()) {  // each surface carries p A
    double fz = 0.0;
    for (std::size_t i = 0; i < L.surface->nodes.size(); ++i) fz += L.node_force[3 * i + 2];
    EXPECT_NEAR(std::abs(fz), s.p * 100.0, 1e-3 * s.p * 100.0) << L.side;
  }
}

TEST(SlidingInterface, TiedBlockSlidesFreelyAndNeverSeparates) {
  Stack s = stacked_blocks(true);
  Model& m = s.m;
  // lift instead of press, and drag one top edge sideways by 1 mm: a frictionless tied
  // interface carries the tension and no shear
  for (auto& l : m.nodal_loads) l.sf = -l.sf;
  test::add_constant_curve(m, 9, 1.0, 0);
  m.spcs.erase(m.spcs.begin() + 2);  // upper block free in x: it is dragged instead
  std::vector<int> edge;
  for (int j = 0; j <= 3; ++j) edge.push_back(s.upper.node(0, j, 2));
  m.motions.push_back({0, edge, 1, PrescribedMotion::Kind::Displacement, 9, 1.0});
  solve::QuasiStaticSolver qs(m);
  const auto r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  // no separation: the interface carries the lift p A (downward on the upper block)
  EXPECT_NEAR(r.contacts[0].force_on_slave.z(), -s.p * 100.0, 1e-5);
  // and no shear: the drag needs (almost) no force
  double drag = 0.0;
  for (const auto& rr : r.reactions)
    if (rr.kind == "prescribed_motion") drag += rr.force.x();
  // (the nodes that slid past the lower block's edge hang on it: under 1 % of the lift)
  EXPECT_LT(std::abs(drag), 1e-2 * s.p * 100.0);
  EXPECT_LT(std::abs(r.contacts[0].force_on_slave.x()), 1e-2 * s.p * 100.0);
  // it slid: every bottom node moved about 1 mm (the edge hanging past the lower block tilts
  // the block a little)
  const auto& u = qs.displacement();
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) EXPECT_NEAR(u[3 * s.upper.node(i, j, 0)], 1.0, 0.05);
  EXPECT_LT(r.contacts[0].max_penetration, 0.01);  // gap held (penalty: F / k)
}

/// A small stiff block on the plane z = 0 (a rigid wall with friction mu) under gravity tilted
/// by angle t: equivalent to a block on an incline. Explicit: the normal part settles by
/// dynamic relaxation, then the down-slope part comes on at once. Quasi-static: both ramp.
Model incline(double t_deg, double mu, bool quasi_static) {
  BoxSpec s;
  s.size = Vec3(10, 10, 10);
  s.divisions = {2, 2, 2};
  Model m = test::box_model(s, NeoHookean::from_moduli(10.0, 25.0), 1e-6);
  RigidWall w;
  w.id = 1;
  w.tail = Vec3::Zero();
  w.head = Vec3::UnitZ();
  w.friction = mu;
  m.rigid_walls.push_back(w);
  const double t = t_deg * M_PI / 180.0, g = 9810.0;
  Curve normal, slope;
  normal.id = 1;
  slope.id = 2;
  if (quasi_static) {
    normal.a = slope.a = {0.0, 1.0};
    normal.o = slope.o = {0.0, 1.0};
  } else {
    normal.sidr = 2;  // in the relaxation and the transient
    normal.a = {0.0, 1e6};
    normal.o = {1.0, 1.0};
    // zero during the relaxation, then ramped over 10 ms: a step load would overshoot the
    // static friction demand twice over while the elastic slip springs respond
    slope.a = {0.0, 0.01, 1e6};
    slope.o = {0.0, 1.0, 1.0};
    m.controls.dynamic_relaxation = true;
    m.controls.dr_tolerance = 1e-4;
  }
  m.curves = {normal, slope};
  // body loads are base accelerations: f = -m a, so a = -g (sin t, 0, -cos t) pushes down-slope
  m.body_loads.push_back({0, 2, -g * std::sin(t)});
  m.body_loads.push_back({2, 1, g * std::cos(t)});
  m.spcs.push_back({0, {0}, {false, true, false}});  // y is not loaded: remove its rigid mode
  m.controls.end_time = quasi_static ? 1.0 : 0.1;
  return m;
}

double mean_x(const Model& m, const std::vector<double>& u) {
  double s = 0.0;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) s += u[3 * i];
  return s / m.num_nodes();
}

/// Momentum along x over the mass: the rigid-body velocity, unaffected by elastic vibration.
double velocity_x(const solve::ExplicitSolver& ex) {
  double P = 0.0, M = 0.0;
  for (std::size_t i = 0; i < ex.lumped_mass().size(); ++i) {
    P += ex.lumped_mass()[i] * ex.velocity()[3 * i];
    M += ex.lumped_mass()[i];
  }
  return P / M;
}

TEST(Incline, ExplicitSticksBelowTheFrictionAngle) {
  // tan 10 = 0.176 < 0.3 (at 15 degrees the stiffer edge nodes of the wall contact micro-slip
  // 0.4 mm: the tangential load follows the penalty stiffness, not the normal load, CT-5)
  const Model m = incline(10.0, 0.3, false);
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  // elastic slip of the penalty springs only (about m g sin t / sum k_t = 0.2 mm with the
  // SOFT = 1 wall stiffness; sliding would travel about 8 mm here)
  EXPECT_LT(std::abs(mean_x(m, ex.displacement())), 0.5);
  // mm/s: the elastic slip springs ring (no damping); sliding at 30 degrees reaches 200 mm/s
  EXPECT_LT(std::abs(velocity_x(ex)), 20.0);
  EXPECT_EQ(r.contacts[0].sliding_nodes, 0);
}

// The rigid wall by the constraint method (RWPNAL 0, CT-12) against the penalty (RWPNAL -1)
// at 15 degrees (tan 0.27 < 0.3), under mass damping: both carry the weight (the constraint's
// force must not lose the damping factor: it read 12 % low at D = 800 /s before), nothing is
// behind the constraint wall after a cycle, the penalty wall is penetrated, and the block
// sticks. Measured: slip 0.018 mm (constraint; a few edge nodes micro-slip, where
// per-node Coulomb says so) against 0.16 mm (penalty: the tangential load follows the spring
// stiffness); sliding would travel about 8 mm.
TEST(Incline, ExplicitConstraintAndPenaltyWallsBothHoldTheBlock) {
  const double W = 1e-6 * 1000.0 * 9810.0;  // m g, m = rho V
  double slip[2], pen[2];
  for (int k = 0; k < 2; ++k) {
    Model m = incline(15.0, 0.3, false);
    m.controls.contact_rwpnal = k == 0 ? 0.0 : -1.0;
    m.controls.damping = 200.0;  // the block's vibration damped out by the end
    solve::ExplicitSolver ex(m);
    const auto r = ex.run();
    ASSERT_TRUE(r.ok) << r.error;
    slip[k] = std::abs(mean_x(m, ex.displacement()));
    pen[k] = r.contacts[0].max_penetration;
    EXPECT_NEAR(r.contacts[0].force_on_master.norm(), W, 0.002 * W) << "RWPNAL " << k;
    EXPECT_LT(std::abs(velocity_x(ex)), 1.0) << "RWPNAL " << k;
    double zmin = 1e9;
    for (std::size_t i = 0; i < m.num_nodes(); ++i)
      zmin = std::min(zmin, m.coords[i].z() + ex.displacement()[3 * i + 2]);
    if (k == 0) {
      EXPECT_GE(zmin, -1e-12) << "a node left behind the wall";
    } else {
      EXPECT_LT(zmin, -1e-6) << "a penalty wall is penetrated";
    }
  }
  std::printf(
      "15 degrees: slip %.3g mm (constraint) / %.3g mm (penalty); penetration %.3g / %.3g mm\n",
      slip[0], slip[1], pen[0], pen[1]);
  EXPECT_LT(slip[0], 0.05);
  EXPECT_GT(slip[1], 5 * slip[0]);
}

TEST(Incline, ExplicitSlidesWithTheClosedFormAcceleration) {
  const double t = 30.0 * M_PI / 180.0, mu = 0.3;
  Model m = incline(30.0, mu, false);
  double v[2];
  for (int k = 0; k < 2; ++k) {  // the velocity at 50 and 100 ms, after the 10 ms ramp
    m.controls.end_time = 0.05 * (k + 1);
    solve::ExplicitSolver ex(m);
    const auto r = ex.run();
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_GT(r.contacts[0].sliding_nodes, 0);
    v[k] = velocity_x(ex);
  }
  const double a = 9810.0 * (std::sin(t) - mu * std::cos(t));  // docs/reference/physics.md
  EXPECT_NEAR((v[1] - v[0]) / 0.05, a, 0.02 * a);
}

TEST(Incline, QuasiStaticSticksOrReportsNoEquilibrium) {
  {
    const Model m = incline(15.0, 0.3, true);
    solve::QuasiStaticSolver qs(m);
    const auto r = qs.run();
    ASSERT_TRUE(r.ok) << r.error;
    // the wall holds the weight: m g, m = rho V
    EXPECT_NEAR(r.contacts[0].force_on_master.norm(), 1e-6 * 1000.0 * 9810.0, 1e-4 * 9.81);
  }
  {
    const Model m = incline(30.0, 0.3, true);
    solve::QuasiStaticOptions o;
    o.max_cutbacks = 3;
    solve::QuasiStaticSolver qs(m, o);
    const auto r = qs.run();
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.error.find("sliding at the friction limit"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("rigid wall 1"), std::string::npos) << r.error;
  }
}

// A block released 2 mm above the wall under its full weight (no support at the start): the
// pseudo-transient continuation (QS-6a) lands it in one load step, the wall carrying m g, and
// the friction committed per pseudo-time step holds it on the 15 degree incline; frictionless
// and level, the default continuation reaches the same state.
TEST(Incline, PseudoTransientLandsABlockReleasedAboveTheWall) {
  const double weight = 1e-6 * 1000.0 * 9810.0;  // m g, m = rho V
  std::vector<double> u_level;
  for (const double t_deg : {0.0, 15.0}) {
    Model m = incline(t_deg, t_deg > 0.0 ? 0.3 : 0.0, true);
    for (auto& c : m.coords) c.z() += 2.0;
    for (auto& c : m.curves) c.o = {1.0, 1.0};  // the full weight from the start
    solve::QuasiStaticOptions o;
    o.initial_steps = 1;
    o.pseudo_transient = true;
    o.friction_stiffness_scale = 0.01;
    o.gap_tolerance = 1e-5;  // the augmented penetration (CT-11), as the reference below reaches
    solve::QuasiStaticSolver qs(m, o);
    const auto r = qs.run();
    ASSERT_TRUE(r.ok) << r.error;
    for (const auto& st : qs.steps()) EXPECT_LE(st.residual, o.tolerance);
    EXPECT_NEAR(r.contacts[0].force_on_master.norm(), weight, 1e-4 * weight);
    if (t_deg > 0.0) {  // sticking: the block has not slid down-slope (-x) by more than 0.1 mm
      EXPECT_GT(mean_x(m, qs.displacement()), -0.1);
      EXPECT_EQ(r.contacts[0].sliding_nodes, 0);
    } else {
      u_level = qs.displacement();
      solve::QuasiStaticSolver ref(m);  // the continuation of QS-6, ten steps
      const auto rr = ref.run();
      ASSERT_TRUE(rr.ok) << rr.error;
      for (std::size_t d = 2; d < u_level.size(); d += 3)
        EXPECT_NEAR(u_level[d], ref.displacement()[d], 1e-4) << "dof " << d;
      EXPECT_LT(u_level[2], -1.9);  // it fell the 2 mm
    }
  }
}

// The quasi-static solve started from the explicit state of the block sticking on the incline
// (QS-9), the wall by penalty so the explicit friction lives in its springs: with the friction
// forces carried over (ContactSystem::take_friction_from) the contact nodes hold where they
// are; without them the friction is rebuilt by new elastic slip, m g sin t / k_t down-slope
// (measured: +3.4e-3 mm against -0.8e-3 mm with the forces carried; the block's top
// moves more, 0.12 mm up-slope in both, as the stiffer quasi-static wall lets it rock less).
TEST(Incline, QuasiStaticFromTheExplicitStateKeepsItsFriction) {
  Model m = incline(10.0, 0.3, false);
  m.controls.contact_rwpnal = -1.0;
  solve::ExplicitSolver ex(m);
  ASSERT_TRUE(ex.run().ok);
  const auto& hist = ex.histories();
  auto bottom_x = [&](const std::vector<double>& u) {  // the contact nodes' mean x
    double sx = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < m.num_nodes(); ++i)
      if (std::abs(m.coords[i].z()) < 1e-9) sx += u[3 * i], ++n;
    return sx / n;
  };
  double slip[2] = {0.0, 0.0};
  for (int carry = 0; carry < 2; ++carry) {
    solve::QuasiStaticSolver qs(m);
    qs.start_from(ex.displacement(), hist, m.controls.end_time, carry ? ex.contact() : nullptr);
    const auto r = qs.run();
    ASSERT_TRUE(r.ok) << r.error;
    // the wall holds the weight, m g (m = rho V), and the down-slope part m g sin t by friction
    const double W = 1e-6 * 1000.0 * 9810.0;
    EXPECT_NEAR(r.contacts[0].force_on_master.norm(), W, 1e-4 * W);
    EXPECT_NEAR(r.contacts[0].force_on_master.x(), W * std::sin(10.0 * M_PI / 180.0), 1e-3 * W);
    slip[carry] = bottom_x(qs.displacement()) - bottom_x(ex.displacement());
  }
  EXPECT_GT(slip[0], 0.0);  // down-slope: +x
  EXPECT_LT(std::abs(slip[1]), 0.5 * slip[0]);
}

}  // namespace
