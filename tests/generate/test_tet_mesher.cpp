// The labelled-domain mesher (body.md, BD-5) against closed-form volumes: a ball with a small
// ball of another label inside it, found however small it is, every cell positive.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seatfe/generate/tet_mesher.hpp"

using namespace seatfe;

TEST(TetQuality, RegularTetrahedronIsSqrtTwoThirds) {
  const Vec3 a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1);
  EXPECT_NEAR(generate::tet_quality(a, b, c, d), std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(generate::tet_quality(a, b, c, 0.5 * (a + b)), 0.0, 1e-12);  // flat
}

TEST(TetMesher, BallWithASmallInnerBallKeepsBothVolumes) {
  const double R = 50.0, r = 6.0;
  const Vec3 inner(12.0, -8.0, 5.0);
  generate::LabelledDomain d;
  d.label = [&](const Vec3& p) {
    if (p.norm() >= R) return 0;
    return (p - inner).norm() < r ? 2 : 1;
  };
  d.lo = Vec3::Constant(-60.0);
  d.hi = Vec3::Constant(60.0);
  d.size = [](const Vec3&) { return 8.0; };
  d.facet_distance = 0.3;
  d.seeds = {Vec3::Zero(), inner};
  const generate::TetMesh m = generate::mesh_labelled_domain(d);
  double v1 = 0.0, v2 = 0.0;
  for (std::size_t e = 0; e < m.tets.size(); ++e) {
    const auto& t = m.tets[e];
    const double v = (m.points[t[1]] - m.points[t[0]])
                         .cross(m.points[t[2]] - m.points[t[0]])
                         .dot(m.points[t[3]] - m.points[t[0]]) /
                     6.0;
    ASSERT_GT(v, 0.0);
    (m.labels[e] == 2 ? v2 : v1) += v;
  }
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  // a polyhedron inscribed within facet_distance of the sphere: a little less volume
  EXPECT_NEAR(v1 + v2, ball * R * R * R, 0.03 * ball * R * R * R);
  EXPECT_NEAR(v2, ball * r * r * r, 0.25 * ball * r * r * r);
  EXPECT_LT(v1 + v2, ball * R * R * R);
}

TEST(TetMesher, RefusesAnEmptyBox) {
  generate::LabelledDomain d;
  d.label = [](const Vec3&) { return 1; };
  d.size = [](const Vec3&) { return 1.0; };
  EXPECT_THROW(generate::mesh_labelled_domain(d), std::invalid_argument);
}
