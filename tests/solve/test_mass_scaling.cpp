// Selective mass scaling (explicit.md, EX-12): elements below the target step get mass
// (target / dt_e)^2 times theirs, the step becomes TSSFAC x target, and the added mass has no
// weight: the settled column still carries rho g V on its support.
#include <gtest/gtest.h>

#include "seatfe/solve/explicit_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {
constexpr double kRho = 1e-9, kE = 1.0, kG = 9810.0, kL = 100.0;

Model column(BoxGrid& g) {
  BoxSpec b;
  b.size = Vec3(10, 10, kL);
  b.divisions = {1, 1, 10};
  Model m = test::box_model(b, LinearElastic{kE, 0.0}, kRho, 1, &g);
  std::vector<int> bottom;
  for (int i = 0; i <= 1; ++i)
    for (int j = 0; j <= 1; ++j) bottom.push_back(g.node(i, j, 0));
  m.spcs.push_back({test::add_set(m, 1, bottom), bottom, {true, true, true}});
  test::add_constant_curve(m, 1, 1.0, 0);
  m.body_loads.push_back({2, 1, kG});
  return m;
}
}  // namespace

TEST(MassScaling, IdenticalElementsGetTheMassThatGivesTheTargetStep) {
  BoxGrid g;
  Model m = column(g);
  m.controls.end_time = 1e-6;
  const double dt0 = solve::ExplicitSolver(m).stable_dt();  // every element has this step
  m.controls.dt2ms = -3.0 * dt0;
  solve::ExplicitSolver s(m);
  EXPECT_NEAR(s.stable_dt(), 3.0 * dt0, 1e-9 * dt0);
  // f = 9 on every element: 8 times the column's mass added
  EXPECT_NEAR(s.added_mass(), 8.0 * kRho * 10 * 10 * kL, 1e-9 * kRho * 1e4);
  // elements already above the target get nothing
  m.controls.dt2ms = -0.5 * dt0;
  EXPECT_EQ(solve::ExplicitSolver(m).added_mass(), 0.0);
}

TEST(MassScaling, AddedMassHasNoWeight) {
  BoxGrid g;
  Model m = column(g);
  const double dt0 = solve::ExplicitSolver(m).stable_dt();
  m.controls.dt2ms = -4.0 * dt0;
  // critically damped first mode of the scaled column (c = sqrt(E / (16 rho)), T = 4 L / c)
  const double c = std::sqrt(kE / (16.0 * kRho)), w = 2.0 * std::acos(-1.0) * c / (4.0 * kL);
  m.controls.damping = 2.0 * w;
  m.controls.end_time = 30.0 * 4.0 * kL / c;
  solve::ExplicitSolver s(m);
  const auto r = s.run();
  ASSERT_TRUE(r.ok) << r.error;
  // the loaded column's step is a little shorter; rescaling keeps it within 2 % (EX-12)
  EXPECT_NEAR(r.dt, 0.9 * 4.0 * dt0, 0.02 * 0.9 * 4.0 * dt0);
  EXPECT_NEAR(r.reactions[0].force.z(), kRho * kG * 10 * 10 * kL, 1e-3 * kRho * kG * 1e4);
  // and the static displacement is the unscaled one: u_top = -rho g L^2 / (2 E)
  EXPECT_NEAR(s.displacement()[3 * g.node(1, 1, 10) + 2], -kRho * kG * kL * kL / (2 * kE),
              0.01 * kRho * kG * kL * kL / (2 * kE));
}

TEST(MassScaling, UniformScalingIsRefusedInADeck) {
  // DT2MS > 0 is refused by the reader (test_bad_decks); here the solver ignores dt2ms = 0
  BoxGrid g;
  Model m = column(g);
  m.controls.dt2ms = 0.0;
  EXPECT_EQ(solve::ExplicitSolver(m).added_mass(), 0.0);
}
