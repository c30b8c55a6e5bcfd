#pragma once
// Private: one-point Neo-Hookean (decoupled form) elements, tet4 or hex8 with hourglass control,
// kBatch at a time, one element per SIMD lane (docs/theory/elements.md EL-1, EL-2, EL-5, EL-13;
// materials.md NH-2, NH-7). The arithmetic per lane is that of force_t<NPE, 1, NeoHookeanLaw>; only
// the loop order across elements changes, so the lanes vectorise (SSE2: two elements per
// instruction).
#include <cmath>
#include <cstddef>
#include <vector>

#include "seatfe/element/solid_block.hpp"
#include "seatfe/material/neo_hookean_law.hpp"
#include "seatfe/material/power_two_thirds.hpp"
#include "solid_kernel.hpp"

namespace seatfe::element::detail {

constexpr int kBatch = 4;

/// A one-point block's gradients B (3 npe per element) and, for hex8, hX (12) in batch order:
/// value r of the element in lane l of batch q (elements q kBatch + l) at [(q R + r) kBatch + l],
/// R values per element, so the lanes load them without transposing (EL-13).
struct BlockLanes {
  std::vector<double> B, hX;
};

inline BlockLanes make_lanes(const SolidBlock& b) {
  constexpr std::size_t W = kBatch;
  BlockLanes L;
  const std::size_t nq = b.size() / W, RB = 3 * static_cast<std::size_t>(b.npe);
  L.B.resize(nq * RB * W);
  for (std::size_t q = 0; q < nq; ++q)
    for (std::size_t l = 0; l < W; ++l)
      for (std::size_t r = 0; r < RB; ++r) L.B[(q * RB + r) * W + l] = b.B[(q * W + l) * RB + r];
  if (!b.hX.empty()) {
    L.hX.resize(nq * 12 * W);
    for (std::size_t q = 0; q < nq; ++q)
      for (std::size_t l = 0; l < W; ++l)
        for (std::size_t r = 0; r < 12; ++r)
          L.hX[(q * 12 + r) * W + l] = b.hX[(q * W + l) * 12 + r];
  }
  return L;
}

/// True where the batch kernel applies: one-point tet4 or hex8 blocks with a decoupled
/// Neo-Hookean law.
inline bool batch_applies(const SolidBlock& b, const material::NeoHookeanLaw& law) {
  return (b.npe == 4 || b.npe == 8) && b.ngp == 1 && law.form() == NeoHookean::Form::Decoupled;
}

/// Element data of one batch in lanes: nodal coordinates relative to the element's first node
/// (F and the hourglass modes are invariant to the shift; the sums lose less to round-off), the
/// point's gradients, F.
template <int NPE>
struct BatchLanes {
  static constexpr int W = kBatch;
  alignas(64) double xe[3 * NPE][W];
  const double (*B)[W];  // B[3 a + j][lane], in BlockLanes
  alignas(64) double F[3][3][W];
};

/// Gathers elements e0 .. e0 + kBatch - 1 (e0 a multiple of kBatch) into lanes and forms
/// F_ij = sum_a x_ai B_aj (EL-1).
template <int NPE>
void batch_gather(const SolidBlock& b, const BlockLanes& L, std::size_t e0, const double* x,
                  BatchLanes<NPE>& d) {
  constexpr int W = kBatch;
  d.B = reinterpret_cast<const double(*)[W]>(&L.B[e0 * 3 * NPE]);
  for (int l = 0; l < W; ++l) {  // gather, one element per lane
    const int* c = &b.conn[(e0 + l) * NPE];
    const double* x0 = &x[3 * c[0]];
    for (int a = 0; a < NPE; ++a)
      for (int i = 0; i < 3; ++i) d.xe[3 * a + i][l] = x[3 * c[a] + i] - x0[i];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < W; ++l) d.F[i][j][l] = 0.0;
  for (int a = 0; a < NPE; ++a)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
#pragma omp simd
        for (int l = 0; l < W; ++l) d.F[i][j][l] += d.xe[3 * a + i][l] * d.B[3 * a + j][l];
}

/// f_ai = P_ij B_aj (EL-2; P already carries the point's weight w J0) plus, for hex8, the
/// hourglass forces (EL-5 in the form of EL-15), into f[3 a + i][lane]. P is overwritten.
template <int NPE>
void batch_forces(const SolidBlock& b, const BlockLanes& L, std::size_t e0,
                  const BatchLanes<NPE>& d, double (*P)[3][kBatch], double (*f)[kBatch]) {
  constexpr int W = kBatch;
  [[maybe_unused]] alignas(64) double Q[4][3][W];
  constexpr bool hex = NPE == 8;
  const bool hg = b.has_hourglass();
  if constexpr (hex) {
    if (hg) {
      // q_m = gamma^m . x = (h^m . x - F hX_m) / 8 and Q_m = k q_m / 8; the forces
      // k sum_m gamma_a^m q_m = sum_m h_a^m Q_m - (sum_m Q_m (x) hX_m) B_a: the second part
      // joins P (EL-15)
      const auto hx = reinterpret_cast<const double(*)[3][W]>(&L.hX[e0 * 12]);
      alignas(64) double k[W];
      for (int l = 0; l < W; ++l) k[l] = 0.125 * b.khg[e0 + l];
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i)
#pragma omp simd
          for (int l = 0; l < W; ++l) {
            double s = 0.0;
            for (int a = 0; a < 8; ++a) s += kHourglassBase[m][a] * d.xe[3 * a + i][l];
            s -= d.F[i][0][l] * hx[m][0][l] + d.F[i][1][l] * hx[m][1][l] +
                 d.F[i][2][l] * hx[m][2][l];
            Q[m][i][l] = k[l] * 0.125 * s;
          }
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
#pragma omp simd
          for (int l = 0; l < W; ++l)
            P[i][j][l] -= Q[0][i][l] * hx[0][j][l] + Q[1][i][l] * hx[1][j][l] +
                          Q[2][i][l] * hx[2][j][l] + Q[3][i][l] * hx[3][j][l];
    }
  }
  for (int a = 0; a < NPE; ++a)
    for (int i = 0; i < 3; ++i)
#pragma omp simd
      for (int l = 0; l < W; ++l)
        f[3 * a + i][l] = P[i][0][l] * d.B[3 * a][l] + P[i][1][l] * d.B[3 * a + 1][l] +
                          P[i][2][l] * d.B[3 * a + 2][l];
  if constexpr (hex) {
    if (hg)
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
#pragma omp simd
          for (int l = 0; l < W; ++l)
            f[3 * a + i][l] +=
                kHourglassBase[0][a] * Q[0][i][l] + kHourglassBase[1][a] * Q[1][i][l] +
                kHourglassBase[2][a] * Q[2][i][l] + kHourglassBase[3][a] * Q[3][i][l];
  }
}

