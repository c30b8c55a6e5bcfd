#pragma once
// Test helpers: supernodal factors laid out as CHOLMOD lays out one (supernodal_substitution.hpp),
// for the substitution and factorisation tests.
#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "solve/supernodal_substitution.hpp"

namespace seatfe::test {

/// the arrays as the substitutions take them (CHOLMOD's layout)
inline seatfe::solve::detail::SupernodalView view_of(
    int n, int nsuper, const std::vector<int>& perm, const std::vector<int>& super,
    const std::vector<int>& pi, const std::vector<int>& px, const std::vector<int>& rows,
    const std::vector<double>& x) {
  seatfe::solve::detail::SupernodalView v;
  v.n = n;
  v.nsuper = nsuper;
  v.perm = perm.data();
  v.super = super.data();
  v.pi = pi.data();
  v.px = px.data();
  v.rows = rows.data();
  v.x = x.data();
  return v;
}

/// a complete binary tree of supernodes of `width` columns each, numbered in postorder
/// (children before parents), each column's rows its own supernode's and all its ancestors'
/// (the fill of a nested dissection); off-diagonal values small enough to keep L well
/// conditioned
struct TreeFactor {
  std::vector<int> super = {0}, pi = {0}, px = {0}, rows, perm;
  std::vector<double> x;
  int n = 0, nsuper = 0, width = 2;
  Eigen::MatrixXd L;
  // numbers the subtree of the given depth, children first; returns its root
  int build(int depth, std::vector<int>& parent) {
    std::vector<int> kids;
    if (depth > 1)
      for (int c = 0; c < 2; ++c) kids.push_back(build(depth - 1, parent));
    const int s = nsuper++;
    for (int k : kids) parent[k] = s;
    super.push_back(super.back() + width);
    return s;
  }
  explicit TreeFactor(int depth, int columns = 2) : width(columns) {
    std::vector<int> parent(std::size_t(1) << depth, -1);
    build(depth, parent);
    n = super.back();
    L = Eigen::MatrixXd::Zero(n, n);
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int s = 0; s < nsuper; ++s) {
      std::vector<int> r;
      for (int k = super[s]; k < super[s + 1]; ++k) r.push_back(k);
      for (int a = parent[s]; a >= 0; a = parent[a])
        for (int k = super[a]; k < super[a + 1]; ++k) r.push_back(k);
      for (int j = super[s]; j < super[s + 1]; ++j)
        for (int row : r) {
          const double v = row == j ? 2.0 + u(gen) : row > j ? 0.6 * u(gen) / width : 0.0;
          L(row, j) = v;
          x.push_back(v);
        }
      rows.insert(rows.end(), r.begin(), r.end());
      pi.push_back(static_cast<int>(rows.size()));
      px.push_back(static_cast<int>(x.size()));
    }
    perm.resize(std::size_t(n));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), gen);
  }
  seatfe::solve::detail::SupernodalView view() const {
    return view_of(n, nsuper, perm, super, pi, px, rows, x);
  }
  // the matrix P^T F F^T P a factor F of this layout and permutation stands for
  Eigen::MatrixXd matrix(const Eigen::MatrixXd& F) const {
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) P(k, perm[k]) = 1.0;
    return P.transpose() * F * F.transpose() * P;
  }
};

}  // namespace seatfe::test
