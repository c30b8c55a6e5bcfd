// Simulated against recorded maps (measures.md, MS-10): identical maps agree exactly, a block of
// pressure moved by one row gives the hand-computed overlap, differences and offsets, layouts
// that differ are refused, flips and frame means.
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/core/error.hpp"
#include "seatfe/measure/map_comparison.hpp"

using namespace seatfe;

namespace {

/// 10 x 8 map of 12.7 mm sensors with `kpa` on rows r0..r0+2 and columns 2..5 (12 sensors).
measure::PressureMap block(int r0, double kpa) {
  measure::PressureMap m(10, 8, 12.7);
  for (int i = r0; i < r0 + 3; ++i)
    for (int j = 2; j < 6; ++j) m.at(i, j) = kpa;
  return m;
}

TEST(MapComparison, IdenticalMapsAgreeExactly) {
  auto m = block(2, 4.0);
  m.at(3, 3) = 9.0;
  const auto c = measure::compare_maps(m, m);
  EXPECT_EQ(c.loaded_sim, 12);
  EXPECT_EQ(c.loaded_both, 12);
  EXPECT_DOUBLE_EQ(c.overlap, 1.0);
  EXPECT_DOUBLE_EQ(c.rms_kpa, 0.0);
  EXPECT_DOUBLE_EQ(c.cop_offset_mm, 0.0);
  EXPECT_DOUBLE_EQ(c.peak_offset_mm, 0.0);
}

TEST(MapComparison, ABlockMovedByOneRow) {
  // sim rows 2-4, recorded rows 3-5, both 4 columns wide: 8 sensors in both, 16 in either
  // (Jaccard 0.5); sim 5 kPa, recorded 3 kPa: the 8 shared differ by 2, the 4 sim-only by 5,
  // the 4 recorded-only by -3: RMS sqrt((8 x 4 + 4 x 25 + 4 x 9) / 16) = sqrt(10.5), mean
  // (16 + 20 - 12) / 16 = 1.5; centres one pitch apart along the rows, at columns 4 pitches
  const auto c = measure::compare_maps(block(2, 5.0), block(3, 3.0));
  EXPECT_EQ(c.loaded_sim, 12);
  EXPECT_EQ(c.loaded_rec, 12);
  EXPECT_EQ(c.loaded_both, 8);
  EXPECT_DOUBLE_EQ(c.overlap, 0.5);
  EXPECT_NEAR(c.rms_kpa, std::sqrt(10.5), 1e-12);
  EXPECT_NEAR(c.mean_kpa, 1.5, 1e-12);
  EXPECT_NEAR(c.cop_sim_row_mm, 3.5 * 12.7, 1e-12);
  EXPECT_NEAR(c.cop_rec_row_mm, 4.5 * 12.7, 1e-12);
  EXPECT_NEAR(c.cop_sim_col_mm, 4.0 * 12.7, 1e-12);
  EXPECT_NEAR(c.cop_offset_mm, 12.7, 1e-12);
  EXPECT_NEAR(c.peak_offset_mm, 12.7, 1e-12);  // first of the ties: (2, 2) and (3, 2)
}

TEST(MapComparison, SensorsUnderTheThresholdCountAsUnloaded) {
  auto rec = block(2, 4.0);
  rec.at(0, 0) = 0.5;  // under 0.7 kPa: neither loaded nor in the differences
  const auto c = measure::compare_maps(block(2, 4.0), rec);
  EXPECT_EQ(c.loaded_rec, 12);
  EXPECT_DOUBLE_EQ(c.rms_kpa, 0.0);
  EXPECT_DOUBLE_EQ(measure::compare_maps(block(2, 4.0), rec, 0.4).overlap, 12.0 / 13.0);
  // a threshold of the recorded map's own (a corrected map: its non-zero sensors)
  EXPECT_DOUBLE_EQ(measure::compare_maps(block(2, 4.0), rec, 0.7, 0.1).loaded_rec, 13);
}

TEST(MapComparison, DifferentLayoutsAreRefused) {
  try {
    measure::compare_maps(block(2, 1.0), measure::PressureMap(48, 48, 12.7));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10 x 8 sensors of 12.7 mm against 48 x 48"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(measure::mean_map({}), InputError);
}

TEST(MapComparison, FlipsAndFrameMeans) {
  auto m = block(2, 1.0);
  m.at(2, 2) = 7.0;
  const auto r = measure::flipped(m, true, false);
  EXPECT_DOUBLE_EQ(r.at(7, 2), 7.0);
  const auto c = measure::flipped(m, false, true);
  EXPECT_DOUBLE_EQ(c.at(2, 5), 7.0);
  EXPECT_EQ(measure::flipped(measure::flipped(m, true, true), true, true).kpa, m.kpa);
  const auto mean = measure::mean_map({block(2, 2.0), block(2, 4.0), block(5, 6.0)});
  EXPECT_DOUBLE_EQ(mean.at(3, 3), 2.0);  // (2 + 4 + 0) / 3
  EXPECT_DOUBLE_EQ(mean.at(6, 3), 2.0);  // (0 + 0 + 6) / 3
  EXPECT_DOUBLE_EQ(mean.at(8, 3), 0.0);
}

}  // namespace
