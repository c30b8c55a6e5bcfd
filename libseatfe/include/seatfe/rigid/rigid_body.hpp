#pragma once
// A rigid body: mass, principal inertia, centre of mass, orientation and spatial angular
// momentum, and the nodes it carries. Free rotation by a symmetric splitting of the free
// rigid-body Hamiltonian into exact rotations about the principal axes (symplectic: angular
// momentum exact, energy error bounded without drift). Theory: docs/theory/rigid.md.
#include <vector>

#include "seatfe/core/types.hpp"

namespace seatfe::rigid {

struct RigidBody {
  Id part_id = 0;
  double mass = 0.0;
  Vec3 inertia = Vec3::Zero();            ///< principal moments (body frame)
  Vec3 xc = Vec3::Zero();                 ///< centre of mass
  Vec3 vc = Vec3::Zero();                 ///< its velocity (explicit: at the half step)
  Mat3 R = Mat3::Identity();              ///< body (principal) frame to global
  Vec3 L = Vec3::Zero();                  ///< spatial angular momentum about the centre of mass
  std::vector<int> nodes;                 ///< node indices carried by the body
  std::vector<Vec3> r;                    ///< their positions in the body frame
  std::array<bool, 3> fix_translation{};  ///< MAT_RIGID CON1, global axes
  std::array<bool, 3> fix_rotation{};     ///< MAT_RIGID CON2, global axes

  /// Angular velocity in the global frame: omega = R I^-1 R^T L (RB-2).
  Vec3 omega() const;
  /// Kinetic energy: m |vc|^2 / 2 + omega . L / 2 (RB-2).
  double kinetic_energy() const;
  /// Global position of carried node k.
  Vec3 node_position(std::size_t k) const { return xc + R * r[k]; }
};

/// Builds a body from the nodes and their lumped masses at reference coordinates X (3 per
/// node): centre of mass, inertia tensor, its principal frame (RB-1).
RigidBody make_rigid_body(Id part_id, const std::vector<int>& nodes, const std::vector<double>& X,
                          const std::vector<double>& mass);

/// Free rotation over dt with L fixed: symmetric splitting into exact rotations about the
/// principal axes (RB-3). Updates R.
void free_rotation(RigidBody& b, double dt);

/// Sets vc and L from nodal velocities v (3 per node) of the body's nodes (RB-1).
void set_from_node_velocities(RigidBody& b, const std::vector<double>& x,
                              const std::vector<double>& v, const std::vector<double>& mass);

}  // namespace seatfe::rigid
