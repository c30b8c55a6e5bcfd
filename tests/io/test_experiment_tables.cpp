// The measured tables as experiment Frames: the recorded numbers come back as recorded, and a
// simulated frame compares against them by the same field names.
#include <gtest/gtest.h>

#include <fstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/experiment_tables.hpp"
#include "seatfe/measure/frame_comparison.hpp"

using namespace seatfe;

namespace {

const std::string kDir = std::string(SEATFE_SOURCE_DIR) + "/data/experiments/";

TEST(ExperimentTables, ShippedTablesAsFrames) {
  const auto frames =
      io::read_experiment_frames(kDir + "experiment_forces.csv", kDir + "experiment_pressure.csv");
  ASSERT_EQ(frames.size(), 2u);
  const auto& f = frames[1];
  EXPECT_EQ(f.configuration, "SPA10");
  EXPECT_EQ(f.source, measure::Source::Experiment);
  EXPECT_DOUBLE_EQ(f.forces->sb.tilt_deg, 20.0);
  EXPECT_DOUBLE_EQ(*f.get("Fx_SB_G"), -126.2);
  EXPECT_DOUBLE_EQ(*f.get("Fx_SB_L"), -143.5);  // as recorded
  EXPECT_DOUBLE_EQ(*f.get("Sum_Fz"), -4.3);     // as recorded (the columns give -4.5)
  EXPECT_DOUBLE_EQ(*f.get("CA_SP_mm2"), 165967.0);
  EXPECT_DOUBLE_EQ(*f.get("fcorr_SP"), 1.54);
  // a frame against itself: every D is zero, over all 12 force fields and 12 pressure columns
  const auto rows = measure::compare_frames(f, f);
  EXPECT_EQ(rows.size(), 24u);
  for (const auto& r : rows) EXPECT_EQ(r.d, 0.0) << r.quantity;
}

TEST(ExperimentTables, BadTablesAreNamed) {
  const std::string p = std::string(SEATFE_TEST_TMP) + "/bad_forces.csv";
  auto message = [&](const std::string& text) {
    std::ofstream(p) << text;
    try {
      io::read_experiment_frames(p, kDir + "experiment_pressure.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("config,SPA_deg\nSPA0,0,1\n"), p + ":2: expected 2 cells, found 3");
  EXPECT_EQ(message("config,SPA_deg\nSPA0,x\n"), p + ":2: SPA_deg: expected a number, found 'x'");
  EXPECT_EQ(message("config,SPA_deg\nSPA0,0\n"), p + ": missing column 'SP2BA_deg'");
}

}  // namespace
