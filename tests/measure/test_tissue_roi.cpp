// Tissue under the IT inside vertical cylinders (measures.md, MS-7..8): a flesh slab under a
// bone, flat and sloped, before and after a uniform compression, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "seatfe/measure/tissue_roi.hpp"
#include "support/block_model.hpp"

using namespace seatfe;
using measure::Triangle;

namespace {

constexpr double kPi = std::numbers::pi;

/// Flesh slab x, y in [-50, 50], z in [0, 40 + slope x]; its top follows the bone's plane.
Model slab(double slope) {
  BoxSpec s;
  s.origin = Vec3(-50, -50, 0);
  s.size = Vec3(100, 100, 40);
  s.divisions = {10, 10, 4};
  Model m = test::box_model(s, NeoHookean::from_moduli(0.003, 0.45), 1e-9);
  for (auto& x : m.coords) x.z() *= (40.0 + slope * x.x()) / 40.0;
  return m;
}

/// The bone's lower surface as an open plane z = 40 + slope x (two triangles, normal down).
std::vector<Triangle> bone_plane(double slope, double dz = 0.0) {
  auto p = [&](double x, double y) { return Vec3(x, y, 40.0 + slope * x + dz); };
  return {{p(-60, -60), p(-60, 60), p(60, 60)}, {p(-60, -60), p(60, 60), p(60, -60)}};
}

TEST(TissueRoi, FlatSlabUnderAFlatBone) {
  const Model m = slab(0.0);
  const auto flesh = measure::boundary_triangles(m, {1});
  EXPECT_EQ(flesh.size(), 2u * (2 * 100 + 4 * 40));  // six faces of quads, two triangles each
  for (double d : {20.0, 50.0}) {
    const auto s = measure::measure_tissue(flesh, bone_plane(0.0), {0, 0, d});
    EXPECT_NEAR(s.mean_thickness_mm, 40.0, 1e-9);
    EXPECT_NEAR(s.apex_z, 40.0, 1e-9);
    EXPECT_NEAR(s.volume_mm3, kPi * d * d / 4 * 40.0, 1e-6 * s.volume_mm3);
    EXPECT_EQ(s.lines, s.lines_on_bone);
  }
}

TEST(TissueRoi, SlopedBoneSeparatesThicknessFromVolume) {
  // bone plane z = 40 + 0.2 x: the mean thickness over the disk is 40 (linear, symmetric); the
  // volume below the apex plane is pi r^2 (40 - 0.2 r), the apex being the lowest bone point
  // in the cylinder, at its rim (found by lines on the wall)
  const double slope = 0.2;
  const Model m = slab(slope);
  const auto flesh = measure::boundary_triangles(m, {1});
  for (double d : {20.0, 50.0}) {
    const double r = 0.5 * d;
    const auto s = measure::measure_tissue(flesh, bone_plane(slope), {0, 0, d}, 24);
    EXPECT_NEAR(s.mean_thickness_mm, 40.0, 1e-9);
    EXPECT_NEAR(s.apex_z, 40.0 - slope * r, 0.01 * slope * r);
    EXPECT_NEAR(s.volume_mm3, kPi * r * r * (40.0 - slope * r), 1e-3 * s.volume_mm3);
  }
}

TEST(TissueRoi, UniformCompressionHalvesThicknessAndVolume) {
  const Model m = slab(0.0);
  std::vector<double> u(3 * m.num_nodes(), 0.0);
  for (std::size_t i = 0; i < m.num_nodes(); ++i) u[3 * i + 2] = -0.5 * m.coords[i].z();
  const measure::Cylinder roi{3.0, -2.0, 20.0};
  const auto before =
      measure::measure_tissue(measure::boundary_triangles(m, {1}), bone_plane(0.0), roi);
  const auto after =
      measure::measure_tissue(measure::boundary_triangles(m, {1}, &u), bone_plane(0.0, -20.0), roi);
  EXPECT_NEAR(after.mean_thickness_mm, 20.0, 1e-9);
  const auto c = measure::tissue_change(before, after);
  EXPECT_NEAR(c.r_volume_pct, 50.0, 1e-6);
  EXPECT_NEAR(c.r_thickness_pct, 50.0, 1e-6);
}

TEST(TissueRoi, NoBoneInTheCylinderIsAnError) {
  const Model m = slab(0.0);
  EXPECT_THROW(measure::measure_tissue(measure::boundary_triangles(m, {1}), {}, {0, 0, 20}),
               std::invalid_argument);
}

}  // namespace
