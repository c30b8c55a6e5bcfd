// The flesh split from the pelvis around the ITs for the sliding interface (body.md, BD-9).
#include "it_sliding.hpp"

#include <algorithm>
#include <map>

#include "seatfe/mesh/exterior_faces.hpp"

namespace seatfe::generate::detail {

namespace {
std::array<int, 3> sorted(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}
}  // namespace

SlidingSplit split_flesh_from_bone(TetMesh& mesh, const std::vector<bool>& is_bone,
                                   const std::vector<int>& label, int bone_label,
                                   const std::vector<Vec3>& centres, double radius) {
  SlidingSplit out;
  if (radius <= 0.0 || centres.empty()) return out;
  // the bone's faces, outward from the bone
  std::map<std::array<int, 3>, std::array<int, 3>> bone_face;
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    if (!is_bone[e] || label[e] != bone_label) continue;
    const auto& t = mesh.tets[e];
    for (const auto& lf : kTetFaces) {
      const std::array<int, 3> f{t[lf[0]], t[lf[1]], t[lf[2]]};
      bone_face.emplace(sorted(f), f);
    }
  }
  // faces shared by a flesh tetrahedron and the bone: in the region or on its rim
  struct Shared {
    std::array<int, 3> flesh, bone;
  };
  std::vector<Shared> inside;
  std::vector<char> rim(mesh.points.size(), 0), in_region(mesh.points.size(), 0);
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    if (is_bone[e]) continue;
    const auto& t = mesh.tets[e];
    for (const auto& lf : kTetFaces) {
      const std::array<int, 3> f{t[lf[0]], t[lf[1]], t[lf[2]]};
      const auto it = bone_face.find(sorted(f));
      if (it == bone_face.end()) continue;
      const Vec3 c = (mesh.points[f[0]] + mesh.points[f[1]] + mesh.points[f[2]]) / 3.0;
      double d = 1e300;
      for (const Vec3& p : centres) d = std::min(d, (c - p).norm());
      if (d <= radius) {
        inside.push_back({f, it->second});
        for (int q : f) in_region[q] = 1;
      } else {
        for (int q : f) rim[q] = 1;
      }
    }
  }
  // a flesh copy for every region node off the rim
  const std::size_t n_points = mesh.points.size();
  std::vector<int> copy(n_points, -1);
  for (std::size_t q = 0; q < n_points; ++q)
    if (in_region[q] && !rim[q]) {
      copy[q] = static_cast<int>(mesh.points.size());
      mesh.points.push_back(mesh.points[q]);
      ++out.new_nodes;
    }
  if (out.new_nodes == 0) return out;
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    if (is_bone[e]) continue;
    for (int& q : mesh.tets[e])
      if (copy[q] >= 0) q = copy[q];
  }
  for (const Shared& s : inside) {
    std::array<int, 3> f = s.flesh;
    bool split = false;
    for (int& q : f)
      if (copy[q] >= 0) q = copy[q], split = true;
    if (!split) continue;  // all three nodes tied at the rim: nothing slides there
    out.flesh_faces.push_back(f);
    out.bone_faces.push_back(s.bone);
  }
  return out;
}

}  // namespace seatfe::generate::detail
