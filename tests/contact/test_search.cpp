// Contact surfaces and search: exterior faces of a box (count and outward orientation), and
// Embree against the brute-force oracle on a random and on a deforming mesh; exact ties.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <random>

#include "seatfe/contact/closest_point_search.hpp"
#include "seatfe/mesh/exterior_faces.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

Model lumpy_box(ElementType type, std::array<int, 3> div, unsigned seed) {
  BoxSpec s;
  s.size = Vec3(20, 10, 8);
  s.divisions = div;
  s.type = type;
  Model m = test::box_model(s, NeoHookean{0.1, 0.45}, 1e-9);
  std::mt19937 r(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (auto& c : m.coords) c += Vec3(u(r), u(r), u(r));
  return m;
}

TEST(ExteriorFaces, BoxCountAndOutwardNormals) {
  for (ElementType type : {ElementType::Hex8, ElementType::Tet4}) {
    Model m = lumpy_box(type, {4, 3, 2}, 1);
    const auto faces = exterior_faces(m, {1});
    const std::size_t quads = 2 * (4 * 3 + 3 * 2 + 4 * 2);
    EXPECT_EQ(faces.size(), type == ElementType::Hex8 ? quads : 2 * quads);
    const Vec3 centre(10, 5, 4);
    for (const auto& f : faces) {
      auto c = [&](int i) { return m.coords[static_cast<std::size_t>(f.nodes[i])]; };
      const Vec3 n = f.num_nodes == 4 ? Vec3((c(2) - c(0)).cross(c(3) - c(1)))
                                      : Vec3((c(1) - c(0)).cross(c(2) - c(0)));
      Vec3 fc = Vec3::Zero();
      for (int a = 0; a < f.num_nodes; ++a) fc += c(a) / f.num_nodes;
      EXPECT_GT(n.dot(fc - centre), 0.0) << "face of element " << f.element << " points inward";
    }
  }
}

/// The 20 x 10 x 8 mm box, not perturbed.
Model plain_box(std::array<int, 3> div) {
  BoxSpec s;
  s.size = Vec3(20, 10, 8);
  s.divisions = div;
  return test::box_model(s, NeoHookean{0.1, 0.45}, 1e-9);
}

TEST(ExteriorFaces, SurfaceAreasSumToTheBoxArea) {
  Model m = plain_box({5, 2, 4});
  const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
  double A = 0.0;
  for (double a : S.node_area) A += a;
  EXPECT_NEAR(A, 2 * (20 * 10 + 10 * 8 + 20 * 8), 1e-9);
}

void compare_searches(const contact::Surface& S, const std::vector<double>& x, unsigned seed,
                      int& hits) {
  auto emb = contact::make_embree_search(S);
  auto bf = contact::make_brute_force_search(S);
  emb->update(x.data());
  bf->update(x.data());
  std::mt19937 r(seed);
  std::uniform_real_distribution<double> ux(-3, 23), uy(-3, 13), uz(-3, 11), ur(0.5, 4.0);
  for (int q = 0; q < 2000; ++q) {
    const Vec3 p(ux(r), uy(r), uz(r));
    const double rad = ur(r);
    contact::SurfaceHit a, b;
    const bool fa = emb->closest(p, rad, a), fb = bf->closest(p, rad, b);
    ASSERT_EQ(fa, fb) << "query " << q;
    if (!fa) continue;
    ++hits;
    EXPECT_NEAR(a.distance2, b.distance2, 1e-12 * (1 + b.distance2)) << "query " << q;
    EXPECT_LT((a.point - b.point).norm(), 1e-9) << "query " << q;
  }
}

TEST(Search, EmbreeMatchesBruteForceOnRandomMeshes) {
  for (ElementType type : {ElementType::Hex8, ElementType::Tet4}) {
    Model m = lumpy_box(type, {6, 3, 3}, 7);
    const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
    std::vector<double> x;
    for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
    int hits = 0;
    compare_searches(S, x, 11, hits);
    EXPECT_GT(hits, 500);
  }
}

/// Moves the lumpy box through `steps` configurations (`place(t, c)` gives a node's position
/// at pseudo-time t from its reference c), updates both searches and checks `queries` random
/// points per step (shifted by `shift(t)`) against the brute-force oracle. Returns the Embree
/// search's refit count.
long follow_against_oracle(int steps, double dt, int queries, unsigned seed,
                           const std::function<Vec3(double, const Vec3&)>& place,
                           const std::function<Vec3(double)>& shift) {
  Model m = lumpy_box(ElementType::Hex8, {8, 4, 4}, 3);
  const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
  auto emb = contact::make_embree_search(S);
  auto bf = contact::make_brute_force_search(S);
  std::vector<double> x(3 * m.num_nodes());
  std::mt19937 r(seed);
  std::uniform_real_distribution<double> u(-3, 23);
  for (int step = 0; step < steps; ++step) {
    const double t = dt * step;
    for (std::size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3 y = place(t, m.coords[i]);
      for (int k = 0; k < 3; ++k) x[3 * i + k] = y[k];
    }
    emb->update(x.data());
    bf->update(x.data());
    for (int q = 0; q < queries; ++q) {
      const Vec3 p = Vec3(u(r), u(r) * 0.6, u(r) * 0.8) + shift(t);
      contact::SurfaceHit a, b;
      const bool fa = emb->closest(p, 3.0, a), fb = bf->closest(p, 3.0, b);
      EXPECT_EQ(fa, fb) << "step " << step << " query " << q;
      if (fa && fb) {
        EXPECT_NEAR(a.distance2, b.distance2, 1e-12 * (1 + b.distance2));
      }
    }
  }
  return emb->refits();
}

TEST(Search, EmbreeFollowsADeformingMesh) {
  // bending and twisting, a large smooth deformation: refits, and one rebuild per 200
  const auto bend = [](double t, const Vec3& c) {
    const double a = 0.05 * t * c.x();
    return Vec3(c.x(), c.y() * std::cos(a) - c.z() * std::sin(a),
                c.y() * std::sin(a) + c.z() * std::cos(a) + t * 0.02 * c.x() * c.x());
  };
  follow_against_oracle(30, 0.1, 200, 5, bend, [](double) { return Vec3::Zero(); });
}

// Small motions (a slow drift and shear, 0.05 mm a step on 2.5 mm segments): the padded boxes
// still hold their segments, so most updates skip the refit, and the hits stay the brute-force
// scan's (CT-3).
TEST(Search, EmbreeSkipsRefitsWhileNodesStayWithinTheMargin) {
  const int steps = 100;
  const long refits = follow_against_oracle(
      steps, 0.05, 100, 7,
      [](double t, const Vec3& c) {
        return Vec3(c.x() + t + 0.02 * t * c.z(), c.y(), c.z() - 0.5 * t);
      },
      [](double t) { return Vec3(t, 0.0, -0.5 * t); });
  std::printf("%d updates, %ld refits\n", steps, refits);
  EXPECT_LT(refits, steps / 4);
  EXPECT_GE(refits, 2);
}

TEST(Search, ExcludedNodeSkipsItsSegments) {
  Model m = lumpy_box(ElementType::Hex8, {2, 2, 2}, 9);
  const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
  std::vector<double> x;
  for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
  for (auto mk : {contact::make_embree_search, contact::make_brute_force_search}) {
    auto s = mk(S);
    s->update(x.data());
    const int n = S.nodes[0];
    contact::SurfaceHit h;
    ASSERT_TRUE(s->closest(m.coords[n], 100.0, h, n));
    for (int a = 0; a < 4; ++a) EXPECT_NE(S.segments[h.segment][a], n);
    EXPECT_GT(h.distance2, 0.0);
  }
}

// A point beyond a box's corner is equally far (bitwise) from the three faces that meet
// there: both searches take the face the point lies the most over, whatever order the
// segments are tried in (CT-3). The lower index alone (the brute-force scan's order) gives the
// same face for all three points and fails.
TEST(Search, ExactTiesGoToTheFaceThePointIsMostOver) {
  Model m = plain_box({4, 2, 2});
  const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
  std::vector<double> x;
  for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
  const Vec3 corner(20, 10, 8);
  const Vec3 offsets[3] = {{1.0, 0.2, 0.3}, {0.2, 1.0, 0.3}, {0.3, 0.2, 1.0}};
  for (auto mk : {contact::make_embree_search, contact::make_brute_force_search}) {
    auto s = mk(S);
    s->update(x.data());
    for (int k = 0; k < 3; ++k) {
      contact::SurfaceHit h;
      ASSERT_TRUE(s->closest(corner + offsets[k], 5.0, h));
      EXPECT_LT((h.point - corner).norm(), 1e-12);
      EXPECT_NEAR(h.normal[k], 1.0, 1e-12) << "point " << k << ", segment " << h.segment;
    }
  }
}

}  // namespace
