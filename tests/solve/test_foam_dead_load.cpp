// A foam block under a dead load settles at the strain where tau(eps) = m g / A (physics.md:
// no Poisson effect, so the compression is uniaxial and homogeneous). Tolerance 1 %. Both
// solid formulations.
#include <gtest/gtest.h>

#include "seatfe/solve/explicit_solver.hpp"
#include "support/block_model.hpp"
#include "support/foam_curve.hpp"

using namespace seatfe;

namespace {
// Strain where the piecewise linear curve (with (0, 0) first) reaches stress p.
double inverse_curve(const Curve& c, double p) {
  double a0 = 0, o0 = 0;
  for (std::size_t k = 0; k < c.a.size(); ++k) {
    const double a1 = c.a[k], o1 = c.sfo * c.o[k];
    if (p <= o1) return a0 + (p - o0) * (a1 - a0) / (o1 - o0);
    a0 = a1;
    o0 = o1;
  }
  return -1;
}
}  // namespace

class FoamDeadLoad : public ::testing::TestWithParam<int> {};

TEST_P(FoamDeadLoad, SettlesWhereCurveEqualsPressure) {
  const int elform = GetParam();
  BoxSpec s;
  s.size = Vec3(50, 50, 50);
  s.divisions = {2, 2, 4};
  LowDensityFoam f;
  f.E = 0.05;
  f.curve_id = 10;
  BoxGrid g;
  Model m = test::box_model(s, f, 5e-11, elform, &g);  // 50 kg/m^3
  m.curves.push_back(test::physics_foam_curve(10, 1.15));
  test::add_set(m, 1, g.face(2, 0));
  m.spcs.push_back({1, g.face(2, 0), {false, false, true}});
  // Lateral constraints on every node: with no Poisson effect they leave the uniaxial solution
  // unchanged, and they stop the sideways buckling a free 1:1 block of this foam shows under a
  // dead load (its shear stiffness in compression is of the order of the stress).
  std::vector<int> all(m.num_nodes());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  test::add_set(m, 2, all);
  m.spcs.push_back({2, all, {true, true, false}});
  const double mass = 0.9e-3;  // 0.9 kg in tonnes
  const double F = mass * 9810.0, A = 2500.0;
  test::add_constant_curve(m, 1, 1.0, 1);
  // consistent nodal forces of a uniform pressure on a 2 x 2 face: corner 1, edge 2, centre 4
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) {
      const double w = (i == 1 ? 2.0 : 1.0) * (j == 1 ? 2.0 : 1.0) / 16.0;
      m.nodal_loads.push_back({0, {g.node(i, j, 4)}, 3, 1, -F * w});
    }
  m.controls.dynamic_relaxation = true;
  m.controls.dr_tolerance = 1e-8;
  m.controls.dr_check_cycles = 100;
  solve::ExplicitSolver solver(m);
  const auto r = solver.run();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.dr_converged);
  const double eps = -solver.displacement()[3 * g.node(1, 1, 4) + 2] / 50.0;
  const double expect = inverse_curve(m.curves[0], F / A);
  EXPECT_NEAR(eps, expect, 0.01 * expect) << "F/A = " << F / A << " MPa";
  EXPECT_NEAR(r.reactions[0].force.z(), F, 0.01 * F);
}

INSTANTIATE_TEST_SUITE_P(Formulations, FoamDeadLoad, ::testing::Values(1, 2));
