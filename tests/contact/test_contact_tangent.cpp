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
  std::vector<contact::StiffnessEntry> K, K_rest;
  std::vector<double> f(x.size(), 0.0);
  cs.evaluate(x.data(), 1.0, f, &K, &K_rest);
  K.insert(K.end(), K_rest.begin(), K_rest.end());  // the whole tangent, symmetric or not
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

/// A 4 x 6 x 2 block (top at z = 0, 2 x 3 x 1 hexahedra) whose top's middle line x = 2 is
/// moved to z = ridge (a ridge, or a valley when negative: facets sloping ridge / 2 either side;
/// the line's nodes are not on the block's sides, so not sharp, CT-2a), and `upper` above it.
Model ridge_and_block(double ridge, BoxSpec upper) {
  BoxSpec lo;
  lo.size = Vec3(4, 6, 2);
  lo.origin = Vec3(0, 0, -2);
  lo.divisions = {2, 3, 1};
  Model m = test::two_blocks_in_contact(lo, upper);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (m.node_ids[i] < 1000 && std::abs(m.coords[i].x() - 2.0) < 1e-12 &&
        std::abs(m.coords[i].z()) < 1e-12)
      m.coords[i].z() = ridge;
  return m;
}

/// A 0.5 x 1 x 1 block over the ridge of ridge_and_block(0.4), its bottom at z = 5.
Model slider_on_ridge() {
  BoxSpec up;
  up.origin = Vec3(2.0, 2.5, 5.0);
  up.size = Vec3(0.5, 1, 1);
  up.divisions = {1, 1, 1};
  return ridge_and_block(0.4, up);
}

/// The contact force on the slider with its centre at x = centre, 0.01 into the ridge.
Vec3 slider_force(contact::ContactSystem& cs, const Model& m, double centre) {
  std::vector<double> x = coords(m), f(x.size(), 0.0);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (m.node_ids[i] >= 1000) {
      x[3 * i] += centre - 2.25;
      x[3 * i + 2] += 0.39 - 5.0;
    }
  cs.evaluate(x.data(), 1.0, f);
  return cs.results()[0].force_on_slave;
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
  for (bool smooth : {false, true}) {  // the facets' normals and the interpolated one (CT-2a)
    contact::ContactOptions o;
    o.scheme = contact::Scheme::Implicit;
    o.smooth_normals = smooth;
    contact::ContactSystem cs(m, {}, o);
    std::vector<double> x = coords(m);
    for (std::size_t i = 0; i < m.num_nodes(); ++i)
      if (m.node_ids[i] >= 1000) x[3 * i + 2] -= 0.002;  // 0.1 % of the segment size
    std::vector<char> all(x.size(), 1);
    EXPECT_LT(tangent_error(cs, x, all, 3), 2e-2) << "smooth normals " << smooth;
    const auto r = cs.results()[0];
    EXPECT_GT(r.active_nodes, 10);
    EXPECT_NEAR((r.force_on_slave + r.force_on_master).norm(), 0.0, 1e-9 * r.force_on_slave.norm());
  }
}

// Nodes tied 0.1 above a ridge (CT-9): in the implicit scheme the gap is measured from the
// master point of the reference configuration (small sliding, CT-9a), so the slave's columns
// are exact; every dof's are exact up to the neglected rotation of the facets' normals.
TEST(ContactTangent, TiedNodesOverARidgeSmallSliding) {
  BoxSpec up;
  up.origin = Vec3(1.5, 2.5, 0.5);
  up.size = Vec3(1, 1, 1);
  up.divisions = {2, 1, 1};  // bottom nodes at x = 1.5, 2 (over the ridge) and 2.5
  Model m = ridge_and_block(0.4, up);
  m.contacts[0].tiebreak = true;
  m.contacts[0].tie_tolerance = 0.25;
  contact::ContactOptions o;
  o.scheme = contact::Scheme::Implicit;
  o.smooth_normals = true;
  contact::ContactSystem cs(m, {}, o);
  std::vector<double> x = coords(m), f0(x.size(), 0.0);
  cs.evaluate(x.data(), 1.0, f0);  // the reference configuration: the ties carry nothing
  EXPECT_LT(Eigen::Map<Eigen::VectorXd>(f0.data(), Eigen::Index(f0.size())).norm(), 1e-12);
  std::vector<char> slave(x.size(), 0), all(x.size(), 1);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (m.node_ids[i] >= 1000) {
      x[3 * i + 2] -= 0.01;  // pressed 0.01 towards the ridge: the ties carry force
      x[3 * i] += 0.003;
      for (int k = 0; k < 3; ++k) slave[3 * i + k] = 1;
    }
  EXPECT_LT(tangent_error(cs, x, slave, 4), 1e-7);
  EXPECT_LT(tangent_error(cs, x, all, 5), 5e-2);
  EXPECT_EQ(cs.results()[0].active_nodes, 6);
}

