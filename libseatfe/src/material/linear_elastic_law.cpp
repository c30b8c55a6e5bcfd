#include "seatfe/material/linear_elastic_law.hpp"

#include <algorithm>

namespace seatfe::material {

// lambda = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu))  (docs/theory/materials.md, LE-1)
LinearElasticLaw::LinearElasticLaw(const LinearElastic& p)
    : lambda_(p.E * p.nu / ((1.0 + p.nu) * (1.0 - 2.0 * p.nu))), mu_(p.E / (2.0 * (1.0 + p.nu))) {}

double LinearElasticLaw::stability_modulus(const Mat3& F) const {
  // c_max = max(3 K, 2 mu), stiffening with the stretch squared in large strain (EX-2)
  return std::max(3.0 * lambda_ + 2.0 * mu_, 2.0 * mu_) * std::max(1.0, F.squaredNorm() / 3.0);
}

double LinearElasticLaw::energy(const Mat3& F) const {
  // W = lambda/2 (tr E)^2 + mu E:E, E = (F^T F - I)/2  (docs/theory/materials.md, LE-2)
  const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
  const double tr = E.trace();
  return 0.5 * lambda_ * tr * tr + mu_ * E.squaredNorm();
}

Mat3 LinearElasticLaw::stress(const Mat3& F) const {
  // P = F S, S = lambda tr(E) I + 2 mu E  (docs/theory/materials.md, LE-3)
  const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
  const Mat3 S = lambda_ * E.trace() * Mat3::Identity() + 2.0 * mu_ * E;
  return F * S;
}

void LinearElasticLaw::tangent(const Mat3& F, Mat9& A) const {
  // A_iJkL = d_ik S_JL + F_iM C_MJNL F_kN  (docs/theory/materials.md, LE-4)
  const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
  const Mat3 S = lambda_ * E.trace() * Mat3::Identity() + 2.0 * mu_ * E;
  for (int i = 0; i < 3; ++i)
    for (int Jc = 0; Jc < 3; ++Jc)
      for (int k = 0; k < 3; ++k)
        for (int L = 0; L < 3; ++L) {
          // F_iM C_MJNL F_kN with C = lambda d_MJ d_NL + mu (d_MN d_JL + d_ML d_JN)
          double v = lambda_ * F(i, Jc) * F(k, L) + mu_ * F(i, L) * F(k, Jc);
          // mu F_iM d_MN d_JL F_kN = mu (F F^T)_ik d_JL
          if (Jc == L) v += mu_ * F.row(i).dot(F.row(k));
          if (i == k) v += S(Jc, L);
          A(i + 3 * Jc, k + 3 * L) = v;
        }
}

}  // namespace seatfe::material
