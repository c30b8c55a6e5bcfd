#pragma once
// A 6-DOF spring-damper joint between two rigid bodies (a discrete beam, ELFORM 6 with
// MAT_066): translational and rotational stiffness and damping per axis of a local frame that
// turns with the first body. Theory: docs/theory/rigid.md, RB-5.
#include <array>

#include "seatfe/mesh/curve.hpp"
#include "seatfe/mesh/model.hpp"
#include "seatfe/rigid/rigid_body.hpp"

namespace seatfe::rigid {

struct Joint {
  Id beam_id = 0;
  int body1 = -1, body2 = -1;  ///< indices into the bodies
  int n1 = 0, n2 = 0;          ///< the beam's nodes
  LinearDiscreteBeam law;
  Mat3 R1_0 = Mat3::Identity(), R2_0 = Mat3::Identity();  ///< body orientations at t = 0
  Vec3 d0 = Vec3::Zero();  ///< x2 - x1 at t = 0 (the local frame is global at t = 0)
  /// MAT_067 curves per axis (translations, rotations); nullptr: the linear stiffness (RB-8)
  std::array<const Curve*, 6> curve{};
};

/// Spring force (moment) of local axis k (0-2 translations, 3-5 rotations) at deformation x:
/// k x, or the axis's curve continued with its end slopes beyond its points (RB-8).
double axis_force(const Joint& j, int k, double x);
/// Its tangent stiffness d force / d x at x.
double axis_stiffness(const Joint& j, int k, double x);
/// Its elastic energy, the integral of the force from 0 to x (exact for the curves).
double axis_energy(const Joint& j, int k, double x);
/// Its largest tangent stiffness anywhere (for the stable step).
double axis_max_stiffness(const Joint& j, int k);

/// Relative displacement and rotation in the local frame (RB-5): d = Q1^T (x2 - x1) - d0 and
/// theta, the rotation vector of Q1^T Q2, Q_i = R_i R_i0^T the bodies' rotations since t = 0.
void joint_deformation(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                       const Vec3& x2, Vec3& d, Vec3& theta);

/// Elastic energy of the joint: sum over the local axes of k d^2 / 2 and k_r theta^2 / 2 (RB-5).
double joint_energy(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                    const Vec3& x2);

/// Force on node 2 and moment on body 2 (global; node 1 and body 1 take the opposite), with the
/// bodies' velocities for the damping (RB-5).
void joint_load(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                const Vec3& x2, Vec3& F2, Vec3& M2);

/// Bound on the joint's squared frequency (EX-2): stiffness over the effective mass at the
/// joint nodes x1, x2 (1/m + r^2/I_min) and over the least principal inertia; a body with fixed
/// translations (rotations) counts as infinitely heavy (inert).
double joint_frequency_sq(const Joint& j, const RigidBody& b1, const RigidBody& b2, const Vec3& x1,
                          const Vec3& x2);

}  // namespace seatfe::rigid
