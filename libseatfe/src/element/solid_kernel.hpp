#pragma once
// Private: the per-element kernels, templated on the material law (no virtual call per point).
// Total Lagrangian: F = sum_a x_a (x) B_a, f_a = sum_g wJ_g P_g B_a (docs/theory/elements.md).
#include <cmath>

#include "seatfe/element/solid_block.hpp"

namespace seatfe::element::detail {

inline const double* grad(const SolidBlock& b, std::size_t e, int g) {
  return &b.B[((e * b.ngp) + g) * b.npe * 3];
}

/// F_ij = sum_a x_ai B_aj (elements.md, EL-1)
inline Mat3 def_grad(const double* Bg, const double* xe, int npe) {
  Mat3 F = Mat3::Zero();
  for (int a = 0; a < npe; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += xe[3 * a + i] * Bg[3 * a + j];
  return F;
}

inline void gather(const SolidBlock& b, std::size_t e, const double* x, double* xe) {
  const int* c = &b.conn[e * b.npe];
  for (int a = 0; a < b.npe; ++a)
    for (int i = 0; i < 3; ++i) xe[3 * a + i] = x[3 * c[a] + i];
}

/// Hourglass force f_ai += k sum_m gamma_am (sum_b gamma_bm u_bi) (elements.md, EL-5)
inline void add_hourglass(const SolidBlock& b, std::size_t e, const double* ue, double* fe) {
  const double* gm = &b.gamma[e * 32];
  const double k = b.khg[e];
  for (int m = 0; m < 4; ++m) {
    double q[3] = {0, 0, 0};
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) q[i] += gm[a * 4 + m] * ue[3 * a + i];
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) fe[3 * a + i] += k * gm[a * 4 + m] * q[i];
  }
}

/// Internal force of one element; returns min det F over its points. `v` may be null.
template <class L>
double force(const SolidBlock& b, const L& law, std::size_t e, const double* X, const double* x,
             const double* v, const double* h, double* fe, double* h_new) {
  double xe[24], ue[24];
  gather(b, e, x, xe);
  const int n3 = 3 * b.npe;
  for (int k = 0; k < n3; ++k) fe[k] = 0.0;
  double minJ = 1e300;
  for (int g = 0; g < b.ngp; ++g) {
    const double* Bg = grad(b, e, g);
    const Mat3 F = def_grad(Bg, xe, b.npe);
    const double J = F.determinant();
    minJ = std::min(minJ, J);
    if (!(J > 0.0)) return J;
    const double hg = h ? h[e * b.ngp + g] : 0.0;
    Mat3 P = material::pk1(law, F, hg);
    if constexpr (std::is_same_v<L, material::FoamLaw>) {
      if (v && law.damp() > 0.0) {
        double ve[24];
        gather(b, e, v, ve);
        const Mat3 Fdot = def_grad(Bg, ve, b.npe);
        const double len = std::cbrt(b.volume[e]);
        P += law.viscous_stress(F, Fdot, b.density, len);
      }
    }
    if (h_new) h_new[e * b.ngp + g] = material::update_history(law, F, hg);
    const double w = b.wJ[e * b.ngp + g];
    // f_ai += wJ P_ij B_aj (elements.md, EL-2)
    for (int a = 0; a < b.npe; ++a)
      for (int i = 0; i < 3; ++i)
        fe[3 * a + i] += w * (P(i, 0) * Bg[3 * a] + P(i, 1) * Bg[3 * a + 1] +
                              P(i, 2) * Bg[3 * a + 2]);
  }
  if (b.has_hourglass()) {
    const int* c = &b.conn[e * b.npe];
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) ue[3 * a + i] = xe[3 * a + i] - X[3 * c[a] + i];
    add_hourglass(b, e, ue, fe);
  }
  return minJ;
}

}  // namespace seatfe::element::detail
