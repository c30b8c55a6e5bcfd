// The normal penalty law and the Coulomb return map (docs/theory/contact.md CT-5, CT-6).
#include <gtest/gtest.h>

#include "contact/penalty_law.hpp"

using namespace seatfe;
using namespace seatfe::contact::detail;

namespace {

TEST(PenaltyLaw, SmoothedLawIsC1AndItsDerivativeMatchesDifferences) {
  const double k = 250.0, d0 = 0.01;
  for (double d : {-0.01, 0.0005, 0.004, 0.0099, 0.0101, 0.05}) {
    double dF, dFp, dFm;
    penalty_force(k, d, d0, dF);
    const double h = 1e-7;
    const double Fp = penalty_force(k, d + h, d0, dFp), Fm = penalty_force(k, d - h, d0, dFm);
    EXPECT_NEAR(dF, (Fp - Fm) / (2 * h), 1e-5 * k) << "d = " << d;
  }
  double a, b;  // continuity of value and slope at d0
  EXPECT_NEAR(penalty_force(k, d0 * (1 - 1e-12), d0, a), penalty_force(k, d0 * (1 + 1e-12), d0, b),
              1e-9);
  EXPECT_NEAR(a, b, 1e-6);
  EXPECT_EQ(penalty_force(k, 0.02, 0.0, a), k * 0.02);  // unsmoothed: linear
}

TEST(Coulomb, SticksInsideTheConeAndSlidesOnIt) {
  Vec3 f;
  double tn;
  EXPECT_FALSE(coulomb_return(Vec3::Zero(), Vec3(0.001, 0, 0), 100.0, 0.5, 1.0, f, tn));
  EXPECT_NEAR(f.x(), -0.1, 1e-15);  // elastic slip: -k du
  EXPECT_TRUE(coulomb_return(Vec3::Zero(), Vec3(0.02, 0.01, 0), 100.0, 0.5, 1.0, f, tn));
  EXPECT_NEAR(f.norm(), 0.5, 1e-12);  // on the cone
  EXPECT_NEAR(f.normalized().dot(-Vec3(2, 1, 0).normalized()), 1.0, 1e-12);
  EXPECT_NEAR(friction_coefficient(0.6, 0.4, 0.0, 10.0), 0.6, 1e-15);
  EXPECT_NEAR(friction_coefficient(0.6, 0.4, 1e3, 10.0), 0.4, 1e-12);
  EXPECT_NEAR(friction_coefficient(0.6, 0.4, 0.1, 10.0), 0.4 + 0.2 * std::exp(-1.0), 1e-15);
}

}  // namespace
