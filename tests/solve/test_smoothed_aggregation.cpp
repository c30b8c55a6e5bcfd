// Smoothed-aggregation multigrid (quasi_static.md QS-3g) on the stiffness of a linear-elastic
// block of trilinear hexahedra, clamped at its base, assembled here independently of the
// library's elements: conjugate gradients preconditioned by one V-cycle converge in a number of
// iterations that does not grow with the mesh (the method's defining property), far below the
// block-Jacobi-preconditioned ones; the V-cycle is a symmetric positive definite operator (so
// conjugate gradients may use it); a size mismatch is reported, not crashed on.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cmath>
#include <cstdio>
#include <functional>

#include "solve/smoothed_aggregation.hpp"

namespace {

using seatfe::solve::detail::SmoothedAggregation;
using SpMat = Eigen::SparseMatrix<double>;

struct Block {
  SpMat K;
  std::vector<int> node, component;
  std::vector<double> xyz;
};

/// n x n x n unit hexahedra of an isotropic solid (Lame lambda, mu), 2 x 2 x 2 Gauss points,
/// the nodes of z = 0 clamped; equations numbered node by node
Block elastic_block(int n, double lambda, double mu) {
  const int np = n + 1;
  auto id = [&](int i, int j, int k) { return (k * np + j) * np + i; };
  std::vector<int> eq(3 * np * np * np, -1);
  Block b;
  int neq = 0;
  for (int k = 0; k < np; ++k)
    for (int j = 0; j < np; ++j)
      for (int i = 0; i < np; ++i) {
        b.xyz.insert(b.xyz.end(), {double(i), double(j), double(k)});
        if (k == 0) continue;
        for (int c = 0; c < 3; ++c) {
          eq[3 * id(i, j, k) + c] = neq++;
          b.node.push_back(id(i, j, k));
          b.component.push_back(c);
        }
      }
  // the element matrix of a unit cube: B^T C B over the Gauss points
  Eigen::Matrix<double, 24, 24> Ke = Eigen::Matrix<double, 24, 24>::Zero();
  const double g = 1.0 / std::sqrt(3.0);
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < 3; ++c) C(a, c) = lambda;
    C(a, a) += 2 * mu;
    C(3 + a, 3 + a) = mu;
  }
  const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int gp = 0; gp < 8; ++gp) {
    const double q[3] = {0.5 + 0.5 * g * ((gp & 1) ? 1 : -1), 0.5 + 0.5 * g * ((gp & 2) ? 1 : -1),
                         0.5 + 0.5 * g * ((gp & 4) ? 1 : -1)};
    Eigen::Matrix<double, 6, 24> B = Eigen::Matrix<double, 6, 24>::Zero();
    for (int a = 0; a < 8; ++a) {
      double d[3];
      for (int x = 0; x < 3; ++x) {
        d[x] = 1.0;
        for (int y = 0; y < 3; ++y) {
          const double f = corner[a][y] ? q[y] : 1.0 - q[y];
          d[x] *= y == x ? (corner[a][y] ? 1.0 : -1.0) : f;
        }
      }
      for (int x = 0; x < 3; ++x) B(x, 3 * a + x) = d[x];
      B(3, 3 * a + 1) = d[2], B(3, 3 * a + 2) = d[1];  // yz
      B(4, 3 * a + 0) = d[2], B(4, 3 * a + 2) = d[0];  // xz
      B(5, 3 * a + 0) = d[1], B(5, 3 * a + 1) = d[0];  // xy
    }
    Ke += B.transpose() * C * B / 8.0;
  }
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int a = 0; a < 8; ++a)
          for (int c = 0; c < 8; ++c)
            for (int x = 0; x < 3; ++x)
              for (int y = 0; y < 3; ++y) {
                const int r = eq[3 * id(i + corner[a][0], j + corner[a][1], k + corner[a][2]) + x];
                const int s = eq[3 * id(i + corner[c][0], j + corner[c][1], k + corner[c][2]) + y];
                if (r >= 0 && s >= 0) t.emplace_back(r, s, Ke(3 * a + x, 3 * c + y));
              }
  b.K.resize(neq, neq);
  b.K.setFromTriplets(t.begin(), t.end());
  return b;
}

