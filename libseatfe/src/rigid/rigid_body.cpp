#include "seatfe/rigid/rigid_body.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "seatfe/core/error.hpp"

namespace seatfe::rigid {

namespace {
Vec3 at(const std::vector<double>& x, int n) {
  return Vec3(x[3 * static_cast<std::size_t>(n)], x[3 * static_cast<std::size_t>(n) + 1],
              x[3 * static_cast<std::size_t>(n) + 2]);
}
/// Rotation by angle a about body axis i (Rodrigues for a coordinate axis).
Mat3 axis_rotation(int i, double a) {
  Mat3 Q = Mat3::Identity();
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  const double c = std::cos(a), s = std::sin(a);
  Q(j, j) = c;
  Q(j, k) = -s;
  Q(k, j) = s;
  Q(k, k) = c;
  return Q;
}
}  // namespace

Vec3 RigidBody::omega() const {
  const Vec3 Pi = R.transpose() * L;  // body-frame angular momentum
  Vec3 w;
  for (int i = 0; i < 3; ++i) w[i] = inertia[i] > 0.0 ? Pi[i] / inertia[i] : 0.0;
  return R * w;  // omega = R I^-1 R^T L (RB-2)
}

double RigidBody::kinetic_energy() const {
  return 0.5 * mass * vc.squaredNorm() + 0.5 * omega().dot(L);  // (RB-2)
}

RigidBody make_rigid_body(Id part_id, const std::vector<int>& nodes, const std::vector<double>& X,
                          const std::vector<double>& mass) {
  RigidBody b;
  b.part_id = part_id;
  b.nodes = nodes;
  for (int n : nodes) {
    b.mass += mass[static_cast<std::size_t>(n)];
    b.xc += mass[static_cast<std::size_t>(n)] * at(X, n);
  }
  if (!(b.mass > 0.0))
    throw InputError("", "rigid body of part " + std::to_string(part_id) + " has no mass");
  b.xc /= b.mass;
  // inertia of the lumped masses about the centre: J = sum m (|r|^2 I - r r^T) (RB-1)
  Mat3 J = Mat3::Zero();
  for (int n : nodes) {
    const Vec3 d = at(X, n) - b.xc;
    J += mass[static_cast<std::size_t>(n)] *
         (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(J);
  b.inertia = es.eigenvalues();
  b.R = es.eigenvectors();
  if (b.R.determinant() < 0.0) b.R.col(2) *= -1.0;  // a proper rotation
  for (int n : nodes) b.r.push_back(b.R.transpose() * (at(X, n) - b.xc));
  return b;
}

void free_rotation(RigidBody& b, double dt) {
  // H = sum Pi_i^2 / (2 I_i): the flow of each term rotates the body about its axis i by
  // phi = t Pi_i / I_i with L fixed; Strang splitting 1 2 3 2 1 (RB-3). A zero moment (a point
  // or a line of masses) has no rotation about that axis.
  auto sub = [&](int i, double h) {
    if (!(b.inertia[i] > 1e-14 * b.inertia.maxCoeff())) return;
    const Vec3 Pi = b.R.transpose() * b.L;
    b.R = b.R * axis_rotation(i, h * Pi[i] / b.inertia[i]);
  };
  sub(0, 0.5 * dt);
  sub(1, 0.5 * dt);
  sub(2, dt);
  sub(1, 0.5 * dt);
  sub(0, 0.5 * dt);
}

void set_from_node_velocities(RigidBody& b, const std::vector<double>& x,
                              const std::vector<double>& v, const std::vector<double>& mass) {
  Vec3 P = Vec3::Zero();
  for (int n : b.nodes) P += mass[static_cast<std::size_t>(n)] * at(v, n);
  b.vc = P / b.mass;
  b.L.setZero();
  for (int n : b.nodes)  // L = sum m (x - xc) x (v - vc) (RB-1)
    b.L += mass[static_cast<std::size_t>(n)] * (at(x, n) - b.xc).cross(at(v, n) - b.vc);
}

}  // namespace seatfe::rigid
