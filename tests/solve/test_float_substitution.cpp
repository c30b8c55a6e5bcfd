// The single-precision supernodal substitutions (quasi_static.md QS-3c) against a dense solve
// in double: a factor laid out as CHOLMOD lays out a supernodal one (three supernodes, rows
// below the diagonal blocks not contiguous, a permutation), A = P^T L L^T P.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "solve/float_substitution.hpp"

namespace {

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

  seatfe::solve::detail::SupernodalView view;
  view.n = n;
  view.nsuper = 3;
  view.perm = perm.data();
  view.super = super.data();
  view.pi = pi.data();
  view.px = px.data();
  view.rows = srows.data();
  view.x = x.data();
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

}  // namespace
