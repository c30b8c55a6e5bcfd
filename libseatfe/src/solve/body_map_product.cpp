#include "body_map_product.hpp"

#include <algorithm>
#include <stdexcept>

namespace seatfe::solve::detail {

namespace {

/// Visits the entries of column j of A + B in increasing row order, rows present in both
/// summed: f(row, value).
template <class F>
void merged_column(const Eigen::SparseMatrix<double>& A, const Eigen::SparseMatrix<double>& B,
                   Eigen::Index j, F&& f) {
  Eigen::SparseMatrix<double>::InnerIterator a(A, j), b(B, j);
  while (a || b) {
    if (b && (!a || b.row() < a.row())) {
      f(static_cast<int>(b.row()), b.value());
      ++b;
    } else if (a && (!b || a.row() < b.row())) {
      f(static_cast<int>(a.row()), a.value());
      ++a;
    } else {
      f(static_cast<int>(a.row()), a.value() + b.value());
      ++a;
      ++b;
    }
  }
}

}  // namespace

Eigen::SparseMatrix<double> body_map_product(const Eigen::SparseMatrix<double>& A,
                                             const Eigen::SparseMatrix<double>& B, int nfree,
                                             int neq, const std::vector<BodyMapRow>& rows,
                                             const std::vector<Eigen::Triplet<double>>& C) {
  const Eigen::Index next =
      static_cast<Eigen::Index>(nfree) + static_cast<Eigen::Index>(rows.size());
  if (A.rows() != next || A.cols() != next || B.rows() != next || B.cols() != next)
    throw std::invalid_argument("body_map_product: A and B must be square over the extended dofs");
  const int nb = neq - nfree;  // the bodies' equations
  auto row_of = [&](int i) -> const BodyMapRow& { return rows[std::size_t(i - nfree)]; };
  // K = P^T S P with S = A + B symmetric and P = [I 0; 0 Pr] (free dofs first):
  //   free column c: S's free rows as they are, its rigid rows through Pr^T into the bodies' rows;
  //   body column a: its free rows the body row a of the free columns (symmetry), its body rows
  //   Pr^T S_rr Pr, a dense nb x nb block
  std::vector<int> outer(std::size_t(neq) + 1, 0);
  std::vector<int> inner;
  std::vector<double> value;
  inner.reserve(std::size_t(A.nonZeros() + B.nonZeros()));
  value.reserve(inner.capacity());
  std::vector<double> acc(std::size_t(nb), 0.0);
  std::vector<char> hit(std::size_t(nb), 0);
  std::vector<std::vector<std::pair<int, double>>> body_rows(static_cast<std::size_t>(nb));
  for (int c = 0; c < nfree; ++c) {
    merged_column(A, B, c, [&](int i, double v) {
      if (i < nfree) {
        inner.push_back(i);
        value.push_back(v);
      } else {
        const BodyMapRow& r = row_of(i);
        for (int k = 0; k < r.count; ++k) {
          acc[std::size_t(r.eq[k] - nfree)] += r.coef[k] * v;
          hit[std::size_t(r.eq[k] - nfree)] = 1;
        }
      }
    });
    for (int a = 0; a < nb; ++a)
      if (hit[std::size_t(a)]) {
        inner.push_back(nfree + a);
        value.push_back(acc[std::size_t(a)]);
        body_rows[std::size_t(a)].emplace_back(c, acc[std::size_t(a)]);
        acc[std::size_t(a)] = 0.0;
        hit[std::size_t(a)] = 0;
      }
    outer[std::size_t(c) + 1] = static_cast<int>(inner.size());
  }
  // the bodies' block: Pr^T S_rr Pr over the rigid columns, and C
  std::vector<double> bb(std::size_t(nb) * std::size_t(nb), 0.0);
  std::vector<char> bb_hit(bb.size(), 0);
  for (Eigen::Index j = nfree; j < next; ++j) {
    const BodyMapRow& rj = row_of(static_cast<int>(j));
    merged_column(A, B, j, [&](int i, double v) {
      if (i < nfree) return;
      const BodyMapRow& ri = row_of(i);
      for (int p = 0; p < ri.count; ++p)
        for (int q = 0; q < rj.count; ++q) {
          const std::size_t at = std::size_t(rj.eq[q] - nfree) * std::size_t(nb) +
                                 std::size_t(ri.eq[p] - nfree);  // column-major
          bb[at] += ri.coef[p] * v * rj.coef[q];
          bb_hit[at] = 1;
        }
    });
  }
  for (const auto& t : C) {
    if (t.row() < nfree || t.row() >= neq || t.col() < nfree || t.col() >= neq)
      throw std::invalid_argument("body_map_product: C reaches beyond the bodies' equations");
    const std::size_t at =
        std::size_t(t.col() - nfree) * std::size_t(nb) + std::size_t(t.row() - nfree);
    bb[at] += t.value();
    bb_hit[at] = 1;
  }
  for (int a = 0; a < nb; ++a) {
    for (const auto& [c, v] : body_rows[std::size_t(a)]) {
      inner.push_back(c);
      value.push_back(v);
    }
    for (int i = 0; i < nb; ++i) {
      const std::size_t at = std::size_t(a) * std::size_t(nb) + std::size_t(i);
      if (!bb_hit[at]) continue;
      inner.push_back(nfree + i);
      value.push_back(bb[at]);
    }
    outer[std::size_t(nfree + a) + 1] = static_cast<int>(inner.size());
  }
  Eigen::SparseMatrix<double> K(neq, neq);
  K.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), K.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), K.innerIndexPtr());
  std::copy(value.begin(), value.end(), K.valuePtr());
  return K;
}

}  // namespace seatfe::solve::detail
