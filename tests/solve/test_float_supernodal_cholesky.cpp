// The supernodal Cholesky factorisation in single precision (quasi_static.md QS-3f) against the
// factor it should reproduce: on supernodal trees of CHOLMOD's layout, A = P^T L L^T P handed
// over as a full symmetric sparse matrix (its entries above the diagonal not read), the float
// factor equals L to float's accuracy, with the dense updates by the BLAS (wide supernodes) and
// by hand (narrow ones); a diagonal shift factorises A + s |diag A|; a negative pivot is named
// by its column.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cmath>

#include "solve/float_supernodal_cholesky.hpp"
#include "solve/tree_factor.hpp"

namespace {

using seatfe::solve::detail::FloatSupernodalCholesky;
using seatfe::test::TreeFactor;

Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& A) {
  Eigen::SparseMatrix<double> S = A.sparseView(1e-300, 1.0);
  S.makeCompressed();
  return S;
}

// the largest difference between the float factor's values and the dense factor F's entries
// at the same places (the layout's zeros above each diagonal block included)
double max_error(const TreeFactor& tf, const FloatSupernodalCholesky& f, const Eigen::MatrixXd& F) {
  const auto v = f.view();
  double e = 0.0;
  for (int s = 0; s < tf.nsuper; ++s) {
    const int nrow = tf.pi[s + 1] - tf.pi[s];
    for (int j = tf.super[s]; j < tf.super[s + 1]; ++j)
      for (int i = 0; i < nrow; ++i) {
        const int row = tf.rows[tf.pi[s] + i];
        const double expect = row >= j ? F(row, j) : 0.0;
        e = std::max(e, std::abs(v.xf[tf.px[s] + (j - tf.super[s]) * nrow + i] - expect));
      }
  }
  return e;
}

void reproduces_the_factor(int depth, int width) {
  const TreeFactor tf(depth, width);
  const Eigen::SparseMatrix<double> A = sparse(tf.matrix(tf.L));
  FloatSupernodalCholesky f;
  EXPECT_FALSE(f.analysed());
  f.analyse(tf.view(), A.outerIndexPtr(), A.innerIndexPtr());
  ASSERT_TRUE(f.analysed());
  ASSERT_EQ(f.factorize(A.valuePtr(), 0.0), tf.n);
  const double e = max_error(tf, f, tf.L);
  EXPECT_LT(e, 1e-5 * tf.L.cwiseAbs().maxCoeff());
  EXPECT_GT(e, 0.0);  // it did run in float
  // the substitutions read the values in place (the view's xf)
  EXPECT_EQ(f.view().x, nullptr);
  EXPECT_NE(f.view().xf, nullptr);
}

TEST(FloatSupernodalCholesky, ReproducesTheFactorWithBlasUpdates) {
  reproduces_the_factor(4, 16);  // 15 supernodes of 16 columns: updates of 16 x 48 x 16 and up
}

TEST(FloatSupernodalCholesky, ReproducesTheFactorWithSmallUpdates) {
  reproduces_the_factor(6, 2);  // 63 supernodes of 2 columns: every update by hand
}

TEST(FloatSupernodalCholesky, FactorisesTheShiftedMatrix) {
  const TreeFactor tf(4, 16);
  const Eigen::MatrixXd A = tf.matrix(tf.L);
  const double s = 0.25;
  Eigen::MatrixXd As = A;
  for (int k = 0; k < tf.n; ++k) As(k, k) += s * std::abs(A(k, k));
  // the expected factor: the dense Cholesky of P As P^T
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(tf.n, tf.n);
  for (int k = 0; k < tf.n; ++k) P(k, tf.perm[k]) = 1.0;
  const Eigen::MatrixXd F = (P * As * P.transpose()).llt().matrixL();
  const Eigen::SparseMatrix<double> S = sparse(A);
  FloatSupernodalCholesky f;
  f.analyse(tf.view(), S.outerIndexPtr(), S.innerIndexPtr());
  ASSERT_EQ(f.factorize(S.valuePtr(), s), tf.n);
  EXPECT_LT(max_error(tf, f, F), 1e-5 * F.cwiseAbs().maxCoeff());
  // refactorised unshifted, the same analysis gives L again
  ASSERT_EQ(f.factorize(S.valuePtr(), 0.0), tf.n);
  EXPECT_LT(max_error(tf, f, tf.L), 1e-5 * tf.L.cwiseAbs().maxCoeff());
}

TEST(FloatSupernodalCholesky, NamesTheColumnOfANegativePivot) {
  const TreeFactor tf(4, 16);
  Eigen::MatrixXd A = tf.matrix(tf.L);
  // the factor's column k0 (equation perm[k0]) made negative: the columns before it keep their
  // pivots, so the factorisation stops at k0
  const int k0 = tf.super[9] + 3;
  A(tf.perm[k0], tf.perm[k0]) = -1.0;
  const Eigen::SparseMatrix<double> S = sparse(A);
  FloatSupernodalCholesky f;
  f.analyse(tf.view(), S.outerIndexPtr(), S.innerIndexPtr());
  EXPECT_EQ(f.factorize(S.valuePtr(), 0.0), k0);
}

}  // namespace
