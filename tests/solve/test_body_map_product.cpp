// The one-pass tangent map P^T (A + B) P + C of the rigid bodies (quasi_static.md QS-3a)
// against the same product with dense matrices.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "solve/body_map_product.hpp"

namespace {

using seatfe::solve::detail::body_map_product;
using seatfe::solve::detail::BodyMapRow;
using SpMat = Eigen::SparseMatrix<double>;

// A random symmetric sparse matrix over n indices.
SpMat random_symmetric(int n, double density, std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), p(0.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      if (i != j && p(g) > density) continue;
      const double v = u(g);
      t.emplace_back(i, j, v);
      if (i != j) t.emplace_back(j, i, v);
    }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(BodyMapProduct, MatchesTheDenseProduct) {
  std::mt19937 g(7);
  const int nfree = 23, nbody = 2, neq = nfree + 6 * nbody, nrigid = 15, next = nfree + nrigid;
  const SpMat A = random_symmetric(next, 0.3, g);
  const SpMat B = random_symmetric(next, 0.05, g);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<BodyMapRow> rows(nrigid);
  for (int r = 0; r < nrigid; ++r) {  // node r / 3 of body (r / 3) % 2, axis r % 3
    const int body = (r / 3) % nbody, axis = r % 3;
    BodyMapRow& row = rows[std::size_t(r)];
    row.eq[row.count] = nfree + 6 * body + axis, row.coef[row.count++] = 1.0;
    for (int k = 0; k < 3; ++k)
      if (k != axis) row.eq[row.count] = nfree + 6 * body + 3 + k, row.coef[row.count++] = u(g);
  }
  std::vector<Eigen::Triplet<double>> C;
  for (int a = 0; a < 6 * nbody; ++a) C.emplace_back(nfree + a, nfree + a, 3.0 + a);
  C.emplace_back(nfree + 1, nfree + 7, 0.5);
  C.emplace_back(nfree + 7, nfree + 1, 0.5);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(next, neq);
  for (int i = 0; i < nfree; ++i) P(i, i) = 1.0;
  for (int r = 0; r < nrigid; ++r)
    for (int k = 0; k < rows[std::size_t(r)].count; ++k)
      P(nfree + r, rows[std::size_t(r)].eq[std::size_t(k)]) +=
          rows[std::size_t(r)].coef[std::size_t(k)];
  Eigen::MatrixXd Cd = Eigen::MatrixXd::Zero(neq, neq);
  for (const auto& t : C) Cd(t.row(), t.col()) += t.value();
  const Eigen::MatrixXd ref = P.transpose() * (Eigen::MatrixXd(A) + Eigen::MatrixXd(B)) * P + Cd;
  const SpMat K = body_map_product(A, B, nfree, neq, rows, C);
  ASSERT_EQ(K.rows(), neq);
  ASSERT_EQ(K.cols(), neq);
  EXPECT_LT((Eigen::MatrixXd(K) - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff());
  // columns sorted, both triangles present
  for (int j = 0; j < K.outerSize(); ++j) {
    int last = -1;
    for (SpMat::InnerIterator it(K, j); it; ++it) {
      EXPECT_GT(it.row(), last);
      last = static_cast<int>(it.row());
    }
  }
  EXPECT_LT((Eigen::MatrixXd(K) - Eigen::MatrixXd(SpMat(K.transpose()))).cwiseAbs().maxCoeff(),
            1e-12);
}

TEST(BodyMapProduct, RejectsEntriesOutsideTheBodiesBlock) {
  const SpMat A(6, 6), B(6, 6);
  std::vector<BodyMapRow> rows(3);
  const std::vector<Eigen::Triplet<double>> C = {{0, 0, 1.0}};
  EXPECT_THROW(body_map_product(A, B, 3, 9, rows, C), std::invalid_argument);
  EXPECT_THROW(body_map_product(A, SpMat(5, 5), 3, 9, rows, {}), std::invalid_argument);
}

}  // namespace
