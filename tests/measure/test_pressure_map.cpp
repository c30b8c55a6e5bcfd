// Pressure maps from contact nodal forces (measures.md, MS-2): a uniform pressure on a surface
// meshed like the mat gives the same pressure in every covered sensor, forces are conserved on
// a mesh that does not match the mat, and tension counts as zero.
#include <gtest/gtest.h>

#include "seatfe/contact/surface.hpp"
#include "seatfe/measure/pressure_map.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

struct Plate {
  Model model;
  contact::Surface surface;
};

/// A foam-like block whose top (z = 0) is the loaded surface, nx x ny faces over lx x ly mm.
Plate plate(double lx, double ly, int nx, int ny, const Vec3& origin = Vec3::Zero()) {
  Plate p;
  BoxSpec s;
  s.origin = origin + Vec3(0, 0, -10);
  s.size = Vec3(lx, ly, 10);
  s.divisions = {nx, ny, 1};
  BoxGrid g;
  p.model = test::box_model(s, LinearElastic{1.0, 0.3}, 1e-9, 1, &g);
  SegmentSet ss;
  ss.id = 1;
  const auto top = g.face(2, 1);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      ss.segments.push_back(
          {g.node(i, j, 1), g.node(i + 1, j, 1), g.node(i + 1, j + 1, 1), g.node(i, j + 1, 1)});
  p.model.segment_sets.push_back(ss);
  p.surface = contact::build_surface(p.model, {SurfaceRef::Kind::SegmentSet, 1}, "top");
  return p;
}

/// Nodal forces of a uniform pressure q (MPa) pushing down: each node's tributary area x q.
contact::SurfaceLoad uniform_load(const contact::Surface& s, double q) {
  contact::SurfaceLoad L;
  L.surface = &s;
  L.node_force.assign(3 * s.nodes.size(), 0.0);
  for (std::size_t i = 0; i < s.nodes.size(); ++i) L.node_force[3 * i + 2] = -q * s.node_area[i];
  return L;
}

TEST(PressureMap, UniformPressureOnAMatchingMeshIsUniform) {
  // 8 x 6 faces of 12.7 mm under an 8 x 6 mat: 5 kPa everywhere, exactly
  Plate p = plate(8 * 12.7, 6 * 12.7, 8, 6);
  measure::MatPlacement mat;
  mat.rows = 8;
  mat.cols = 6;
  const auto map = measure::pressure_map(mat, uniform_load(p.surface, 5e-3), p.model.coords);
  for (double v : map.kpa) EXPECT_NEAR(v, 5.0, 1e-9);
  EXPECT_NEAR(map.force(), 5e-3 * 8 * 6 * 12.7 * 12.7, 1e-9);
}

TEST(PressureMap, NonMatchingMeshConservesForceAndKeepsTheInteriorUniform) {
  // 7 x 5 faces over the same 8 x 6 sensors: force conserved, interior sensors near 5 kPa
  Plate p = plate(8 * 12.7, 6 * 12.7, 7, 5);
  measure::MatPlacement mat;
  mat.rows = 8;
  mat.cols = 6;
  double outside = -1;
  const auto map =
      measure::pressure_map(mat, uniform_load(p.surface, 5e-3), p.model.coords, &outside);
  EXPECT_NEAR(outside, 0.0, 1e-12);
  EXPECT_NEAR(map.force(), 5e-3 * 8 * 6 * 12.7 * 12.7, 1e-9);
  // quarter-area shares spread over the exact cell overlaps: every sensor within 1 % of 5 kPa
  for (double v : map.kpa) EXPECT_NEAR(v, 5.0, 0.05);
}

TEST(PressureMap, TiltedMatAndForceOffTheMat) {
  // the surface rotated by 20 degrees about y, the mat with it; half the surface beyond the
  // mat's last row: the force there is reported as outside
  Plate p = plate(8 * 12.7, 4 * 12.7, 8, 4);
  const Mat3 R = Eigen::AngleAxisd(-20.0 * M_PI / 180.0, Vec3::UnitY()).toRotationMatrix();
  for (auto& x : p.model.coords) x = R * x;
  p.surface = contact::build_surface(p.model, {SurfaceRef::Kind::SegmentSet, 1}, "top");
  contact::SurfaceLoad L = uniform_load(p.surface, 2e-3);
  for (std::size_t i = 0; i < p.surface.nodes.size(); ++i) {  // rotate the forces too
    Vec3 F(L.node_force[3 * i], L.node_force[3 * i + 1], L.node_force[3 * i + 2]);
    F = R * F;
    for (int k = 0; k < 3; ++k) L.node_force[3 * i + k] = F[k];
  }
  measure::MatPlacement mat;
  mat.u = R * Vec3::UnitX();
  mat.v = Vec3::UnitY();
  mat.rows = 4;
  mat.cols = 4;
  double outside = 0;
  const auto map = measure::pressure_map(mat, L, p.model.coords, &outside);
  const double total = 2e-3 * 8 * 4 * 12.7 * 12.7;
  EXPECT_NEAR(map.force(), 0.5 * total, 1e-9);
  EXPECT_NEAR(outside, 0.5 * total, 1e-9);
  for (double v : map.kpa) EXPECT_NEAR(v, 2.0, 1e-9);
}

TEST(PressureMap, PullingForcesCountAsZero) {
  Plate p = plate(2 * 12.7, 2 * 12.7, 2, 2);
  measure::MatPlacement mat;
  mat.rows = 2;
  mat.cols = 2;
  const auto map = measure::pressure_map(mat, uniform_load(p.surface, -1e-3), p.model.coords);
  for (double v : map.kpa) EXPECT_EQ(v, 0.0);
}

}  // namespace
