#include "seatfe/rigid/joint.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "seatfe/core/cross_matrix.hpp"

namespace seatfe::rigid {

namespace {

double linear_k(const Joint& j, int k) { return k < 3 ? j.law.tk[k] : j.law.rk[k - 3]; }

/// The curve's unscaled segment index for abscissa u (clamped to the end segments).
std::size_t segment_of(const Curve& c, double u) {
  std::size_t s = 0;
  while (s + 2 < c.a.size() && u > c.a[s + 1]) ++s;
  return s;
}

/// Value of a joint curve at x: the points, continued with the end slopes (RB-8).
double curve_value(const Curve& c, double x) {
  if (c.a.size() < 2) return c.a.empty() ? 0.0 : c.sfo * (c.o[0] + c.offo);
  const double u = x / c.sfa - c.offa;
  const std::size_t s = segment_of(c, u);
  const double m = (c.o[s + 1] - c.o[s]) / (c.a[s + 1] - c.a[s]);
  return c.sfo * (c.o[s] + m * (u - c.a[s]) + c.offo);
}

double curve_slope(const Curve& c, double x) {
  if (c.a.size() < 2) return 0.0;
  const std::size_t s = segment_of(c, x / c.sfa - c.offa);
  return c.sfo / c.sfa * (c.o[s + 1] - c.o[s]) / (c.a[s + 1] - c.a[s]);
}

}  // namespace

double axis_force(const Joint& j, int k, double x) {
  return j.curve[k] ? curve_value(*j.curve[k], x) : linear_k(j, k) * x;
}

double axis_stiffness(const Joint& j, int k, double x) {
  return j.curve[k] ? curve_slope(*j.curve[k], x) : linear_k(j, k);
}

double axis_energy(const Joint& j, int k, double x) {
  if (!j.curve[k]) return 0.5 * linear_k(j, k) * x * x;
  // the integral from 0 to x, trapezoids between the curve's breakpoints (exact: linear pieces)
  const Curve& c = *j.curve[k];
  std::vector<double> at{0.0, x};
  for (double a : c.a) {
    const double xa = c.sfa * (a + c.offa);
    if (xa > std::min(0.0, x) && xa < std::max(0.0, x)) at.push_back(xa);
  }
  std::sort(at.begin(), at.end());
  double W = 0.0;
  for (std::size_t q = 0; q + 1 < at.size(); ++q)
    W += 0.5 * (curve_value(c, at[q]) + curve_value(c, at[q + 1])) * (at[q + 1] - at[q]);
  return x >= 0.0 ? W : -W;  // the sweep ran from x up to 0 when x < 0
}

double axis_max_stiffness(const Joint& j, int k) {
  if (!j.curve[k]) return linear_k(j, k);
  const Curve& c = *j.curve[k];
  double m = 0.0;
  for (std::size_t s = 0; s + 1 < c.a.size(); ++s)
    m = std::max(m, std::abs(c.sfo / c.sfa * (c.o[s + 1] - c.o[s]) / (c.a[s + 1] - c.a[s])));
  return m;
}

void joint_deformation(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                       const Vec3& x2, Vec3& d, Vec3& theta) {
  const Mat3 Q1 = b1.R * j.R1_0.transpose(), Q2 = b2.R * j.R2_0.transpose();
  d = Q1.transpose() * (x2 - x1) - j.d0;  // (RB-5)
  const Eigen::AngleAxisd aa(Mat3(Q1.transpose() * Q2));
  theta = aa.angle() * aa.axis();
}

double joint_energy(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                    const Vec3& x2) {
  Vec3 d, theta;
  joint_deformation(j, b1, b2, x1, x2, d, theta);
  double W = 0.0;  // sum over the local axes of the springs' energies (RB-5, RB-8)
  for (int k = 0; k < 3; ++k) W += axis_energy(j, k, d[k]) + axis_energy(j, 3 + k, theta[k]);
  return W;
}

void joint_load(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                const Vec3& x2, Vec3& F2, Vec3& M2) {
  Vec3 d, theta;
  joint_deformation(j, b1, b2, x1, x2, d, theta);
  const Mat3 Q1 = b1.R * j.R1_0.transpose();
  const Vec3 w1 = b1.omega(), w2 = b2.omega();
  const Vec3 v1 = b1.vc + w1.cross(x1 - b1.xc), v2 = b2.vc + w2.cross(x2 - b2.xc);
  const Vec3 dd = Q1.transpose() * (v2 - v1), dth = Q1.transpose() * (w2 - w1);
  // F = -(K d + C d'), M = -(K_r theta + C_r theta') per local axis, back to global (RB-5)
  Vec3 fl, ml;
  for (int k = 0; k < 3; ++k) {  // the springs, linear or MAT_067 curves (RB-8)
    fl[k] = axis_force(j, k, d[k]);
    ml[k] = axis_force(j, 3 + k, theta[k]);
  }
  F2 = Q1 * Vec3(-(fl + j.law.td.cwiseProduct(dd)));
  M2 = Q1 * Vec3(-(ml + j.law.rd.cwiseProduct(dth)));
}

double joint_frequency_sq(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                          const Vec3& x2) {
  // largest inverse effective mass at the joint node over all directions d: the largest
  // eigenvalue of W = I/m + [r]x^T J^-1 [r]x, J the body's inertia tensor in global axes and
  // r the node's arm from the centre (a translational spring off the centre also turns the
  // body) (RB-5)
  auto inv_m = [](const RigidBody& b, const Vec3& xn) {
    const bool fixed_t = b.fix_translation[0] && b.fix_translation[1] && b.fix_translation[2];
    const bool fixed_r = b.fix_rotation[0] && b.fix_rotation[1] && b.fix_rotation[2];
    Mat3 W = fixed_t ? Mat3::Zero() : Mat3(Mat3::Identity() / b.mass);
    if (!fixed_r && b.inertia.minCoeff() > 0.0) {
      const Vec3 r = xn - b.xc;
      const Mat3 rx = cross_matrix(r);
      const Mat3 Jinv = b.R * b.inertia.cwiseInverse().asDiagonal() * b.R.transpose();
      W += rx.transpose() * Jinv * rx;
    }
    return Eigen::SelfAdjointEigenSolver<Mat3>(W, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  };
  auto inv_i = [](const RigidBody& b) {
    const bool fixed = b.fix_rotation[0] && b.fix_rotation[1] && b.fix_rotation[2];
    const double imin = b.inertia.minCoeff();
    return fixed || !(imin > 0.0) ? 0.0 : 1.0 / imin;
  };
  // the translational and rotational springs act on the same bodies: their bounds add
  // (Gershgorin, as elements and contact springs do, EX-2)
  double kt = 0.0, kr = 0.0;  // the stiffest slope of each kind (RB-8)
  for (int k = 0; k < 3; ++k) {
    kt = std::max(kt, axis_max_stiffness(j, k));
    kr = std::max(kr, axis_max_stiffness(j, 3 + k));
  }
  return kt * (inv_m(b1, x1) + inv_m(b2, x2)) + kr * (inv_i(b1) + inv_i(b2));
}

}  // namespace seatfe::rigid
