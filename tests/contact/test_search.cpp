// Contact surfaces and search: exterior faces of a box (count and outward orientation), and
// Embree against the brute-force oracle on a random and on a deforming mesh.
#include <gtest/gtest.h>

#include <cstdio>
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

TEST(ExteriorFaces, SurfaceAreasSumToTheBoxArea) {
  BoxSpec s;
  s.size = Vec3(20, 10, 8);
  s.divisions = {5, 2, 4};
  Model m = test::box_model(s, NeoHookean{0.1, 0.45}, 1e-9);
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

TEST(Search, EmbreeFollowsADeformingMesh) {
  Model m = lumpy_box(ElementType::Hex8, {8, 4, 4}, 3);
  const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
  auto emb = contact::make_embree_search(S);
  auto bf = contact::make_brute_force_search(S);
  std::vector<double> x(3 * m.num_nodes());
  std::mt19937 r(5);
  std::uniform_real_distribution<double> u(-3, 23);
  for (int step = 0; step < 30; ++step) {  // refits, and one rebuild per 200 updates
    const double t = 0.1 * step;
    for (std::size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3& c = m.coords[i];
      // bending and twisting, a large smooth deformation
      x[3 * i] = c.x();
      x[3 * i + 1] = c.y() * std::cos(0.05 * t * c.x()) - c.z() * std::sin(0.05 * t * c.x());
      x[3 * i + 2] = c.y() * std::sin(0.05 * t * c.x()) + c.z() * std::cos(0.05 * t * c.x()) +
                     t * 0.02 * c.x() * c.x();
    }
    emb->update(x.data());
    bf->update(x.data());
    for (int q = 0; q < 200; ++q) {
      const Vec3 p(u(r), u(r) * 0.6, u(r) * 0.8);
      contact::SurfaceHit a, b;
      const bool fa = emb->closest(p, 3.0, a), fb = bf->closest(p, 3.0, b);
      ASSERT_EQ(fa, fb) << "step " << step << " query " << q;
      if (fa) {
        EXPECT_NEAR(a.distance2, b.distance2, 1e-12 * (1 + b.distance2));
      }
    }
  }
}

// Small motions (a slow drift and shear, 0.05 mm a step on 2.5 mm segments): the padded boxes
// still hold their segments, so most updates skip the refit, and the hits stay the brute-force
// scan's (CT-3).
TEST(Search, EmbreeSkipsRefitsWhileNodesStayWithinTheMargin) {
  Model m = lumpy_box(ElementType::Hex8, {8, 4, 4}, 3);
  const auto S = contact::build_surface(m, {SurfaceRef::Kind::Part, 1}, "box");
  auto emb = contact::make_embree_search(S);
  auto bf = contact::make_brute_force_search(S);
  std::vector<double> x(3 * m.num_nodes());
  std::mt19937 r(7);
  std::uniform_real_distribution<double> u(-3, 23);
  const int steps = 100;
  for (int step = 0; step < steps; ++step) {
    const double t = 0.05 * step;
    for (std::size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3& c = m.coords[i];
      x[3 * i] = c.x() + t + 0.02 * t * c.z();
      x[3 * i + 1] = c.y();
      x[3 * i + 2] = c.z() - 0.5 * t;
    }
    emb->update(x.data());
    bf->update(x.data());
    for (int q = 0; q < 100; ++q) {
      const Vec3 p(u(r) + t, u(r) * 0.6, u(r) * 0.8 - 0.5 * t);
      contact::SurfaceHit a, b;
      const bool fa = emb->closest(p, 3.0, a), fb = bf->closest(p, 3.0, b);
      ASSERT_EQ(fa, fb) << "step " << step << " query " << q;
      if (fa) {
        EXPECT_NEAR(a.distance2, b.distance2, 1e-12 * (1 + b.distance2));
      }
    }
  }
  std::printf("%d updates, %ld refits\n", steps, emb->refits());
  EXPECT_LT(emb->refits(), steps / 4);
  EXPECT_GE(emb->refits(), 2);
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

}  // namespace
