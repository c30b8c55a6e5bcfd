// Supernodal substitutions (docs/theory/quasi_static.md, QS-3c): the forward L y = P b and
// back L^T z = y solves, supernode by supernode, of a CHOLMOD factor, its values in double or
// rounded to float (memory-bound, so half the bytes is less time), the arithmetic in double
// either way (the rounded factor's solve is then one fixed linear operator). On
// several threads (QS-3e) the supernodal elimination tree is split into subtrees, one set per
// thread, below a shared top solved on one.
#include "supernodal_substitution.hpp"

#include <omp.h>

#include <algorithm>
#include <type_traits>

namespace seatfe::solve::detail {

template <typename T>
void SupernodalSubstitution<T>::assign(const SupernodalView& L, int threads, long min_parallel) {
  n_ = L.n;
  nsuper_ = L.nsuper;
  perm_.assign(L.perm, L.perm + L.n);
  super_.assign(L.super, L.super + L.nsuper + 1);
  pi_.assign(L.pi, L.pi + L.nsuper + 1);
  px_.assign(L.px, L.px + L.nsuper + 1);
  rows_.assign(L.rows, L.rows + L.pi[L.nsuper]);
  const std::size_t nx = static_cast<std::size_t>(L.px[L.nsuper]);
  if constexpr (std::is_same_v<T, double>) {
    x_ = L.x;
  } else if (L.xf) {
    own_.clear();
    x_ = L.xf;
  } else {
    own_.resize(nx);
    std::transform(L.x, L.x + nx, own_.begin(), [](double a) { return static_cast<T>(a); });
    x_ = own_.data();
  }
  y_.resize(static_cast<std::size_t>(n_));
  if (threads <= 0) threads = omp_get_max_threads();
  split(static_cast<long>(nx) >= min_parallel ? threads : 1);
  int maxrows = 0;
  for (int s = 0; s < nsuper_; ++s) maxrows = std::max(maxrows, pi_[s + 1] - pi_[s]);
  w_.assign(static_cast<std::size_t>(nthreads_), std::vector<double>(std::size_t(maxrows)));
  ytop_.assign(nthreads_ > 1 ? static_cast<std::size_t>(nthreads_) : 0,
               std::vector<double>(static_cast<std::size_t>(n_), 0.0));
}

// The split (QS-3e): supernode s's parent is the supernode of the first row below its
// diagonal block; a subtree's work is its values' count (each is read once per solve). From
// the roots down, the heaviest candidate subtree moves to the shared top and its children
// become candidates; the candidates are packed onto the threads largest first; the split with
// the least top work plus largest thread's work is kept.
template <typename T>
void SupernodalSubstitution<T>::split(int threads) {
  part_.clear();
  top_.clear();
  top_from_.assign(static_cast<std::size_t>(nsuper_), 0);
  for (int s = 0; s < nsuper_; ++s) top_from_[s] = pi_[s + 1] - pi_[s];
  nthreads_ = 1;
  if (threads < 2 || nsuper_ < 2) return;
  std::vector<int> col_super(static_cast<std::size_t>(n_)), parent(std::size_t(nsuper_), -1);
  for (int s = 0; s < nsuper_; ++s)
    for (int k = super_[s]; k < super_[s + 1]; ++k) col_super[k] = s;
  std::vector<std::vector<int>> children(static_cast<std::size_t>(nsuper_));
  std::vector<double> sub(static_cast<std::size_t>(nsuper_));
  std::vector<int> roots;
  for (int s = 0; s < nsuper_; ++s) {
    const int nc = super_[s + 1] - super_[s], ns = pi_[s + 1] - pi_[s];
    if (ns > nc) parent[s] = col_super[rows_[pi_[s] + nc]];
    sub[s] += px_[s + 1] - px_[s];
    if (parent[s] > s) {  // a parent's columns follow its children's
      sub[parent[s]] += sub[s];
      children[parent[s]].push_back(s);
    } else {
      if (parent[s] >= 0) return;  // not an elimination tree: stay serial
      roots.push_back(s);
    }
  }
  double total = 0.0;
  for (int r : roots) total += sub[r];
  // packs candidates onto the threads (largest first, onto the least loaded); its largest load
  auto pack = [&](std::vector<int> cands, std::vector<int>& bin) {
    std::sort(cands.begin(), cands.end(), [&](int a, int b) { return sub[a] > sub[b]; });
    std::vector<double> load(static_cast<std::size_t>(threads), 0.0);
    bin.assign(cands.size(), 0);
    for (std::size_t k = 0; k < cands.size(); ++k) {
      const auto t = std::min_element(load.begin(), load.end()) - load.begin();
      load[t] += sub[cands[k]];
      bin[k] = static_cast<int>(t);
    }
    return std::pair<std::vector<int>, double>{cands, *std::max_element(load.begin(), load.end())};
  };
  std::vector<int> cands = roots, top, best_cands, best_bin, best_top;
  double top_work = 0.0, best = total;
  for (int iter = 0; iter < 256 && !cands.empty(); ++iter) {
    std::vector<int> bin;
    const auto [sorted, largest] = pack(cands, bin);
    if (top_work + largest < best) {
      best = top_work + largest;
      best_cands = sorted;
      best_bin = bin;
      best_top = top;
    }
    const auto h =
        std::max_element(cands.begin(), cands.end(), [&](int a, int b) { return sub[a] < sub[b]; });
    const int hs = *h;
    if (children[hs].empty()) break;
    cands.erase(h);
    top.push_back(hs);
    top_work += px_[hs + 1] - px_[hs];
    cands.insert(cands.end(), children[hs].begin(), children[hs].end());
  }
  if (best > 0.9 * total) return;  // too little to share
  nthreads_ = threads;
  part_.assign(static_cast<std::size_t>(threads), {});
  for (std::size_t k = 0; k < best_cands.size(); ++k) {
    const int c = best_cands[k], last_col = super_[c + 1] - 1;
    std::vector<int> stack = {c};
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      part_[best_bin[k]].push_back(s);
      // its rows past the subtree's last column belong to the shared top
      const int nc = super_[s + 1] - super_[s];
      const int* r = rows_.data() + pi_[s];
      const int ns = pi_[s + 1] - pi_[s];
      top_from_[s] = static_cast<int>(std::upper_bound(r + nc, r + ns, last_col) - r);
      stack.insert(stack.end(), children[s].begin(), children[s].end());
    }
  }
  for (auto& p : part_) std::sort(p.begin(), p.end());
  top_ = best_top;
  std::sort(top_.begin(), top_.end());
}

