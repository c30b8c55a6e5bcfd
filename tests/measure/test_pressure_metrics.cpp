// Pressure-map metrics (measures.md, MS-3..5) on synthetic maps whose answers are worked out by
// hand in each test.
#include <gtest/gtest.h>

#include <stdexcept>

#include "seatfe/measure/pressure_metrics.hpp"

using namespace seatfe;
using measure::PressureMap;

namespace {

TEST(PressureMetrics, ContactAreaPeakAndMeanWithTheThreshold) {
  // 4 x 5 map, pitch 10 mm (100 mm^2 per sensor): values 2, 4, 6 kPa loaded, one 0.5 kPa
  // sensor below the 0.7 kPa threshold
  PressureMap m(4, 5, 10.0);
  m.at(1, 1) = 2.0;
  m.at(1, 2) = 4.0;
  m.at(2, 2) = 6.0;
  m.at(3, 4) = 0.5;
  const auto r = measure::pressure_metrics(m, 0.7);
  EXPECT_EQ(r.loaded, 3);
  EXPECT_DOUBLE_EQ(r.ca_mm2, 300.0);  // 3 sensors x 100 mm^2
  EXPECT_DOUBLE_EQ(r.pp_kpa, 6.0);    // the largest
  EXPECT_DOUBLE_EQ(r.mp_kpa, 4.0);    // (2 + 4 + 6) x 100 / 300
  EXPECT_DOUBLE_EQ(r.force_n, 1.2);   // 12 kPa x 100 mm^2 = 1200 kPa mm^2 = 1.2 N
  // SOC sums each row over the columns; SOR each column over the rows; the 0.5 is excluded
  EXPECT_EQ(r.soc, (std::vector<double>{0, 6, 6, 0}));
  EXPECT_EQ(r.sor, (std::vector<double>{0, 2, 10, 0, 0}));
  // a threshold above 0.5 but at 2.0 keeps the 2.0 sensor (at or above counts)
  EXPECT_EQ(measure::pressure_metrics(m, 2.0).loaded, 3);
  EXPECT_EQ(measure::pressure_metrics(m, 2.1).loaded, 2);
  // the map's own force counts every sensor: (12 + 0.5) x 100 mm^2
  EXPECT_DOUBLE_EQ(m.force(), 1.25);
}

TEST(PressureMetrics, EmptyMapGivesZeros) {
  const auto r = measure::pressure_metrics(PressureMap(48, 48, 12.7));
  EXPECT_EQ(r.loaded, 0);
  EXPECT_EQ(r.ca_mm2, 0.0);
  EXPECT_EQ(r.pp_kpa, 0.0);
  EXPECT_EQ(r.mp_kpa, 0.0);
  for (double s : r.shares_pct) EXPECT_EQ(s, 0.0);
}

TEST(PressureMetrics, RegionalSharesOfAProfile) {
  // profile rows 0..6 = 0, 0, 1, 3, 2, 2, 0: X_rear = 2 (rear edge of row 2), X_end = 6 (front
  // edge of row 5), X_max = 3.5 (centre of row 3, the peak), X_mid1 = 4.75, X_mid2 = 5.375.
  // I  = [2, 3.5):     row 2 (1) + half of row 3 (1.5)          = 2.5
  // II = [3.5, 4.75):  half of row 3 (1.5) + 0.75 of row 4 (1.5) = 3.0
  // III= [4.75, 5.375): 0.25 of row 4 (0.5) + 0.375 of row 5 (0.75) = 1.25
  // IV = [5.375, 6):   0.625 of row 5                            = 1.25;  total 8
  std::array<double, 5> b{};
  const auto s = measure::regional_shares({0, 0, 1, 3, 2, 2, 0}, &b);
  EXPECT_DOUBLE_EQ(b[0], 2.0);
  EXPECT_DOUBLE_EQ(b[1], 3.5);
  EXPECT_DOUBLE_EQ(b[2], 4.75);
  EXPECT_DOUBLE_EQ(b[3], 5.375);
  EXPECT_DOUBLE_EQ(b[4], 6.0);
  EXPECT_NEAR(s[0], 100 * 2.5 / 8, 1e-12);
  EXPECT_NEAR(s[1], 100 * 3.0 / 8, 1e-12);
  EXPECT_NEAR(s[2], 100 * 1.25 / 8, 1e-12);
  EXPECT_NEAR(s[3], 100 * 1.25 / 8, 1e-12);
}

TEST(PressureMetrics, SharesComeFromTheSagittalProfileOfTheMap) {
  // rows are the sagittal direction: a map whose row sums are 0, 4, 4, 2 (peak at row 1, the
  // first peak wins a tie): X_rear 1, X_max 1.5, X_end 4, X_mid1 2.75, X_mid2 3.375.
  // I = [1, 1.5): 2; II = [1.5, 2.75): 2 + 3 = 5; III = [2.75, 3.375): 1 + 0.75 = 1.75;
  // IV = [3.375, 4): 1.25; total 10.
  PressureMap m(4, 3, 12.7);
  m.at(1, 0) = 1, m.at(1, 1) = 2, m.at(1, 2) = 1;
  m.at(2, 1) = 4;
  m.at(3, 0) = 1, m.at(3, 2) = 1;
  const auto r = measure::pressure_metrics(m);
  EXPECT_EQ(r.soc, (std::vector<double>{0, 4, 4, 2}));
  EXPECT_NEAR(r.shares_pct[0], 20.0, 1e-12);
  EXPECT_NEAR(r.shares_pct[1], 50.0, 1e-12);
  EXPECT_NEAR(r.shares_pct[2], 17.5, 1e-12);
  EXPECT_NEAR(r.shares_pct[3], 12.5, 1e-12);
}

TEST(PressureMetrics, CorrectionFactorMatchesTheLoadCellForce) {
  // a recorded map integrating to 1.2 N above the threshold, load cells reading 1.8 N: f = 1.5
  PressureMap m(2, 2, 10.0);
  m.at(0, 0) = 4.0;
  m.at(1, 1) = 8.0;
  m.at(0, 1) = 0.3;  // below the threshold: not part of the contact area
  const double f = measure::correction_factor(m, 1.8);
  EXPECT_DOUBLE_EQ(f, 1.5);
  const auto c = measure::pressure_metrics(measure::scaled(m, f));
  EXPECT_DOUBLE_EQ(c.force_n, 1.8);
  EXPECT_DOUBLE_EQ(c.pp_kpa, 12.0);
  EXPECT_THROW(measure::correction_factor(PressureMap(2, 2, 10.0), 1.0), std::invalid_argument);
}

}  // namespace
