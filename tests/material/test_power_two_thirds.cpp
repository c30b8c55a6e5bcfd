// J^(-2/3) of the explicit Neo-Hookean stress (docs/theory/materials.md, NH-7) against the
// library's pow, inside the Taylor-seeded range and beyond it.
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/material/power_two_thirds.hpp"

TEST(PowerTwoThirds, MatchesPowToAFewUlps) {
  double worst = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double J = 0.5 + 1.5 * k / 200000.0;  // 0.5 .. 2, the seeded range 0.9 .. 1.1 inside
    const double ref = std::pow(J, -2.0 / 3.0);
    worst = std::max(worst, std::abs(seatfe::material::pow_minus_two_thirds(J) - ref) / ref);
  }
  EXPECT_LT(worst, 8.0 * 2.2e-16);  // measured 4.5 ulps (the pow reference has its own)
  EXPECT_EQ(seatfe::material::pow_minus_two_thirds(1.0), 1.0);
  EXPECT_TRUE(std::isnan(seatfe::material::pow_minus_two_thirds(std::nan(""))));
}
