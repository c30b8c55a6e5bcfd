// Linear elastic (St. Venant-Kirchhoff in large deformation): Hooke's law in small strain,
// tangent by central differences.
#include <gtest/gtest.h>

#include "seatfe/material/linear_elastic_law.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

TEST(LinearElastic, HookeInSmallStrain) {
  const double E = 200.0, nu = 0.25;
  const material::LinearElasticLaw m(LinearElastic{E, nu});
  const double e = 1e-7;  // uniaxial stress state: eps_11 = e, eps_22 = eps_33 = -nu e
  Mat3 F = Mat3::Identity();
  F(0, 0) += e;
  F(1, 1) -= nu * e;
  F(2, 2) -= nu * e;
  const Mat3 P = m.stress(F);
  EXPECT_NEAR(P(0, 0) / e, E, 1e-4 * E);  // sigma = E eps
  EXPECT_NEAR(P(1, 1) / e, 0.0, 1e-4 * E);
}

TEST(LinearElastic, TangentMatchesFiniteDifferences) {
  const material::LinearElasticLaw m(LinearElastic{10.0, 0.3});
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Mat3 F = test::random_F(seed);
    Mat9 A;
    m.tangent(F, A);
    const double h = 1e-6;
    for (int c = 0; c < 9; ++c) {
      Mat3 Fp = F, Fm = F;
      Fp.data()[c] += h;
      Fm.data()[c] -= h;
      const Mat3 dP = (m.stress(Fp) - m.stress(Fm)) / (2 * h);
      EXPECT_NEAR((m.energy(Fp) - m.energy(Fm)) / (2 * h), m.stress(F).data()[c],
                  1e-6 * m.stress(F).norm());
      for (int r = 0; r < 9; ++r) EXPECT_NEAR(A(r, c), dP.data()[r], 1e-6 * A.norm());
    }
  }
}
