// Hertz (docs/reference/physics.md): a rigid sphere pressed into a thick Neo-Hookean block,
// quasi-static with the augmented Lagrangian, force against indentation within 3 % and the pressure
// profile p0 sqrt(1 - r^2/a^2) within 5 % of p0 inside 0.8 a (measured: 2.6 % over 93
// nodes, nothing beyond 1.2 a). Force measured: +1.7 %
// at d = 0.05 mm and +2.6 % at d = 0.1 mm (R = 20 mm, E = 1 MPa, nu = 0.3; the block's finite
// size and the mesh, 10 elements across the contact radius, make it stiffer). Bonded layer
// (h = 5 mm, nu = 0.49, Dimitriadis factor 1.44 at d = 0.1 mm): -1.6 % and -1.7 %. Explicit
// (kinematic wall, CT-12) against quasi-static on a 14^3 block: 0.216254 N against
// 0.21545 N (+0.37 %, goal 2 %), energy balance 6e-7, 7,654 cycles, 15 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

/// x = L (r^(n s) - 1) / (r^n - 1): node spacing growing by r from s = 0.
double graded(double s, double L, int n, double r) {
  return L * (std::pow(r, n * s) - 1.0) / (std::pow(r, n) - 1.0);
}

/// Rigid sphere of radius R pressed by d into a Neo-Hookean block (quarter model, mesh graded
/// towards the contact point), quasi-static with the augmented Lagrangian. Returns the total
/// force for each step's indentation.
struct Block {
  double L = 60.0, H = 60.0, r = 1.3, rz = 1.3;  // 3 % of the contact radius at the centre
  int n = 24, nz = 24;
  int elform = 2;
  bool bonded = false;  // bottom fixed in all directions (else on rollers)
};

/// The Hertz model: the graded quarter block and the rigid sphere moved down by d over the
/// time 0..1 (curve 1).
Model hertz_model(double E, double nu, double R, double d, const Block& blk) {
  const double L = blk.L, H = blk.H, r = blk.r;
  const int n = blk.n, nz = blk.nz;
  BoxSpec s;
  s.origin = Vec3(0, 0, -1);
  s.size = Vec3(1, 1, 1);
  s.divisions = {n, n, nz};
  BoxGrid g;
  const double mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  Model m = test::box_model(s, NeoHookean::from_moduli(mu, K), 1e-9, blk.elform, &g);
  for (auto& c : m.coords)  // unit cube -> graded block [0, L] x [0, L] x [-H, 0]
    c = Vec3(graded(c.x(), L, n, r), graded(c.y(), L, n, r), -graded(-c.z(), H, nz, blk.rz));
  m.spcs.push_back({0, g.face(0, 0), {true, false, false}});  // symmetry planes
  m.spcs.push_back({0, g.face(1, 0), {false, true, false}});
  m.spcs.push_back({0, g.face(2, 0), {blk.bonded, blk.bonded, true}});
  Curve c;
  c.id = 1;
  c.a = {0.0, 1.0};
  c.o = {0.0, d};
  m.curves.push_back(c);
  RigidWall w;
  w.id = 1;
  w.shape = RigidWall::Shape::Sphere;
  w.tail = Vec3(0, 0, R);
  w.radius = R;
  w.motion_curve = 1;
  w.motion_kind = 1;
  w.motion_dir = -Vec3::UnitZ();
  m.rigid_walls.push_back(w);
  m.controls.end_time = 1.0;
  return m;
}

std::vector<std::pair<double, double>> hertz_run(
    double E, double nu, double R, double d, const Block& blk = {},
    const std::function<void(const Model&, const solve::QuasiStaticSolver&)>& at_end = {}) {
  const Model m = hertz_model(E, nu, R, d, blk);
  solve::QuasiStaticOptions o;
  o.initial_steps = 2;
  o.augmentations = 10;
  o.contact_penalty_scale = 10.0;  // fewer augmentation rounds
  solve::QuasiStaticSolver qs(m, o);
  struct Record : solve::Observer {
    const solve::QuasiStaticSolver* qs = nullptr;
    std::vector<std::pair<double, double>> out;
    double d = 0.0;
    void output(const solve::StateView& v) override {
      if (v.time <= 0.0 || !qs->contact()) return;
      const auto res = qs->contact()->results();
      // augmentation rounds repeat a load: the last output of each load is the converged one
      if (!out.empty() && out.back().first == d * v.time) out.pop_back();
      out.emplace_back(d * v.time, 4.0 * res[0].force_on_master.z());
    }
  } rec;
  rec.qs = &qs;
  rec.d = d;
  const auto res = qs.run(&rec);
  EXPECT_TRUE(res.ok) << res.error;
  if (at_end) at_end(m, qs);
  return rec.out;
}

