// Supernodal substitutions in single precision (docs/theory/quasi_static.md, QS-3c): the
// forward L y = P b and back L^T z = y solves, supernode by supernode, of a CHOLMOD factor whose
// values were rounded to float; memory-bound, so half the bytes is about half the time.
#include "float_substitution.hpp"

#include <algorithm>

namespace seatfe::solve::detail {

void FloatSubstitution::assign(const SupernodalView& L) {
  n_ = L.n;
  nsuper_ = L.nsuper;
  perm_.assign(L.perm, L.perm + L.n);
  super_.assign(L.super, L.super + L.nsuper + 1);
  pi_.assign(L.pi, L.pi + L.nsuper + 1);
  px_.assign(L.px, L.px + L.nsuper + 1);
  rows_.assign(L.rows, L.rows + L.pi[L.nsuper]);
  const std::size_t nx = static_cast<std::size_t>(L.px[L.nsuper]);
  x_.resize(nx);
  std::transform(L.x, L.x + nx, x_.begin(), [](double a) { return static_cast<float>(a); });
  int maxrows = 0;
  for (int s = 0; s < nsuper_; ++s) maxrows = std::max(maxrows, pi_[s + 1] - pi_[s]);
  y_.resize(static_cast<std::size_t>(n_));
  w_.resize(static_cast<std::size_t>(maxrows));
}

void FloatSubstitution::solve(double* v) const {
  float* y = y_.data();
  float* w = w_.data();
  for (int k = 0; k < n_; ++k) y[k] = static_cast<float>(v[perm_[k]]);  // y = P v
  // forward: column j of a supernode's dense block L[:, j] eliminates its unknown from the
  // rows below it (the block's own and, through w, the rows it updates)
  for (int s = 0; s < nsuper_; ++s) {
    const int k1 = super_[s], nc = super_[s + 1] - k1, ns = pi_[s + 1] - pi_[s];
    const int* r = rows_.data() + pi_[s];
    const float* A = x_.data() + px_[s];
    std::copy(y + k1, y + k1 + nc, w);
    std::fill(w + nc, w + ns, 0.0f);
    for (int j = 0; j < nc; ++j) {
      const float* c = A + static_cast<std::size_t>(j) * ns;
      const float wj = w[j] / c[j];
      w[j] = wj;
#pragma omp simd
      for (int i = j + 1; i < ns; ++i) w[i] -= c[i] * wj;
    }
    std::copy(w, w + nc, y + k1);
    for (int i = nc; i < ns; ++i) y[r[i]] += w[i];
  }
  // back: L^T z = y, the supernodes in reverse, each column a dot product with the rows below
  for (int s = nsuper_ - 1; s >= 0; --s) {
    const int k1 = super_[s], nc = super_[s + 1] - k1, ns = pi_[s + 1] - pi_[s];
    const int* r = rows_.data() + pi_[s];
    const float* A = x_.data() + px_[s];
    std::copy(y + k1, y + k1 + nc, w);
    for (int i = nc; i < ns; ++i) w[i] = y[r[i]];
    for (int j = nc - 1; j >= 0; --j) {
      const float* c = A + static_cast<std::size_t>(j) * ns;
      float acc = 0.0f;
#pragma omp simd reduction(+ : acc)
      for (int i = j + 1; i < ns; ++i) acc += c[i] * w[i];
      w[j] = (w[j] - acc) / c[j];
    }
    std::copy(w, w + nc, y + k1);
  }
  for (int k = 0; k < n_; ++k) v[perm_[k]] = static_cast<double>(y[k]);  // v = P^T z
}

}  // namespace seatfe::solve::detail
