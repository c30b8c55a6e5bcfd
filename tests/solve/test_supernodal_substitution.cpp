// The supernodal substitutions (quasi_static.md QS-3c), with the values in single precision,
// against a dense solve in double: a factor laid out as CHOLMOD lays out a supernodal one (three
// supernodes, rows below the diagonal blocks not contiguous, a permutation), A = P^T L L^T P; and
// on two threads (QS-3e), the elimination tree split, in single and double precision, on a
// nested-dissection-like factor.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>

#include "solve/supernodal_substitution.hpp"
#include "solve/tree_factor.hpp"

namespace {

using seatfe::test::TreeFactor;
using seatfe::test::view_of;

TEST(FloatSubstitution, SolvesThePermutedSupernodalFactor) {
  // supernode columns {0,1}, {2}, {3,4,5}; their row lists (the diagonal block's rows first)
  const std::vector<int> super = {0, 2, 3, 6};
  const std::vector<std::vector<int>> rows = {{0, 1, 3, 5}, {2, 4}, {3, 4, 5}};
  const int n = 6;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> pi = {0}, px = {0}, srows;
  std::vector<double> x;
  for (int s = 0; s < 3; ++s) {
    const int k1 = super[s], nc = super[s + 1] - k1;
    for (int j = 0; j < nc; ++j)
      for (int r : rows[s]) {
        double v = 0.0;  // the dense block's upper part is stored as zeros
        if (r == k1 + j)
          v = 2.0 + u(gen);
        else if (r > k1 + j)
          v = u(gen);
        L(r, k1 + j) = v;
        x.push_back(v);
      }
    srows.insert(srows.end(), rows[s].begin(), rows[s].end());
    pi.push_back(static_cast<int>(srows.size()));
    px.push_back(static_cast<int>(x.size()));
  }
  const std::vector<int> perm = {4, 0, 5, 2, 1, 3};
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);  // (P v)[k] = v[perm[k]]
  for (int k = 0; k < n; ++k) P(k, perm[k]) = 1.0;
  const Eigen::MatrixXd A = P.transpose() * L * L.transpose() * P;

  const auto view = view_of(n, 3, perm, super, pi, px, srows, x);
  seatfe::solve::detail::FloatSubstitution f;
  EXPECT_FALSE(f.valid());
  f.assign(view);
  ASSERT_TRUE(f.valid());
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd b(n);
    for (int k = 0; k < n; ++k) b[k] = u(gen);
    const Eigen::VectorXd expect = A.ldlt().solve(b);
    Eigen::VectorXd v = b;
    f.solve(v.data());
    // float: about 1e-7 times the condition number (here under 1e3)
    EXPECT_LT((v - expect).norm(), 1e-4 * expect.norm()) << "trial " << trial;
    EXPECT_GT((v - expect).norm(), 0.0);  // it did run in single precision
  }
}

template <typename T>
void two_threads_solve_as_one(double tol) {
  const TreeFactor tf(6);  // 63 supernodes, 126 columns
  const Eigen::MatrixXd A = tf.matrix(tf.L);
  seatfe::solve::detail::SupernodalSubstitution<T> one, two;
  one.assign(tf.view(), 1, 0);
  two.assign(tf.view(), 2, 0);
  EXPECT_EQ(one.threads(), 1);
  ASSERT_EQ(two.threads(), 2);  // the tree was split
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd b(tf.n);
    for (int k = 0; k < tf.n; ++k) b[k] = u(gen);
    const Eigen::VectorXd expect = A.ldlt().solve(b);
    Eigen::VectorXd v1 = b, v2 = b;
    one.solve(v1.data());
    two.solve(v2.data());
    EXPECT_LT((v1 - expect).norm(), tol * expect.norm()) << "trial " << trial;
    EXPECT_LT((v2 - expect).norm(), tol * expect.norm()) << "trial " << trial;
    // the same arithmetic but for the order the top's rows are summed in
    EXPECT_LT((v2 - v1).norm(), 0.1 * tol * expect.norm()) << "trial " << trial;
  }
}

TEST(SupernodalSubstitution, TwoThreadsOnTheSplitTreeSolveAsOneInFloat) {
  two_threads_solve_as_one<float>(1e-5);  // float: 1e-7 times a condition number under 100
}

TEST(SupernodalSubstitution, TwoThreadsOnTheSplitTreeSolveAsOneInDouble) {
  two_threads_solve_as_one<double>(1e-13);
}

// The single-precision factor's substitutions store the values in float and compute in double
// (QS-3c): the preconditioner is the fixed linear operator (P^T L_f L_f^T P)^-1 of the rounded
// factor L_f, so GMRES meets no rounding that changes from one solve to the next. Against
// that operator formed densely, and linear to double precision, on one and two threads.
TEST(FloatSubstitution, IsTheExactInverseOfTheRoundedFactor) {
  const TreeFactor tf(6);
  const Eigen::MatrixXd Af = tf.matrix(tf.L.cast<float>().cast<double>());
  const Eigen::MatrixXd A = tf.matrix(tf.L);
  for (int threads = 1; threads <= 2; ++threads) {
    seatfe::solve::detail::FloatSubstitution f;
    f.assign(tf.view(), threads, 0);
    ASSERT_EQ(f.threads(), threads);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd a(tf.n), b(tf.n);
      for (int k = 0; k < tf.n; ++k) a[k] = u(gen), b[k] = u(gen);
      const double ca = u(gen), cb = u(gen);
      Eigen::VectorXd za = a, zb = b, zc = ca * a + cb * b;
      f.solve(za.data());
      f.solve(zb.data());
      f.solve(zc.data());
      const Eigen::VectorXd expect = Af.ldlt().solve(a);
      EXPECT_LT((za - expect).norm(), 1e-12 * expect.norm()) << threads << " " << trial;
      // the rounded factor's operator differs from the double one by about 1e-7
      EXPECT_GT((za - A.ldlt().solve(a)).norm(), 1e-10 * expect.norm());
      EXPECT_LT((zc - ca * za - cb * zb).norm(), 1e-13 * zc.norm()) << threads << " " << trial;
    }
  }
}

}  // namespace