namespace {

// The dense kernels of one supernode: its nc x nc lower-triangular diagonal block D and the
// rectangular block B of the m rows below, both column-major in the supernode's ns rows.
// Memory-bound: B's columns four at a time, so w below is read and written once per four
// columns (a gemv's blocking) instead of once per column. Compiled twice, the AVX2/FMA clone
// chosen at load time where the processor has them (elements.md EL-9 does the same).

// forward: D z = w[0..nc) in place, then w[nc..ns) -= B z; the values stored as T, the
// arithmetic in double (QS-3c)
template <typename T>
__attribute__((target_clones("avx2,fma", "default"))) void forward_kernel(const T* A, int nc,
                                                                          int ns, double* w) {
  for (int j = 0; j < nc; ++j) {
    const T* c = A + static_cast<std::size_t>(j) * ns;
    const double wj = w[j] / c[j];
    w[j] = wj;
    for (int i = j + 1; i < nc; ++i) w[i] -= c[i] * wj;
  }
  int j = 0;
  for (; j + 4 <= nc; j += 4) {
    const T* c0 = A + static_cast<std::size_t>(j) * ns;
    const T *c1 = c0 + ns, *c2 = c1 + ns, *c3 = c2 + ns;
    const double w0 = w[j], w1 = w[j + 1], w2 = w[j + 2], w3 = w[j + 3];
#pragma omp simd
    for (int i = nc; i < ns; ++i)
      w[i] -= double(c0[i]) * w0 + double(c1[i]) * w1 + double(c2[i]) * w2 + double(c3[i]) * w3;
  }
  for (; j < nc; ++j) {
    const T* c = A + static_cast<std::size_t>(j) * ns;
    const double wj = w[j];
#pragma omp simd
    for (int i = nc; i < ns; ++i) w[i] -= double(c[i]) * wj;
  }
}

// w[j] -= sum over rows [from, to) of A(i, j) w[i], for the columns j in [j0, j1): four
// columns at a time, four independent sums (one sum alone waits on each of its additions);
// inlined into the kernels' clones
template <typename T>
__attribute__((always_inline)) inline void subtract_products(const T* A, int ns, int j0, int j1,
                                                             int from, int to, double* w) {
  int j = j0;
  for (; j + 4 <= j1; j += 4) {
    const T* c0 = A + static_cast<std::size_t>(j) * ns;
    const T *c1 = c0 + ns, *c2 = c1 + ns, *c3 = c2 + ns;
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
#pragma omp simd reduction(+ : a0, a1, a2, a3)
    for (int i = from; i < to; ++i) {
      a0 += double(c0[i]) * w[i];
      a1 += double(c1[i]) * w[i];
      a2 += double(c2[i]) * w[i];
      a3 += double(c3[i]) * w[i];
    }
    w[j] -= a0, w[j + 1] -= a1, w[j + 2] -= a2, w[j + 3] -= a3;
  }
  for (; j < j1; ++j) {
    const T* c = A + static_cast<std::size_t>(j) * ns;
    double a = 0.0;
#pragma omp simd reduction(+ : a)
    for (int i = from; i < to; ++i) a += double(c[i]) * w[i];
    w[j] -= a;
  }
}

// back: w[0..nc) -= B^T w[nc..ns), then D^T z = w[0..nc) in place, the diagonal block from its
// last column four at a time: the four columns' products with the rows solved below them
// together, then their own 4 x 4 triangle
template <typename T>
__attribute__((target_clones("avx2,fma", "default"))) void back_kernel(const T* A, int nc, int ns,
                                                                       double* w) {
  subtract_products(A, ns, 0, nc, nc, ns, w);
  for (int hi = nc; hi > 0;) {
    const int lo = std::max(0, hi - 4);
    subtract_products(A, ns, lo, hi, hi, nc, w);
    for (int k = hi - 1; k >= lo; --k) {
      const T* c = A + static_cast<std::size_t>(k) * ns;
      double a = 0.0;
      for (int i = k + 1; i < hi; ++i) a += double(c[i]) * w[i];
      w[k] = (w[k] - a) / c[k];
    }
    hi = lo;
  }
}

}  // namespace

