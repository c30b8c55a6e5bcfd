#pragma once
// Private: one-point low-density foam elements (MAT_57-like, no DAMP), tet4 or hex8 with
// hourglass control, kBatch at a time, one element per SIMD lane (docs/theory/elements.md EL-14;
// materials.md FM-1 to FM-5). The principal stretches come from cyclic Jacobi rotations of
// C = F^T F started in the element's principal frame of the previous call (warm start), so one or
// two sweeps reach the tolerance instead of a closed-form eigen-decomposition per element.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "seatfe/element/solid_block.hpp"
#include "seatfe/material/foam_law.hpp"
#include "solid_batch.hpp"

namespace seatfe::element::detail {

/// Doubles per element of the warm-start frame: the first two principal directions (the third
/// is their cross product).
constexpr int kFrameSize = 6;

/// True where the foam batch kernel applies: one-point tet4 or hex8 blocks of a foam without
/// viscous damping (DAMP needs F^-1 and the wave speed per element: the scalar kernel does it).
inline bool batch_applies(const SolidBlock& b, const material::FoamLaw& law) {
  return (b.npe == 4 || b.npe == 8) && b.ngp == 1 && law.damp() <= 0.0;
}

/// Initial warm-start frames (identity) for n elements.
inline std::vector<double> initial_frames(std::size_t n) {
  std::vector<double> f(n * kFrameSize, 0.0);
  for (std::size_t e = 0; e < n; ++e) {
    f[e * kFrameSize] = 1.0;
    f[e * kFrameSize + 4] = 1.0;
  }
  return f;
}

/// Relative tolerance of the Jacobi iteration: sum of squared off-diagonal terms of V^T C V below
/// tol^2 times the sum of squared diagonal terms (elements.md EL-14).
constexpr double kJacobiTol = 1e-13;
constexpr int kJacobiMaxSweeps = 12;

/// Internal forces of elements e0 .. e0 + kBatch - 1 (e0 a multiple of kBatch) of an NPE-node
/// foam block into f[3 a + i][lane] and det F into J[lane]; L: the block's lanes (make_lanes). `h`
/// is the history (largest W0 so far), `h_new` (may be null) receives max(h, W0(F)); `frame`
/// (kFrameSize per element) is read as the warm start and overwritten with the principal frame
/// found.
template <int NPE>
void foam_batch(const SolidBlock& b, const BlockLanes& L, const material::FoamLaw& law,
                std::size_t e0, const double* x, const double* h, double* h_new, double* frame,
                double (*f)[kBatch], double* J) {
  constexpr int W = kBatch;
  BatchLanes<NPE> d;
  batch_gather<NPE>(b, L, e0, x, d);
  const auto& F = d.F;
  // C = F^T F (symmetric, all nine kept so the rotations index it freely) and det F
  alignas(64) double C[3][3][W], A[3][3][W], V[3][3][W];  // V[i][k]: component k of column i
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        C[i][j][l] = F[0][i][l] * F[0][j][l] + F[1][i][l] * F[1][j][l] + F[2][i][l] * F[2][j][l];
        C[j][i][l] = C[i][j][l];
      }
    J[l] = F[0][0][l] * (F[1][1][l] * F[2][2][l] - F[1][2][l] * F[2][1][l]) +
           F[0][1][l] * (F[1][2][l] * F[2][0][l] - F[1][0][l] * F[2][2][l]) +
           F[0][2][l] * (F[1][0][l] * F[2][1][l] - F[1][1][l] * F[2][0][l]);
  }
  // warm start: the stored frame, re-orthonormalised to first order (|v|^2 = 1 + delta:
  // v (3 - |v|^2) / 2 has |v|^2 = 1 - O(delta^2)); a frame that is not near orthonormal (the
  // first call after an inversion, say) restarts from the identity
  for (int l = 0; l < W; ++l) {
    const double* fr = &frame[(e0 + l) * kFrameSize];
    for (int k = 0; k < 3; ++k) {
      V[0][k][l] = fr[k];
      V[1][k][l] = fr[3 + k];
    }
  }
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    double n0 = V[0][0][l] * V[0][0][l] + V[0][1][l] * V[0][1][l] + V[0][2][l] * V[0][2][l];
    const bool ok0 = std::abs(n0 - 1.0) < 1e-6;
    for (int k = 0; k < 3; ++k) V[0][k][l] = ok0 ? V[0][k][l] * (1.5 - 0.5 * n0) : (k == 0);
    const double p = V[0][0][l] * V[1][0][l] + V[0][1][l] * V[1][1][l] + V[0][2][l] * V[1][2][l];
    for (int k = 0; k < 3; ++k) V[1][k][l] -= p * V[0][k][l];
    const double n1 = V[1][0][l] * V[1][0][l] + V[1][1][l] * V[1][1][l] + V[1][2][l] * V[1][2][l];
    const bool ok1 = ok0 && std::abs(n1 - 1.0) < 1e-6;
    for (int k = 0; k < 3; ++k) V[1][k][l] = ok1 ? V[1][k][l] * (1.5 - 0.5 * n1) : (k == 1);
    V[2][0][l] = V[0][1][l] * V[1][2][l] - V[0][2][l] * V[1][1][l];
    V[2][1][l] = V[0][2][l] * V[1][0][l] - V[0][0][l] * V[1][2][l];
    V[2][2][l] = V[0][0][l] * V[1][1][l] - V[0][1][l] * V[1][0][l];
  }
  // A = V^T C V, A_ij = v_i . (C v_j)
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    double CV[3][3];  // CV[j][k] = (C v_j)_k
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        CV[j][k] = C[k][0][l] * V[j][0][l] + C[k][1][l] * V[j][1][l] + C[k][2][l] * V[j][2][l];
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        A[i][j][l] = V[i][0][l] * CV[j][0] + V[i][1][l] * CV[j][1] + V[i][2][l] * CV[j][2];
        A[j][i][l] = A[i][j][l];
      }
  }
  // Cyclic Jacobi (Golub & Van Loan 2013, sec. 8.5; elements.md EL-14): the rotation in the
  // (p, q) plane with t = tan(theta) = sgn(d) 2 a_pq / (|d| + sqrt(d^2 + 4 a_pq^2)),
  // d = a_qq - a_pp, annihilates a_pq; V accumulates the rotations.
  auto rotate = [&](int p, int q, int r) {
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double apq = A[p][q][l], dd = A[q][q][l] - A[p][p][l];
      const double den = std::abs(dd) + std::sqrt(dd * dd + 4.0 * apq * apq);
      const double t = std::copysign(2.0, dd) * apq / (den > 1e-300 ? den : 1e-300);
      const double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
      A[p][p][l] -= t * apq;
      A[q][q][l] += t * apq;
      A[p][q][l] = A[q][p][l] = 0.0;
      const double arp = A[r][p][l], arq = A[r][q][l];
      A[r][p][l] = A[p][r][l] = c * arp - s * arq;
      A[r][q][l] = A[q][r][l] = s * arp + c * arq;
      for (int k = 0; k < 3; ++k) {
        const double vp = V[p][k][l], vq = V[q][k][l];
        V[p][k][l] = c * vp - s * vq;
        V[q][k][l] = s * vp + c * vq;
      }
    }
  };
  for (int sweep = 0; sweep < kJacobiMaxSweeps; ++sweep) {
    bool done = true;
#pragma omp simd reduction(&& : done)
    for (int l = 0; l < W; ++l) {
      const double off =
          A[0][1][l] * A[0][1][l] + A[0][2][l] * A[0][2][l] + A[1][2][l] * A[1][2][l];
      const double diag =
          A[0][0][l] * A[0][0][l] + A[1][1][l] * A[1][1][l] + A[2][2][l] * A[2][2][l];
      done = done && off <= kJacobiTol * kJacobiTol * diag;
    }
    if (done) break;
    rotate(0, 1, 2);
    rotate(0, 2, 1);
    rotate(1, 2, 0);
  }
  for (int l = 0; l < W; ++l) {
    double* fr = &frame[(e0 + l) * kFrameSize];
    for (int k = 0; k < 3; ++k) {
      fr[k] = V[0][k][l];
      fr[3 + k] = V[1][k][l];
    }
  }
  // principal stretches l_i = sqrt(a_ii); the curve's tau_i and w_i (FM-1, FM-2, FM-4), the
  // unloading factor D(W0, Wmax) and the history (FM-5), lane by lane (table lookups)
  alignas(64) double g[3][W];
  for (int l = 0; l < W; ++l) {
    const std::size_t e = e0 + static_cast<std::size_t>(l);
    double W0 = 0.0, t[3], lam[3];
    for (int i = 0; i < 3; ++i) {
      lam[i] = std::sqrt(std::max(A[i][i][l], 1e-300));
      double wi;
      law.tau_w(lam[i], t[i], wi);
      W0 += wi;
    }
    const double hist = h ? h[e] : 0.0;
    double D = 1.0;
    if (law.has_history()) {
      D = law.unloading_factor(W0, hist);
      if (h_new) h_new[e] = std::max(hist, W0);
    } else if (h_new) {
      h_new[e] = hist;  // no history: carried over
    }
    // S = sum_i D tau_i / l_i N_i N_i^T, P = F S (FM-3), times the point's weight w J0 (EL-2)
    const double w = b.wJ[e] * D;
    for (int i = 0; i < 3; ++i) g[i][l] = w * t[i] / lam[i];
  }
  alignas(64) double P[3][3][W];
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    double S[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        S[i][j] = g[0][l] * V[0][i][l] * V[0][j][l] + g[1][l] * V[1][i][l] * V[1][j][l] +
                  g[2][l] * V[2][i][l] * V[2][j][l];
        S[j][i] = S[i][j];
      }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        P[i][j][l] = F[i][0][l] * S[0][j] + F[i][1][l] * S[1][j] + F[i][2][l] * S[2][j];
  }
  batch_forces<NPE>(b, L, e0, d, P, f);
}

}  // namespace seatfe::element::detail
