// The flesh split from a bone for the sliding interface at the ITs (body.md, BD-9), on a box of
// bone under a box of flesh whose shared plane is the interface.
#include <gtest/gtest.h>

#include <set>

#include "generate/it_sliding.hpp"

using namespace seatfe;

namespace {

/// n x n x 2 unit cubes, six tetrahedra each (Kuhn split, positive volumes): the lower layer
/// bone (label 0), the upper flesh; the interface is the plane z = 1.
struct Box {
  generate::TetMesh mesh;
  std::vector<bool> bone;
  std::vector<int> label;
  int n = 4;
  int node(int i, int j, int k) const { return (k * (n + 1) + j) * (n + 1) + i; }
};

double volume(const generate::TetMesh& m, const std::array<int, 4>& t) {
  const Vec3 a = m.points[t[0]];
  return (m.points[t[1]] - a).dot((m.points[t[2]] - a).cross(m.points[t[3]] - a)) / 6.0;
}

Box make_box() {
  Box b;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= b.n; ++j)
      for (int i = 0; i <= b.n; ++i) b.mesh.points.emplace_back(i, j, k);
  // the six tetrahedra of a cube along its diagonal 0-7 (corner c = i + 2 j + 4 k)
  const int kuhn[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                          {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < b.n; ++j)
      for (int i = 0; i < b.n; ++i)
        for (const auto& t : kuhn) {
          std::array<int, 4> tet{};
          for (int q = 0; q < 4; ++q) {
            const int c = t[q];
            tet[q] = b.node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          }
          if (volume(b.mesh, tet) < 0) std::swap(tet[2], tet[3]);
          b.mesh.tets.push_back(tet);
          b.bone.push_back(k == 0);
          b.label.push_back(k == 0 ? 0 : 1);
        }
  return b;
}

Vec3 normal(const generate::TetMesh& m, const std::array<int, 3>& f) {
  return (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
}

}  // namespace

TEST(ItSliding, TheWholeInterfaceSplitsWhenTheRegionCoversIt) {
  Box b = make_box();
  const auto before = b.mesh;
  const auto s =
      generate::detail::split_flesh_from_bone(b.mesh, b.bone, b.label, 0, {Vec3(2, 2, 1)}, 1e9);
  // every node of the plane z = 1 gets a copy: 5 x 5; the plane's 16 squares are 32 triangles
  EXPECT_EQ(s.new_nodes, 25u);
  ASSERT_EQ(s.flesh_faces.size(), 32u);
  ASSERT_EQ(s.bone_faces.size(), 32u);
  ASSERT_EQ(b.mesh.points.size(), before.points.size() + 25);
  const int n0 = static_cast<int>(before.points.size());
  for (std::size_t k = 0; k < s.flesh_faces.size(); ++k) {
    const auto& f = s.flesh_faces[k];
    const auto& g = s.bone_faces[k];
    std::set<Vec3, bool (*)(const Vec3&, const Vec3&)> pf([](const Vec3& a, const Vec3& c) {
      return std::lexicographical_compare(a.data(), a.data() + 3, c.data(), c.data() + 3);
    });
    auto pg = pf;
    for (int q = 0; q < 3; ++q) {
      EXPECT_GE(f[q], n0);  // the flesh side is on the copies
      EXPECT_LT(g[q], n0);  // the bone side on the originals
      EXPECT_DOUBLE_EQ(b.mesh.points[f[q]].z(), 1.0);
      pf.insert(b.mesh.points[f[q]]);
      pg.insert(b.mesh.points[g[q]]);
    }
    EXPECT_EQ(pf, pg);  // the same triangle in space
    // outward from each side: the bone's face up (+z), the flesh's down (-z)
    EXPECT_GT(normal(b.mesh, g).z(), 0.0);
    EXPECT_LT(normal(b.mesh, f).z(), 0.0);
  }
  for (std::size_t e = 0; e < b.mesh.tets.size(); ++e) {
    EXPECT_NEAR(volume(b.mesh, b.mesh.tets[e]), volume(before, before.tets[e]), 1e-15);
    for (int q = 0; q < 4; ++q) {
      const int nd = b.mesh.tets[e][q];
      const bool on_plane = before.points[before.tets[e][q]].z() == 1.0;
      if (b.bone[e] || !on_plane)
        EXPECT_EQ(nd, before.tets[e][q]);  // bone and off-plane flesh nodes keep their numbers
      else
        EXPECT_GE(nd, n0);  // flesh on the plane moved to the copies
    }
  }
}

TEST(ItSliding, TheRimStaysTiedAndNothingOutsideTheRegionSplits) {
  Box b = make_box();
  const std::size_t n_before = b.mesh.points.size();
  const auto s =
      generate::detail::split_flesh_from_bone(b.mesh, b.bone, b.label, 0, {Vec3(2, 2, 1)}, 1.5);
  ASSERT_GT(s.new_nodes, 0u);
  // the region's own triangles: centroid within 1.5 of (2, 2, 1)
  std::set<int> copied_of;  // originals that got a copy, found through the copies' positions
  for (std::size_t q = n_before; q < b.mesh.points.size(); ++q) {
    const Vec3& p = b.mesh.points[q];
    for (std::size_t o = 0; o < n_before; ++o)
      if ((b.mesh.points[o] - p).norm() == 0.0) copied_of.insert(static_cast<int>(o));
  }
  EXPECT_EQ(copied_of.size(), s.new_nodes);
  Box ref = make_box();
  EXPECT_TRUE(copied_of.count(ref.node(2, 2, 1)));  // the centre slides
  for (int c : {ref.node(0, 0, 1), ref.node(4, 4, 1), ref.node(0, 2, 1), ref.node(2, 4, 1)})
    EXPECT_FALSE(copied_of.count(c)) << c;  // the plane's edge is outside the region
  // a copied node has every interface triangle around it inside the region
  for (int o : copied_of) {
    const Vec3 p = b.mesh.points[o];
    EXPECT_DOUBLE_EQ(p.z(), 1.0);
    EXPECT_LE((p - Vec3(2, 2, 1)).norm(), 1.5 + 2.0 / 3.0 * std::sqrt(2.0));
  }
  for (std::size_t k = 0; k < s.flesh_faces.size(); ++k) {
    const auto& f = s.flesh_faces[k];
    const Vec3 c = (b.mesh.points[f[0]] + b.mesh.points[f[1]] + b.mesh.points[f[2]]) / 3.0;
    EXPECT_LE((c - Vec3(2, 2, 1)).norm(), 1.5);
  }
}

TEST(ItSliding, NoRegionNoSplit) {
  Box b = make_box();
  const auto before = b.mesh.tets;
  auto s =
      generate::detail::split_flesh_from_bone(b.mesh, b.bone, b.label, 0, {Vec3(2, 2, 1)}, 0.0);
  EXPECT_EQ(s.new_nodes, 0u);
  EXPECT_TRUE(s.flesh_faces.empty());
  // a region away from the interface, and a bone label that has no elements
  s = generate::detail::split_flesh_from_bone(b.mesh, b.bone, b.label, 0, {Vec3(2, 2, 9)}, 2.0);
  EXPECT_EQ(s.new_nodes, 0u);
  s = generate::detail::split_flesh_from_bone(b.mesh, b.bone, b.label, 7, {Vec3(2, 2, 1)}, 1e9);
  EXPECT_EQ(s.new_nodes, 0u);
  EXPECT_EQ(b.mesh.tets, before);
}
