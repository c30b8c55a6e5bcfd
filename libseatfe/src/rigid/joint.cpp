#include "seatfe/rigid/joint.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>

namespace seatfe::rigid {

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
  return 0.5 * (j.law.tk.dot(d.cwiseProduct(d)) + j.law.rk.dot(theta.cwiseProduct(theta)));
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
  F2 = Q1 * Vec3(-(j.law.tk.cwiseProduct(d) + j.law.td.cwiseProduct(dd)));
  M2 = Q1 * Vec3(-(j.law.rk.cwiseProduct(theta) + j.law.rd.cwiseProduct(dth)));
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
      Mat3 rx;
      rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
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
  return j.law.tk.maxCoeff() * (inv_m(b1, x1) + inv_m(b2, x2)) +
         j.law.rk.maxCoeff() * (inv_i(b1) + inv_i(b2));
}

}  // namespace seatfe::rigid
