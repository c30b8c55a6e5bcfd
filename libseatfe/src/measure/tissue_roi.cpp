// Tissue under the ITs inside vertical cylinders (docs/theory/measures.md, MS-7..8).
#include "seatfe/measure/tissue_roi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "seatfe/mesh/exterior_faces.hpp"

namespace seatfe::measure {

std::vector<Triangle> boundary_triangles(const Model& model, const std::vector<Id>& parts,
                                         const std::vector<double>* u) {
  auto x = [&](int n) {
    Vec3 p = model.coords[std::size_t(n)];
    if (u)
      p += Vec3((*u)[3 * std::size_t(n)], (*u)[3 * std::size_t(n) + 1],
                (*u)[3 * std::size_t(n) + 2]);
    return p;
  };
  std::vector<Triangle> out;
  for (const auto& f : exterior_faces(model, parts)) {
    out.push_back({x(f.nodes[0]), x(f.nodes[1]), x(f.nodes[2])});
    if (f.num_nodes == 4) out.push_back({x(f.nodes[0]), x(f.nodes[2]), x(f.nodes[3])});
  }
  return out;
}

namespace {

struct Crossing {
  double z;
  int sign;  ///< +1 leaving the volume going up (outward normal up), -1 entering
};

/// Crossings of the vertical line through (px, py) with the triangles (MS-7).
void crossings(const std::vector<const Triangle*>& tris, double px, double py,
               std::vector<Crossing>& out) {
  out.clear();
  for (const Triangle* t : tris) {
    const Vec3 &a = (*t)[0], &b = (*t)[1], &c = (*t)[2];
    // barycentric coordinates of (px, py) in the triangle's projection on the xy plane
    const double d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (d == 0.0) continue;  // vertical facet: the line grazes it
    const double l1 = ((px - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (py - a.y())) / d;
    const double l2 = ((b.x() - a.x()) * (py - a.y()) - (px - a.x()) * (b.y() - a.y())) / d;
    if (l1 < 0.0 || l2 < 0.0 || l1 + l2 > 1.0) continue;
    out.push_back({a.z() + l1 * (b.z() - a.z()) + l2 * (c.z() - a.z()), d > 0.0 ? 1 : -1});
  }
}

/// Length of the line inside the closed surface below z_top: sum of sign z over its crossings,
/// each z clipped at z_top (exits add, entries subtract) (MS-7).
double inside_below(const std::vector<Crossing>& cs, double z_top) {
  double s = 0.0;
  for (const auto& c : cs) s += c.sign * std::min(c.z, z_top);
  return s;
}

std::vector<const Triangle*> near(const std::vector<Triangle>& tris, const Cylinder& roi) {
  std::vector<const Triangle*> out;
  const double r = 0.5 * roi.diameter;
  for (const auto& t : tris) {
    double x0 = t[0].x(), x1 = x0, y0 = t[0].y(), y1 = y0;
    for (const auto& p : t) {
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    if (x1 >= roi.x - r && x0 <= roi.x + r && y1 >= roi.y - r && y0 <= roi.y + r) out.push_back(&t);
  }
  return out;
}

}  // namespace

TissueSample measure_tissue(const std::vector<Triangle>& flesh, const std::vector<Triangle>& bone,
                            const Cylinder& roi, int rings) {
  const auto fl = near(flesh, roi), bo = near(bone, roi);
  const double R = 0.5 * roi.diameter;
  const int nr = std::max(1, rings), nt = 4 * nr;
  struct Line {
    double w;  ///< area weight, mm^2
    std::vector<Crossing> flesh;
    double z_bone;  ///< lowest bone crossing, +inf when the line misses the bone
  };
  std::vector<Line> lines;
  std::vector<Crossing> cs;
  TissueSample s;
  s.apex_z = std::numeric_limits<double>::infinity();
  // the lowest bone vertex inside the cylinder, then the lowest sampled bone crossing (MS-8)
  for (const Triangle* t : bo)
    for (const auto& p : *t)
      if (std::hypot(p.x() - roi.x, p.y() - roi.y) <= R) s.apex_z = std::min(s.apex_z, p.z());
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nt; ++j) {
      const double r = R * (i + 0.5) / nr;
      // 0.123 rad offset keeps the lines off the mesh's axis-aligned edges
      const double th = 2.0 * std::numbers::pi * (j + 0.5) / nt + 0.123;
      const double px = roi.x + r * std::cos(th), py = roi.y + r * std::sin(th);
      Line L;
      L.w = r * (R / nr) * (2.0 * std::numbers::pi / nt);  // dA = r dr dtheta (MS-7)
      crossings(fl, px, py, L.flesh);
      crossings(bo, px, py, cs);
      L.z_bone = std::numeric_limits<double>::infinity();
      for (const auto& c : cs) L.z_bone = std::min(L.z_bone, c.z);
      s.apex_z = std::min(s.apex_z, L.z_bone);
      lines.push_back(std::move(L));
    }
  // and on the cylinder's wall, where a sloped bone has its lowest point (MS-8)
  for (int j = 0; j < 8 * nt; ++j) {
    const double th = 2.0 * std::numbers::pi * (j + 0.5) / (8 * nt);
    crossings(bo, roi.x + R * std::cos(th), roi.y + R * std::sin(th), cs);
    for (const auto& c : cs) s.apex_z = std::min(s.apex_z, c.z);
  }
  if (!std::isfinite(s.apex_z))
    throw std::invalid_argument("tissue ROI at (" + std::to_string(roi.x) + ", " +
                                std::to_string(roi.y) + "): no bone inside the cylinder");
  double tw = 0.0, t = 0.0;
  for (const auto& L : lines) {
    ++s.lines;
    s.volume_mm3 += L.w * inside_below(L.flesh, s.apex_z);  // V = integral over the disk (MS-8)
    if (std::isfinite(L.z_bone)) {
      ++s.lines_on_bone;
      tw += L.w;
      t += L.w * inside_below(L.flesh, L.z_bone);  // flesh between skin and bone (MS-7)
    }
  }
  s.mean_thickness_mm = tw > 0.0 ? t / tw : 0.0;
  return s;
}

TissueChange tissue_change(const TissueSample& preload, const TissueSample& loaded) {
  TissueChange c{preload, loaded, 0.0, 0.0};
  if (preload.volume_mm3 > 0.0)
    c.r_volume_pct = (1.0 - loaded.volume_mm3 / preload.volume_mm3) * 100.0;  // R (MS-8)
  if (preload.mean_thickness_mm > 0.0)
    c.r_thickness_pct = (1.0 - loaded.mean_thickness_mm / preload.mean_thickness_mm) * 100.0;
  return c;
}

}  // namespace seatfe::measure