TEST(Hertz, RigidSphereOnAThickNeoHookeanBlock) {
  const double E = 1.0, nu = 0.3, R = 20.0, d = 0.1;
  const double Es = E / (1 - nu * nu);
  // the pressure profile at d: p0 sqrt(1 - r^2 / a^2), a = sqrt(R d), p0 = 2 E* a / (pi R)
  // (docs/reference/physics.md), from the wall's nodal pressures (CT-8)
  const auto profile = [&](const Model& m, const solve::QuasiStaticSolver& qs) {
    const double a = std::sqrt(R * d), p0 = 2.0 * Es * a / (M_PI * R);
    const auto W = qs.contact()->wall_loads();
    ASSERT_EQ(W.size(), 1u);
    double worst = 0.0, outside = 0.0;
    int inside = 0;
    for (std::size_t i = 0; i < W[0].nodes.size(); ++i) {
      const Vec3 X = m.coords[static_cast<std::size_t>(W[0].nodes[i])];
      const double r = std::hypot(X.x(), X.y()), p = W[0].node_pressure[i];
      if (r < 0.8 * a) {
        worst = std::max(worst, std::abs(p - p0 * std::sqrt(1 - r * r / (a * a))) / p0);
        ++inside;
      } else if (r > 1.2 * a) {
        outside = std::max(outside, p / p0);
      }
    }
    std::printf(
        "Hertz pressure: %d nodes inside 0.8 a, worst |p - p_Hertz| %.3f p0 (p0 %.4g MPa); "
        "largest beyond 1.2 a %.3f p0\n",
        inside, worst, p0, outside);
    EXPECT_GT(inside, 20);
    EXPECT_LT(worst, 0.05);
    EXPECT_LT(outside, 0.02);
  };
  const auto fd = hertz_run(E, nu, R, d, {}, profile);
  ASSERT_FALSE(fd.empty());
  for (const auto& [di, F] : fd) {
    const double hertz =
        4.0 / 3.0 * Es * std::sqrt(R) * std::pow(di, 1.5);  // docs/reference/physics.md
    std::printf("Hertz: d %.4f mm  F %.6g N  Hertz %.6g N  error %+.2f %%\n", di, F, hertz,
                100 * (F / hertz - 1));
    if (di > 0.5 * d) {
      EXPECT_NEAR(F, hertz, 0.03 * hertz) << "d = " << di;
    }
  }
}

}  // namespace

namespace {
// Sphere on a bonded thin layer, nearly incompressible (nu = 0.49, one-point hexahedra): Hertz
// times the Dimitriadis (2002) factor 1 + 1.133 x + 1.283 x^2 + 0.769 x^3 + 0.0975 x^4,
// x = sqrt(R d) / h (docs/reference/physics.md), within 5 %.
TEST(Hertz, SphereOnABondedLayer) {
  const double E = 1.0, nu = 0.49, R = 20.0, d = 0.1, h = 5.0;
  Block b;
  b.L = 30.0;
  b.H = h;
  b.n = 20;
  b.r = 1.25;
  b.nz = 10;
  b.rz = 1.15;
  b.elform = 1;
  b.bonded = true;
  const auto fd = hertz_run(E, nu, R, d, b);
  ASSERT_FALSE(fd.empty());
  const double Es = E / (1 - 0.25);  // the layer formula is for nu = 0.5
  for (const auto& [di, F] : fd) {
    const double x = std::sqrt(R * di) / h;
    const double ref = 4.0 / 3.0 * Es * std::sqrt(R) * std::pow(di, 1.5) *
                       (1 + 1.133 * x + 1.283 * x * x + 0.769 * x * x * x + 0.0975 * x * x * x * x);
    std::printf("bonded layer: d %.4f mm  F %.6g N  reference %.6g N  error %+.2f %%\n", di, F, ref,
                100 * (F / ref - 1));
    if (di > 0.5 * d) {
      EXPECT_NEAR(F, ref, 0.05 * ref) << "d = " << di;
    }
  }
}
}  // namespace

namespace {
// Explicit and quasi-static on the same Hertz model (issue: "agree within 2 %"): the sphere
// pushed in by the explicit solver over 10 ms, held 20 ms under mass damping, its wall a
// kinematic constraint (CT-12); the quasi-static solve with the augmented Lagrangian. A
// smaller block than above (30 mm, 14 graded elements a side) keeps the explicit run short;
// the comparison is between the solvers on one mesh, not against Hertz.
TEST(Hertz, ExplicitAgreesWithQuasiStatic) {
  const double E = 1.0, nu = 0.3, R = 20.0, d = 0.1;
  Block b;
  b.L = b.H = 30.0;
  b.n = b.nz = 14;
  b.r = b.rz = 1.25;
  const auto fd = hertz_run(E, nu, R, d, b);
  ASSERT_FALSE(fd.empty());
  const double f_qs = fd.back().second;
  Model m = hertz_model(E, nu, R, d, b);
  const double t_ramp = 0.010, t_end = 0.030;
  m.curves[0].a = {0.0, t_ramp, t_end};
  m.curves[0].o = {0.0, d, d};
  m.controls.end_time = t_end;
  m.controls.damping = 1000.0;  // mass damping near critical for the block's lowest mode
  solve::ExplicitSolver ex(m);
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_FALSE(r.contacts.empty());
  const double f_ex = 4.0 * r.contacts[0].force_on_master.z();
  const double Es = E / (1 - nu * nu);
  const double hertz =
      4.0 / 3.0 * Es * std::sqrt(R) * std::pow(d, 1.5);  // docs/reference/physics.md
  std::printf(
      "Hertz d %.2f mm: explicit %.6g N, quasi-static %.6g N (%+.2f %%), Hertz %.6g N; %ld "
      "cycles, largest penetration %.2e mm, energy balance %.2e\n",
      d, f_ex, f_qs, 100 * (f_ex / f_qs - 1), hertz, r.cycles, r.contacts[0].max_penetration,
      r.energy.balance_error);
  EXPECT_NEAR(f_ex, f_qs, 0.02 * std::abs(f_qs));
  // what a cycle's prediction puts behind the wall before the constraint takes it back: a
  // penalty wall would leave a lasting penetration of this size or more
  EXPECT_LT(r.contacts[0].max_penetration, 0.01 * d);
  EXPECT_LT(r.energy.balance_error, 0.01);
}
}  // namespace