/// conjugate gradients on K x = f, preconditioned by M, to 1e-8 of f: the iterations
int pcg(const SpMat& K, const Eigen::VectorXd& f, const std::function<void(double*)>& M) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(f.size()), r = f, z = r;
  M(z.data());
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  for (int it = 1; it <= 2000; ++it) {
    const Eigen::VectorXd Kp = K * p;
    const double a = rz / p.dot(Kp);
    x += a * p;
    r -= a * Kp;
    if (r.norm() <= 1e-8 * f.norm()) return it;
    z = r;
    M(z.data());
    const double rz1 = r.dot(z);
    p = z + (rz1 / rz) * p;
    rz = rz1;
  }
  return 2001;
}

int multigrid_iterations(const Block& b, int* levels = nullptr) {
  SmoothedAggregation::Options o;
  o.max_coarse = 200;  // several levels even on these small blocks
  SmoothedAggregation amg(o);
  amg.set_nodes(b.node, b.component, b.xyz);
  EXPECT_TRUE(amg.setup(b.K)) << amg.error();
  if (levels) *levels = amg.levels();
  const Eigen::VectorXd f = Eigen::VectorXd::Ones(b.K.rows());
  return pcg(b.K, f, [&](double* v) { amg.apply(v); });
}

TEST(SmoothedAggregation, IterationsDoNotGrowWithTheMesh) {
  const double E = 1.0, nu = 0.3;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const Block coarse = elastic_block(8, lambda, mu), fine = elastic_block(16, lambda, mu);
  int lc = 0, lf = 0;
  const int ic = multigrid_iterations(coarse, &lc), jf = multigrid_iterations(fine, &lf);
  EXPECT_GE(lf, 3);  // a hierarchy, not a two-level method
  EXPECT_GT(lf, lc);
  EXPECT_LE(ic, 30);
  EXPECT_LE(jf, 30);
  EXPECT_LE(jf, ic * 3 / 2) << "coarse " << ic << ", fine " << jf;
  // block-Jacobi (the smoother's own preconditioner) on the fine block, for scale
  std::vector<Eigen::Matrix3d> inv(fine.K.rows() / 3);
  for (std::size_t i = 0; i < inv.size(); ++i)
    inv[i] = Eigen::Matrix3d(fine.K.block(3 * i, 3 * i, 3, 3)).inverse();
  const Eigen::VectorXd f = Eigen::VectorXd::Ones(fine.K.rows());
  const int jacobi = pcg(fine.K, f, [&](double* v) {
    for (std::size_t i = 0; i < inv.size(); ++i) {
      Eigen::Map<Eigen::Vector3d> w(v + 3 * i);
      w = inv[i] * Eigen::Vector3d(w);
    }
  });
  EXPECT_GT(jacobi, 4 * jf) << "block Jacobi " << jacobi << ", multigrid " << jf;
  std::printf(
      "CG iterations to 1e-8: multigrid %d (8^3, %d levels), %d (16^3, %d levels); "
      "block Jacobi %d (16^3)\n",
      ic, lc, jf, lf, jacobi);
}

TEST(SmoothedAggregation, VCycleIsSymmetricPositiveDefinite) {
  const Block b = elastic_block(6, 1.0, 0.5);
  SmoothedAggregation::Options o;
  o.max_coarse = 100;
  SmoothedAggregation amg(o);
  amg.set_nodes(b.node, b.component, b.xyz);
  ASSERT_TRUE(amg.setup(b.K)) << amg.error();
  EXPECT_GE(amg.levels(), 2);
  EXPECT_GT(amg.operator_complexity(), 1.0);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(b.K.rows()),
                        y = Eigen::VectorXd::Random(b.K.rows());
  Eigen::VectorXd Mx = x, My = y;
  amg.apply(Mx.data());
  amg.apply(My.data());
  EXPECT_NEAR(x.dot(My), y.dot(Mx), 1e-10 * std::abs(x.dot(My)));
  EXPECT_GT(x.dot(Mx), 0.0);
  EXPECT_GT(y.dot(My), 0.0);
}

TEST(SmoothedAggregation, NamesAMismatchedNodeList) {
  const Block b = elastic_block(2, 1.0, 0.5);
  SmoothedAggregation amg;
  amg.set_nodes({0, 0, 0}, {0, 1, 2}, {0.0, 0.0, 0.0});
  EXPECT_FALSE(amg.setup(b.K));
  EXPECT_FALSE(amg.valid());
  EXPECT_NE(amg.error().find("equation nodes"), std::string::npos) << amg.error();
}

}  // namespace
