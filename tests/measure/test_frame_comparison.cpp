// Frame comparison (measures.md, MS-9): D and D % by hand on the measured SPA10 row.
#include <gtest/gtest.h>

#include "seatfe/measure/frame_comparison.hpp"

using namespace seatfe;

namespace {

measure::Frame spa10(double fz_sp) {
  measure::Frame f;
  f.configuration = "SPA10";
  // experiment_forces.csv, SPA10 (Liu et al. 2023)
  f.forces = measure::seat_forces(Vec3(-126.2, 0, -72.8), Vec3(113.9, 0, fz_sp),
                                  Vec3(9.8, 0, -73.5), {20, 10, 0}, 784.8);
  f.set("PP_SP_kPa", 14.7);
  return f;
}

TEST(FrameComparison, DifferencesInThePapersLayout) {
  measure::Frame exp = spa10(-643.0), sim = spa10(-613.0);
  sim.source = measure::Source::Simulation;
  sim.set("PP_SP_kPa", 13.23);
  sim.set("only_in_sim", 1.0);
  const auto rows = measure::compare_frames(sim, exp);
  ASSERT_EQ(rows.size(), 13u);  // 12 force fields + PP; the simulation's extra field is ignored
  EXPECT_EQ(rows[3].quantity, "Fz_SP_G");
  EXPECT_DOUBLE_EQ(rows[3].d, 30.0);
  EXPECT_NEAR(rows[3].d_pct, 100.0 * 30.0 / 643.0, 1e-12);
  EXPECT_EQ(rows[0].quantity, "Fx_SB_G");
  EXPECT_DOUBLE_EQ(rows[0].d, 0.0);
  EXPECT_EQ(rows.back().quantity, "PP_SP_kPa");
  EXPECT_NEAR(rows.back().d_pct, -10.0, 1e-9);
  // Sum_Fz moves with Fz_SP: +30 N
  for (const auto& r : rows) {
    if (r.quantity == "Sum_Fz") {
      EXPECT_NEAR(r.d, 30.0, 1e-9);
    }
  }
  // mean |D| of the vertical global components: (0 + 30 + 0) / 3
  EXPECT_NEAR(measure::mean_abs_d(rows, {"Fz_SB_G", "Fz_SP_G", "Fz_FS_G"}), 10.0, 1e-12);
  EXPECT_EQ(measure::mean_abs_d(rows, {"nothing"}), 0.0);
}

}  // namespace
