// The run's profile (explicit.md EX-14, quasi_static.md QS-10): where the wall time went, for
// the benchmarks. Its parts are timed inside the run, so each is positive where that part ran,
// at most the whole, and the counts match what the run reports elsewhere (the contact's time,
// the Newton iterations).
#include <gtest/gtest.h>

#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

/// A block resting on another under 10 g, the lower one's base fixed.
Model stacked_blocks() {
  BoxSpec lo;
  lo.size = Vec3(12, 12, 4);
  lo.divisions = {4, 4, 2};
  BoxSpec up;
  up.origin = Vec3(2, 2, 4.01);
  up.size = Vec3(8, 8, 4);
  up.divisions = {3, 3, 2};
  Model m = test::two_blocks_in_contact(lo, up);
  std::vector<int> base;
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (m.coords[i].z() == 0.0) base.push_back(static_cast<int>(i));
  test::add_set(m, 1, base);
  m.spcs.push_back({1, base, {true, true, true}});
  test::add_constant_curve(m, 1, 1.0, 1);
  m.body_loads.push_back({2, 1, -98100.0});
  return m;
}

TEST(RunProfile, ExplicitPartsAddUpToAtMostTheRun) {
  Model m = stacked_blocks();
  m.controls.end_time = 2e-3;
  solve::ExplicitSolver es(m);
  const solve::RunResult r = es.run();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GT(r.cycles, 10);
  const solve::RunProfile& p = r.profile;
  EXPECT_GT(p.elements_s, 0.0);
  EXPECT_GT(p.contact_s, 0.0);
  EXPECT_EQ(p.contact_s, r.contact_wall_s);
  EXPECT_GT(p.contact_refit_s, 0.0);
  EXPECT_GT(p.contact_assembly_s, 0.0);
  EXPECT_LE(p.contact_refit_s + p.contact_assembly_s, p.contact_s);
  EXPECT_GT(p.step_s, 0.0);
  EXPECT_LE(p.elements_s + p.contact_s + p.step_s + p.report_s, r.wall_s);
  // no Newton iterations in an explicit run
  EXPECT_EQ(p.residuals, 0);
  EXPECT_EQ(p.factorisations, 0);
}

TEST(RunProfile, NewtonCountsMatchTheSteps) {
  Model m = stacked_blocks();
  m.controls.implicit = true;
  m.controls.end_time = 1.0;
  solve::QuasiStaticSolver qs(m);
  const solve::RunResult r = qs.run();
  ASSERT_TRUE(r.ok) << r.error;
  long iterations = 0;
  for (const auto& st : qs.steps()) iterations += st.iterations;
  ASSERT_GT(iterations, 0);
  const solve::RunProfile& p = r.profile;
  // a residual at each step's start and one per iteration at least (line-search trials more);
  // a linear solve per iteration at least; the tangent assembled at least once
  EXPECT_GE(p.residuals, iterations + static_cast<long>(qs.steps().size()));
  EXPECT_GE(p.solves, iterations);
  EXPECT_GE(p.factorisations, 1);
  EXPECT_GE(p.tangents, 1);
  EXPECT_LE(p.tangents, p.residuals);
  EXPECT_GT(p.residual_s, 0.0);
  EXPECT_GT(p.newton_contact_s, 0.0);
  EXPECT_LE(p.tangent_s + p.tangent_map_s + p.newton_contact_s, p.residual_s);
  EXPECT_LE(p.residual_s + p.factor_s + p.solve_s, r.wall_s);
  EXPECT_EQ(p.elements_s, 0.0);  // no explicit cycles
}

}  // namespace
