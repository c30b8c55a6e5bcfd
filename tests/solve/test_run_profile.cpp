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

/// A block pressed on another of the same footprint by a uniform 0.01 MPa on its top (1 N; a
/// quarter of the flat punch of tests/contact, symmetry planes at x = 0 and y = 0), the lower
/// one's base on rollers, the contact frictionless.
Model stacked_blocks() {
  BoxSpec lo;
  lo.origin = Vec3(0, 0, -5);
  lo.size = Vec3(10, 10, 5);
  lo.divisions = {4, 4, 2};
  BoxSpec up;
  up.size = Vec3(10, 10, 5);
  up.divisions = {4, 4, 2};
  Model m = test::two_blocks_in_contact(lo, up);
  const double h = 2.5, p = 0.01;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    const Vec3& X = m.coords[i];
    const int n = static_cast<int>(i);
    if (X.x() == 0.0) m.spcs.push_back({0, {n}, {true, false, false}});
    if (X.y() == 0.0) m.spcs.push_back({0, {n}, {false, true, false}});
    if (X.z() == -5.0) m.spcs.push_back({0, {n}, {false, false, true}});
    if (X.z() == 5.0) {  // consistent nodal forces of the pressure: (1/2, 1, 1, 1, 1/2)^2 h^2 p
      const double wx = X.x() == 0.0 || X.x() == 10.0 ? 0.5 : 1.0;
      const double wy = X.y() == 0.0 || X.y() == 10.0 ? 0.5 : 1.0;
      m.nodal_loads.push_back({0, {n}, 3, 0, -p * wx * wy * h * h});
    }
  }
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