/// Internal forces of elements e0 .. e0 + kBatch - 1 (e0 a multiple of kBatch) of an NPE-node
/// block into f[3 a + i][lane] and det F into J[lane] (a lane with J <= 0 has no meaningful
/// force). L: the block's lanes (make_lanes).
template <int NPE>
void nh_batch(const SolidBlock& b, const BlockLanes& L, const material::NeoHookeanLaw& law,
              std::size_t e0, const double* x, double (*f)[kBatch], double* J) {
  constexpr int W = kBatch;
  BatchLanes<NPE> d;
  batch_gather<NPE>(b, L, e0, x, d);
  const auto& F = d.F;
  // cofactor cof(F) = J F^-T and the decoupled stress P = mu J^-2/3 (F - I1/3 F^-T)
  // + K (J - 1) J F^-T (NH-2), scaled by the point's weight w J0 (EL-2)
  alignas(64) double P[3][3][W], Jc[W], I1[W], z[W];
  alignas(64) double cof[3][3][W];
  bool near_one = true;
#pragma omp simd reduction(&& : near_one)
  for (int l = 0; l < W; ++l) {
    cof[0][0][l] = F[1][1][l] * F[2][2][l] - F[1][2][l] * F[2][1][l];
    cof[0][1][l] = F[1][2][l] * F[2][0][l] - F[1][0][l] * F[2][2][l];
    cof[0][2][l] = F[1][0][l] * F[2][1][l] - F[1][1][l] * F[2][0][l];
    cof[1][0][l] = F[0][2][l] * F[2][1][l] - F[0][1][l] * F[2][2][l];
    cof[1][1][l] = F[0][0][l] * F[2][2][l] - F[0][2][l] * F[2][0][l];
    cof[1][2][l] = F[0][1][l] * F[2][0][l] - F[0][0][l] * F[2][1][l];
    cof[2][0][l] = F[0][1][l] * F[1][2][l] - F[0][2][l] * F[1][1][l];
    cof[2][1][l] = F[0][2][l] * F[1][0][l] - F[0][0][l] * F[1][2][l];
    cof[2][2][l] = F[0][0][l] * F[1][1][l] - F[0][1][l] * F[1][0][l];
    Jc[l] = F[0][0][l] * cof[0][0][l] + F[0][1][l] * cof[0][1][l] + F[0][2][l] * cof[0][2][l];
    double s = 0.0;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) s += F[i][j][l] * F[i][j][l];
    I1[l] = s;
    near_one = near_one && std::abs(Jc[l] - 1.0) <= 0.1;
  }
  if (near_one) {  // J^-2/3 by the series and two Newton steps, every lane (NH-7)
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double e = Jc[l] - 1.0;
      double t = 1.0 + e * (-1.0 / 3.0 + e * (2.0 / 9.0 + e * (-14.0 / 81.0 + e * (35.0 / 243.0))));
      t = t * (4.0 - Jc[l] * t * t * t) * (1.0 / 3.0);
      t = t * (4.0 - Jc[l] * t * t * t) * (1.0 / 3.0);
      z[l] = t * t;
    }
  } else {
    for (int l = 0; l < W; ++l) z[l] = Jc[l] > 0.0 ? material::pow_minus_two_thirds(Jc[l]) : 0.0;
  }
  const double mu = law.mu(), K = law.bulk();
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    const double w = b.wJ[e0 + l];
    const double c = mu * z[l];
    const double dd = K * (Jc[l] - 1.0) - c * I1[l] / (3.0 * Jc[l]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P[i][j][l] = (c * F[i][j][l] + dd * cof[i][j][l]) * w;
    J[l] = Jc[l];
  }
  batch_forces<NPE>(b, L, e0, d, P, f);
}

}  // namespace seatfe::element::detail
