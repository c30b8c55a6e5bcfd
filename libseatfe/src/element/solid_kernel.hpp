#pragma once
// Private: the per-element kernels, templated on the material law (no virtual call per point).
// Total Lagrangian: F = sum_a x_a (x) B_a, f_a = sum_g wJ_g P_g B_a (docs/theory/elements.md).
#include <cmath>

#include "seatfe/element/solid_block.hpp"

namespace seatfe::element::detail {

/// Flanagan-Belytschko base vectors h^m_a of the hex8 hourglass modes at the nodes,
/// m = xi eta, eta zeta, zeta xi, xi eta zeta (elements.md EL-7).
constexpr double kHourglassBase[4][8] = {{1, -1, 1, -1, 1, -1, 1, -1},
                                         {1, 1, -1, -1, -1, -1, 1, 1},
                                         {1, -1, -1, 1, -1, 1, 1, -1},
                                         {-1, 1, -1, 1, 1, -1, 1, -1}};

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

/// Internal force of one element, with the node count and point count fixed at compile time;
/// returns min det F over its points. `v` (velocities) may be null; `h_new` receives the updated
/// history when not null.
template <int NPE, int NGP, class L>
double force_t(const SolidBlock& b, const L& law, std::size_t e, const double* X, const double* x,
               const double* v, const double* h, double* fe, double* h_new) {
  double xe[3 * NPE];
  const int* c = &b.conn[e * NPE];
  for (int a = 0; a < NPE; ++a)
    for (int i = 0; i < 3; ++i) xe[3 * a + i] = x[3 * c[a] + i];
  for (int k = 0; k < 3 * NPE; ++k) fe[k] = 0.0;
  double minJ = 1e300;
  for (int g = 0; g < NGP; ++g) {
    const double* Bg = &b.B[(e * NGP + g) * NPE * 3];
    Mat3 F = Mat3::Zero();  // F_ij = sum_a x_ai B_aj (EL-1)
    for (int a = 0; a < NPE; ++a)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) F(i, j) += xe[3 * a + i] * Bg[3 * a + j];
    const double J = F.determinant();
    minJ = std::min(minJ, J);
    if (!(J > 0.0)) return J;
    double hg = h ? h[e * NGP + g] : 0.0;
    Mat3 P;
    if constexpr (std::is_same_v<L, material::FoamLaw>) {
      if (h_new) {
        P = law.stress_update(F, hg);
        h_new[e * NGP + g] = hg;
      } else {
        P = law.stress(F, hg);
      }
      if (v && law.damp() > 0.0) {
        double ve[3 * NPE];
        for (int a = 0; a < NPE; ++a)
          for (int i = 0; i < 3; ++i) ve[3 * a + i] = v[3 * c[a] + i];
        const Mat3 Fdot = def_grad(Bg, ve, NPE);
        P += law.viscous_stress(F, Fdot, b.density, std::cbrt(b.volume[e]));
      }
    } else {
      P = material::pk1(law, F, hg);
      if (h_new) h_new[e * NGP + g] = hg;
    }
    P *= b.wJ[e * NGP + g];
    // f_ai += wJ P_ij B_aj (elements.md, EL-2)
    for (int a = 0; a < NPE; ++a)
      for (int i = 0; i < 3; ++i)
        fe[3 * a + i] += P(i, 0) * Bg[3 * a] + P(i, 1) * Bg[3 * a + 1] + P(i, 2) * Bg[3 * a + 2];
  }
  if constexpr (NPE == 8 && NGP == 1) {
    if (b.has_hourglass()) {
      // q_m = gamma^m . u = gamma^m . x - gamma^m . X; f_a += k sum_m gamma_a^m q_m (EL-5)
      const double* gm = &b.gamma[e * 32];
      const double* gx = &b.gammaX[e * 12];
      const double k = b.khg[e];
      double q[4][3];
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) q[m][i] = -gx[m * 3 + i];
      for (int a = 0; a < 8; ++a)
        for (int m = 0; m < 4; ++m)
          for (int i = 0; i < 3; ++i) q[m][i] += gm[a * 4 + m] * xe[3 * a + i];
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
          fe[3 * a + i] += k * (gm[a * 4] * q[0][i] + gm[a * 4 + 1] * q[1][i] +
                                gm[a * 4 + 2] * q[2][i] + gm[a * 4 + 3] * q[3][i]);
    }
  }
  (void)X;
  return minJ;
}

/// Adds element e's nodal forces onto the global vector: component r of the element at
/// f[r * stride] (stride 1 for an element's own array, kBatch for a lane of a batch).
inline void scatter_forces(const SolidBlock& b, std::size_t e, const double* f, int stride,
                           double* fint) {
  const int* cn = &b.conn[e * static_cast<std::size_t>(b.npe)];
  for (int a = 0; a < b.npe; ++a) {
    double* fn = &fint[3 * static_cast<std::size_t>(cn[a])];
    for (int i = 0; i < 3; ++i) fn[i] += f[(3 * a + i) * stride];
  }
}

/// Calls f with the kernel of block b's element kind: f(kernel) where kernel has the signature
/// of force_t. One dispatch per block, none per element.
template <class L, class Fn>
void with_kernel(const SolidBlock& b, Fn&& f) {
  if (b.npe == 4)
    f(&force_t<4, 1, L>);
  else if (b.ngp == 1)
    f(&force_t<8, 1, L>);
  else
    f(&force_t<8, 8, L>);
}

/// Internal force of one element (runtime dispatch; tests and assembly).
template <class L>
double force(const SolidBlock& b, const L& law, std::size_t e, const double* X, const double* x,
             const double* v, const double* h, double* fe, double* h_new) {
  double J = 0.0;
  with_kernel<L>(b, [&](auto k) { J = k(b, law, e, X, x, v, h, fe, h_new); });
  return J;
}

}  // namespace seatfe::element::detail
