// The contact stiffness handed to the quasi-static solver against central differences of the
// contact forces: exact for rigid walls (plane with sticking friction, sphere) and, for a
// deformable pair, exact up to the neglected normal-rotation terms of relative size
// penetration / segment size (docs/theory/contact.md, CT-10).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "seatfe/contact/contact_system.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

Eigen::VectorXd forces(contact::ContactSystem& cs, const std::vector<double>& x) {
  std::vector<double> f(x.size(), 0.0);
  cs.evaluate(x.data(), 1.0, f);
  return Eigen::Map<Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
}

/// max |K v + df/dx v| over max |K v| for random directions v on the dofs `mask` allows.
double tangent_error(contact::ContactSystem& cs, const std::vector<double>& x,
                     const std::vector<char>& mask, unsigned seed) {
  std::vector<contact::StiffnessEntry> K;
  std::vector<double> f(x.size(), 0.0);
  cs.evaluate(x.data(), 1.0, f, &K);
  std::mt19937 r(seed);
  std::normal_distribution<double> n;
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(x.size()));
    for (std::size_t d = 0; d < x.size(); ++d)
      if (mask[d]) v[static_cast<Eigen::Index>(d)] = n(r);
    Eigen::VectorXd Kv = Eigen::VectorXd::Zero(v.size());
    for (const auto& e : K) Kv[e.row] += e.value * v[e.col];
    const double h = 1e-7;
    std::vector<double> xp = x, xm = x;
    for (std::size_t d = 0; d < x.size(); ++d) {
      xp[d] += h * v[static_cast<Eigen::Index>(d)];
      xm[d] -= h * v[static_cast<Eigen::Index>(d)];
    }
    const Eigen::VectorXd df = (forces(cs, xp) - forces(cs, xm)) / (2 * h);
    worst = std::max(worst, (Kv + df).lpNorm<Eigen::Infinity>() / Kv.lpNorm<Eigen::Infinity>());
    if (std::getenv("SEATFE_PRINT"))
      std::printf("tangent error %g, |K v| %g\n", worst, Kv.lpNorm<Eigen::Infinity>());
  }
  return worst;
}

std::vector<double> coords(const Model& m) {
  std::vector<double> x;
  for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
  return x;
}

TEST(ContactTangent, RigidPlaneWithStickingFriction) {
  BoxSpec s;
  s.size = Vec3(4, 4, 2);
  s.divisions = {2, 2, 1};
  Model m = test::box_model(s, NeoHookean{0.5, 0.45}, 1e-9);
  RigidWall w;
  w.id = 1;
  w.tail = Vec3(0, 0, 0.0);
  w.head = Vec3(0.1, 0.05, 1.0);  // tilted plane
  w.friction = 0.8;
  m.rigid_walls.push_back(w);
  contact::ContactSystem cs(m, {}, {contact::Scheme::Implicit});
  std::vector<double> x = coords(m);
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    x[3 * i + 2] -= 0.01;  // into the wall
    x[3 * i] += 1e-5;      // a little slip: sticking
  }
  std::vector<char> all(x.size(), 1);
  const double err = tangent_error(cs, x, all, 1);
  EXPECT_LT(err, 1e-5);
  EXPECT_GT(cs.results()[0].active_nodes, 0);
  EXPECT_EQ(cs.results()[0].sliding_nodes, 0);
}

TEST(ContactTangent, RigidSphere) {
  BoxSpec s;
  s.origin = Vec3(-2, -2, -2);
  s.size = Vec3(4, 4, 2);
  s.divisions = {4, 4, 1};
  Model m = test::box_model(s, NeoHookean{0.5, 0.45}, 1e-9);
  RigidWall w;
  w.id = 1;
  w.shape = RigidWall::Shape::Sphere;
  w.tail = Vec3(0, 0, 9.9);
  w.radius = 10.0;
  m.rigid_walls.push_back(w);
  contact::ContactSystem cs(m, {}, {contact::Scheme::Implicit});
  std::vector<double> x = coords(m);
  std::vector<char> all(x.size(), 1);
  EXPECT_LT(tangent_error(cs, x, all, 2), 1e-5);
  EXPECT_GT(cs.results()[0].active_nodes, 1);
}

TEST(ContactTangent, DeformablePairUpToNormalRotation) {
  BoxSpec lo;
  lo.size = Vec3(6, 6, 2);
  lo.divisions = {3, 3, 1};
  BoxSpec up;
  up.origin = Vec3(0.7, 0.9, 2.0);
  up.size = Vec3(4, 4, 2);
  up.divisions = {4, 4, 1};
  const Model m = test::two_blocks_in_contact(lo, up);
  contact::ContactSystem cs(m, {}, {contact::Scheme::Implicit});
  std::vector<double> x = coords(m);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (m.node_ids[i] >= 1000) x[3 * i + 2] -= 0.002;  // 0.1 % of the segment size
  std::vector<char> all(x.size(), 1);
  EXPECT_LT(tangent_error(cs, x, all, 3), 2e-2);
  const auto r = cs.results()[0];
  EXPECT_GT(r.active_nodes, 10);
  EXPECT_NEAR((r.force_on_slave + r.force_on_master).norm(), 0.0, 1e-9 * r.force_on_slave.norm());
}

}  // namespace