// A block pressed into a valley (CT-2a, CT-10): the bottom nodes over the valley's line are
// below both facets' planes and project onto their shared edge, not inside a facet. With the
// interpolated normal the gap's gradient there is n - (n . t) t; the facet formula
// (n . nf) nf gives 0.76 of |K v| here, the edge's 0.022: what is left is the neglected
// variation of n and of the facing area with the node.
TEST(ContactTangent, PenetratingNodesOverAValleyEdge) {
  BoxSpec up;
  up.origin = Vec3(1.9, 2.5, -0.41);
  up.size = Vec3(0.2, 1, 1);
  up.divisions = {2, 1, 1};  // bottom nodes at x = 1.9, 2 (over the valley) and 2.1
  Model m = ridge_and_block(-0.4, up);
  contact::ContactOptions o;
  o.scheme = contact::Scheme::Implicit;
  o.smooth_normals = true;
  contact::ContactSystem cs(m, {}, o);
  std::vector<double> x = coords(m);
  std::vector<char> slave(x.size(), 0);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    if (m.node_ids[i] >= 1000) {
      x[3 * i] += 0.001;
      for (int k = 0; k < 3; ++k) slave[3 * i + k] = 1;
    }
  EXPECT_LT(tangent_error(cs, x, slave, 6), 5e-2);
  EXPECT_EQ(cs.results()[0].active_nodes, 6);
}

// A block sliding over a ridge between two master facets 11.3 degrees apart (CT-2a): its bottom
// nodes cross the ridge at x = 2 when the block's centre is at 2.25. With the interpolated master
// normal the force on the block is continuous there; with the facets' own normals its x part
// jumps by twice sin(11.3 deg) of the normal force (the check that the test can fail).
TEST(ContactNormal, ForceIsContinuousAcrossARidge) {
  const Model m = slider_on_ridge();
  auto force = [&](bool smooth, double centre) {
    contact::ContactOptions o;
    o.smooth_normals = smooth;
    contact::ContactSystem cs(m, {}, o);
    return slider_force(cs, m, centre);
  };
  const double e = 1e-4;
  for (bool smooth : {true, false}) {
    const Vec3 a = force(smooth, 2.25 - e), b = force(smooth, 2.25 + e);
    ASSERT_GT(a.z(), 0.0);
    ASSERT_GT(b.z(), 0.0);
    const double jump = std::abs(b.x() - a.x()) / a.z();
    if (smooth)
      EXPECT_LT(jump, 0.02) << a.transpose() << " | " << b.transpose();
    else
      EXPECT_GT(jump, 0.2) << a.transpose() << " | " << b.transpose();
  }
}

}  // namespace

namespace {
// Held pairs (CT-2b): a block pressed 0.01 into a ridge (facets' own normals, so the force's x
// part changes sign where the closest facet does, at x = 2). With the pairs held, its bottom
// nodes moved 1e-4 past the ridge keep the facet they were found on (within 1e-3 of its size
// past its edge); after hold_pairs(true) clears them, the next evaluation finds the other side.
TEST(ContactHold, HeldPairsKeepTheirFacetUntilCleared) {
  const Model m = slider_on_ridge();
  contact::ContactOptions o;
  o.scheme = contact::Scheme::Implicit;
  contact::ContactSystem cs(m, {}, o);
  auto force = [&](double centre) { return slider_force(cs, m, centre); };
  const double e = 1e-4;
  const Vec3 free_left = force(2.25 - e), free_right = force(2.25 + e);
  ASSERT_GT(free_left.z(), 0.0);
  ASSERT_LT(free_left.x() * free_right.x(), 0.0);  // the facet switches without holding
  cs.hold_pairs(true);
  const Vec3 left = force(2.25 - e), held = force(2.25 + e);
  EXPECT_NEAR(left.x(), free_left.x(), 1e-12 * free_left.norm());
  EXPECT_GT(left.x() * held.x(), 0.0);  // kept the left facet past the ridge
  EXPECT_NEAR(held.z(), left.z(), 0.01 * left.z());
  cs.hold_pairs(true);  // cleared: searched again
  const Vec3 again = force(2.25 + e);
  EXPECT_NEAR(again.x(), free_right.x(), 1e-12 * free_right.norm());
  cs.hold_pairs(false);
  EXPECT_NEAR(force(2.25 - e).x(), free_left.x(), 1e-12 * free_left.norm());
}
}  // namespace
