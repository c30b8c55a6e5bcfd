// Supernodal left-looking Cholesky factorisation in single precision (docs/theory/
// quasi_static.md, QS-3f; the method of Ng and Peyton, SIAM J. Sci. Comput. 14 (1993) 1034,
// as CHOLMOD's supernodal factorisation does it, Chen, Davis, Hager and Rajamanickam, ACM
// TOMS 35 (2008) 22): supernode by supernode in the analysis's order, each takes the updates
// of the supernodes below it whose rows reach its columns (a dense product of their rows,
// scattered into its block), then factorises its diagonal block and solves the rows below it.
#include "float_supernodal_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

extern "C" {
void spotrf_(const char* uplo, const int* n, float* a, const int* lda, int* info);
void strsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const float* alpha, const float* a, const int* lda, float* b,
            const int* ldb);
void ssyrk_(const char* uplo, const char* trans, const int* n, const int* k, const float* alpha,
            const float* a, const int* lda, const float* beta, float* c, const int* ldc);
void sgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const float* alpha, const float* a, const int* lda, const float* b, const int* ldb,
            const float* beta, float* c, const int* ldc);
}

namespace seatfe::solve::detail {

void FloatSupernodalCholesky::analyse(const SupernodalView& L, const int* Ap, const int* Ai) {
  n_ = L.n;
  nsuper_ = L.nsuper;
  perm_.assign(L.perm, L.perm + n_);
  super_.assign(L.super, L.super + nsuper_ + 1);
  pi_.assign(L.pi, L.pi + nsuper_ + 1);
  px_.assign(L.px, L.px + nsuper_ + 1);
  rows_.assign(L.rows, L.rows + L.pi[nsuper_]);
  col_super_.resize(static_cast<std::size_t>(n_));
  for (int s = 0; s < nsuper_; ++s)
    for (int k = super_[s]; k < super_[s + 1]; ++k) col_super_[k] = s;
  std::vector<int> iperm(static_cast<std::size_t>(n_));
  for (int k = 0; k < n_; ++k) iperm[perm_[k]] = k;
  // A's entry (i, j), i >= j, is the permuted matrix's (iperm i, iperm j): in the factor's
  // column min of the two, row max, found in that column's supernode's row list (ascending)
  const long nnz = Ap[n_];
  dest_.assign(static_cast<std::size_t>(nnz), -1);
  diag_.assign(static_cast<std::size_t>(nnz), 0);
  for (int j = 0; j < n_; ++j)
    for (int p = Ap[j]; p < Ap[j + 1]; ++p) {
      if (Ai[p] < j) continue;
      const int a = iperm[Ai[p]], b = iperm[j];
      const int col = std::min(a, b), row = std::max(a, b), s = col_super_[col];
      const int* first = rows_.data() + pi_[s];
      const int* last = rows_.data() + pi_[s + 1];
      const int* at = std::lower_bound(first, last, row);
      if (at == last || *at != row) {  // not this analysis's pattern: no float factor
        clear();
        return;
      }
      dest_[p] = px_[s] + static_cast<long>(col - super_[s]) * (last - first) + (at - first);
      diag_[p] = a == b;
    }
  map_.assign(static_cast<std::size_t>(n_), -1);
  x_.assign(static_cast<std::size_t>(px_[nsuper_]), 0.0f);
  head_.assign(static_cast<std::size_t>(nsuper_), -1);
  next_.assign(static_cast<std::size_t>(nsuper_), -1);
  lpos_.assign(static_cast<std::size_t>(nsuper_), 0);
  int maxrows = 0;
  for (int s = 0; s < nsuper_; ++s) maxrows = std::max(maxrows, pi_[s + 1] - pi_[s]);
  rel_.assign(static_cast<std::size_t>(maxrows), 0);
}

long FloatSupernodalCholesky::factorize(const double* Ax, double shift) {
  std::fill(x_.begin(), x_.end(), 0.0f);
  const long nnz = static_cast<long>(dest_.size());
  for (long p = 0; p < nnz; ++p) {
    if (dest_[p] < 0) continue;
    // the shifted matrix A + s |diag A| (QS-3b)
    x_[dest_[p]] = static_cast<float>(diag_[p] ? Ax[p] + shift * std::abs(Ax[p]) : Ax[p]);
  }
  std::fill(head_.begin(), head_.end(), -1);
  const float one = 1.0f, zero = 0.0f;
  for (int s = 0; s < nsuper_; ++s) {
    const int k1 = super_[s], k2 = super_[s + 1], nscol = k2 - k1;
    const int nsrow = pi_[s + 1] - pi_[s];
    const int* Ls = rows_.data() + pi_[s];
    float* Xs = x_.data() + px_[s];
    for (int i = 0; i < nsrow; ++i) map_[Ls[i]] = i;
    // the updates of the supernodes d whose next unused rows lie in s's columns:
    // X_s(rows of d from p, columns of d's rows in [k1, k2)) -= L_d(p:, :) L_d(p:p1, :)^T
    int d = head_[s];
    head_[s] = -1;
    while (d >= 0) {
      const int dnext = next_[d];
      const int ndcol = super_[d + 1] - super_[d], ndrow = pi_[d + 1] - pi_[d];
      const int* Ld = rows_.data() + pi_[d];
      const int p = lpos_[d];
      int p1 = p;
      while (p1 < ndrow && Ld[p1] < k2) ++p1;
      const int m1 = p1 - p, m2 = ndrow - p;  // rows in s's columns; all rows from p
      const float* A1 = x_.data() + px_[d] + p;
      for (int i = 0; i < m2; ++i) rel_[i] = map_[Ld[p + i]];
      if (static_cast<long>(m1) * m2 * ndcol < 4096) {  // small: straight into X_s
        for (int jj = 0; jj < m1; ++jj) {
          float* col = Xs + static_cast<long>(Ld[p + jj] - k1) * nsrow;
          for (int ii = jj; ii < m2; ++ii) {
            float sum = 0.0f;
            for (int k = 0; k < ndcol; ++k)
              sum += A1[ii + static_cast<long>(k) * ndrow] * A1[jj + static_cast<long>(k) * ndrow];
            col[rel_[ii]] -= sum;
          }
        }
      } else {
        const std::size_t csize = static_cast<std::size_t>(m1) * m2;
        if (c_.size() < csize) c_.resize(csize);
        float* C = c_.data();
        ssyrk_("L", "N", &m1, &ndcol, &one, A1, &ndrow, &zero, C, &m2);
        const int mb = m2 - m1;
        if (mb > 0)
          sgemm_("N", "T", &mb, &m1, &ndcol, &one, A1 + m1, &ndrow, A1, &ndrow, &zero, C + m1, &m2);
        for (int jj = 0; jj < m1; ++jj) {
          float* col = Xs + static_cast<long>(Ld[p + jj] - k1) * nsrow;
          const float* cj = C + static_cast<long>(jj) * m2;
          for (int ii = jj; ii < m2; ++ii) col[rel_[ii]] -= cj[ii];
        }
      }
      lpos_[d] = p1;
      if (p1 < ndrow) {  // d's next rows belong to a later supernode's columns
        const int sp = col_super_[Ld[p1]];
        next_[d] = head_[sp];
        head_[sp] = d;
      }
      d = dnext;
    }
    int info = 0;
    spotrf_("L", &nscol, Xs, &nsrow, &info);
    if (info != 0) return k1 + info - 1;
    const int mb = nsrow - nscol;
    if (mb > 0) {
      strsm_("R", "L", "T", "N", &mb, &nscol, &one, Xs, &nsrow, Xs + nscol, &nsrow);
      lpos_[s] = nscol;
      const int sp = col_super_[Ls[nscol]];
      next_[s] = head_[sp];
      head_[sp] = s;
    }
  }
  return n_;
}

SupernodalView FloatSupernodalCholesky::view() const {
  SupernodalView v;
  v.n = n_;
  v.nsuper = nsuper_;
  v.perm = perm_.data();
  v.super = super_.data();
  v.pi = pi_.data();
  v.px = px_.data();
  v.rows = rows_.data();
  v.xf = x_.data();
  return v;
}

}  // namespace seatfe::solve::detail