template <typename T>
void SupernodalSubstitution<T>::forward(int s, double* y, double* w, double* ytop, int top) const {
  // the supernode's columns of y solved; the rows below it updated through w: in y where this
  // thread owns them, from `top` on into ytop
  const int k1 = super_[s], nc = super_[s + 1] - k1, ns = pi_[s + 1] - pi_[s];
  const int* r = rows_.data() + pi_[s];
  std::copy(y + k1, y + k1 + nc, w);
  std::fill(w + nc, w + ns, 0.0);
  forward_kernel(x_ + px_[s], nc, ns, w);
  std::copy(w, w + nc, y + k1);
  for (int i = nc; i < top; ++i) y[r[i]] += w[i];
  for (int i = top; i < ns; ++i) ytop[r[i]] += w[i];
}

template <typename T>
void SupernodalSubstitution<T>::back(int s, double* y, double* w) const {
  // L^T z = y: the supernode's columns from the solved rows below it
  const int k1 = super_[s], nc = super_[s + 1] - k1, ns = pi_[s + 1] - pi_[s];
  const int* r = rows_.data() + pi_[s];
  std::copy(y + k1, y + k1 + nc, w);
  for (int i = nc; i < ns; ++i) w[i] = y[r[i]];
  back_kernel(x_ + px_[s], nc, ns, w);
  std::copy(w, w + nc, y + k1);
}

template <typename T>
void SupernodalSubstitution<T>::solve(double* v) const {
  double* y = y_.data();
  for (int k = 0; k < n_; ++k) y[k] = v[perm_[k]];  // y = P v
  if (nthreads_ == 1) {
    double* w = w_[0].data();
    for (int s = 0; s < nsuper_; ++s) forward(s, y, w, nullptr, top_from_[s]);
    for (int s = nsuper_ - 1; s >= 0; --s) back(s, y, w);
  } else {
    // the subtrees forward, each thread's updates of the top's rows kept apart; summed in
    // thread order (the same split gives the same rounding), the top on one thread both ways,
    // then the subtrees back: they read the top's solved rows and write only their own
#pragma omp parallel num_threads(nthreads_)
    {
      const int t = omp_get_thread_num();
      // (a team smaller than asked for takes the parts in turn: they are independent)
      for (int p = t; p < nthreads_; p += omp_get_num_threads())
        for (int s : part_[p]) forward(s, y, w_[p].data(), ytop_[p].data(), top_from_[s]);
    }
    for (int s : top_)
      for (int k = super_[s]; k < super_[s + 1]; ++k)
        for (int t = 0; t < nthreads_; ++t) {
          y[k] += ytop_[t][k];
          ytop_[t][k] = 0.0;
        }
    double* w = w_[0].data();
    for (int s : top_) forward(s, y, w, nullptr, pi_[s + 1] - pi_[s]);
    for (auto it = top_.rbegin(); it != top_.rend(); ++it) back(*it, y, w);
#pragma omp parallel num_threads(nthreads_)
    {
      const int t = omp_get_thread_num();
      for (int p = t; p < nthreads_; p += omp_get_num_threads())
        for (auto it = part_[p].rbegin(); it != part_[p].rend(); ++it) back(*it, y, w_[p].data());
    }
  }
  for (int k = 0; k < n_; ++k) v[perm_[k]] = y[k];  // v = P^T z
}

template class SupernodalSubstitution<float>;
template class SupernodalSubstitution<double>;

}  // namespace seatfe::solve::detail
