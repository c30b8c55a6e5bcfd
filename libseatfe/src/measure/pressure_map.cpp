// Pressure mats from contact nodal forces (docs/theory/measures.md, MS-2).
#include "seatfe/measure/pressure_map.hpp"

#include <array>
#include <cmath>

namespace seatfe::measure {

double PressureMap::force() const {
  double s = 0.0;
  for (double p : kpa) s += p;
  return s * cell_area() * 1e-3;  // kPa mm^2 = 1e-3 N (MS-2)
}

namespace {

using Vec2 = Eigen::Vector2d;

/// A small polygon on the stack: a quadrilateral clipped by four half-planes has at most 8
/// vertices.
struct Poly {
  Poly() { v.fill(Vec2::Zero()); }  // every vertex defined (GCC 12 cannot see the count guard)
  std::array<Vec2, 12> v;
  int n = 0;
  void push(const Vec2& p) { v[std::size_t(n++)] = p; }
};

/// Signed area of a polygon (shoelace formula).
double polygon_area(const Poly& p) {
  double a = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const Vec2& u = p.v[std::size_t(i)];
    const Vec2& w = p.v[std::size_t((i + 1) % p.n)];
    a += u.x() * w.y() - w.x() * u.y();
  }
  return 0.5 * a;
}

/// Area of the polygon inside the unit cell [r, r + 1] x [q, q + 1] (Sutherland-Hodgman
/// clipping against the cell's four sides).
double clipped_area(const Poly& poly, int r, int q) {
  const double lo[2] = {double(r), double(q)}, hi[2] = {r + 1.0, q + 1.0};
  Poly a = poly, b;
  for (int axis = 0; axis < 2; ++axis)
    for (int side = 0; side < 2; ++side) {
      const double bound = side ? hi[axis] : lo[axis];
      auto in = [&](const Vec2& x) { return side ? x[axis] <= bound : x[axis] >= bound; };
      b.n = 0;
      for (int i = 0; i < a.n; ++i) {
        const Vec2& p = a.v[std::size_t(i)];
        const Vec2& c = a.v[std::size_t((i + 1) % a.n)];
        if (in(p)) b.push(p);
        if (in(p) != in(c)) b.push(p + (c - p) * ((bound - p[axis]) / (c[axis] - p[axis])));
      }
      std::swap(a, b);
      if (a.n < 3) return 0.0;
    }
  return std::abs(polygon_area(a));
}

}  // namespace

PressureMap pressure_map(const MatPlacement& mat, const contact::SurfaceLoad& load,
                         const std::vector<Vec3>& coords, double* outside) {
  PressureMap map(mat.rows, mat.cols, mat.pitch);
  const contact::Surface& s = *load.surface;
  const Vec3 n = mat.normal();
  // the normal force each node pushes into the cushion with, N (compression only) (MS-2)
  std::vector<double> fn(s.nodes.size(), 0.0);
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const Vec3 F(load.node_force[3 * i], load.node_force[3 * i + 1], load.node_force[3 * i + 2]);
    fn[i] = std::max(0.0, -F.dot(n));
  }
  double lost = 0.0;
  std::vector<double> cell_force(map.kpa.size(), 0.0);
  Poly poly;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto& seg = s.seg_local[k];
    const int nn = contact::Surface::is_triangle(s.segments[k]) ? 3 : 4;
    const double A = s.seg_size[k] * s.seg_size[k];
    double f = 0.0;  // the segment's quarter (third) share of each corner's force (MS-2)
    for (int a = 0; a < nn; ++a) {
      const int i = seg[static_cast<std::size_t>(a)];
      if (s.node_area[i] > 0.0) f += fn[i] * (A / nn) / s.node_area[i];
    }
    if (f == 0.0) continue;
    // the segment in the mat's cell coordinates (rows along u, columns along v)
    poly.n = 0;
    for (int a = 0; a < nn; ++a) {
      const Vec3 d = coords[static_cast<std::size_t>(s.segments[k][a])] - mat.origin;
      poly.push(Vec2(d.dot(mat.u) / mat.pitch, d.dot(mat.v) / mat.pitch));
    }
    const double Ap = std::abs(polygon_area(poly));
    if (Ap < 1e-12) {  // edge-on to the mat: its force goes to the cell of its centroid
      Vec2 c = Vec2::Zero();
      for (int i = 0; i < poly.n; ++i) c += poly.v[std::size_t(i)] / double(poly.n);
      const int r = int(std::floor(c.x())), q = int(std::floor(c.y()));
      if (r >= 0 && r < mat.rows && q >= 0 && q < mat.cols)
        cell_force[std::size_t(r * mat.cols + q)] += f;
      else
        lost += f;
      continue;
    }
    // the force spread uniformly over the segment: each cell gets its overlap area's share
    double lo_r = poly.v[0].x(), hi_r = lo_r, lo_c = poly.v[0].y(), hi_c = lo_c;
    for (int i = 0; i < poly.n; ++i) {
      const Vec2& p = poly.v[std::size_t(i)];
      lo_r = std::min(lo_r, p.x()), hi_r = std::max(hi_r, p.x());
      lo_c = std::min(lo_c, p.y()), hi_c = std::max(hi_c, p.y());
    }
    double inside = 0.0;
    for (int r = std::max(0, int(std::floor(lo_r))); r <= std::min(mat.rows - 1, int(hi_r)); ++r)
      for (int q = std::max(0, int(std::floor(lo_c))); q <= std::min(mat.cols - 1, int(hi_c));
           ++q) {
        const double a = clipped_area(poly, r, q);
        if (a <= 0.0) continue;
        cell_force[std::size_t(r * mat.cols + q)] += f * a / Ap;
        inside += a;
      }
    lost += f * std::max(0.0, 1.0 - inside / Ap);
  }
  for (std::size_t c = 0; c < map.kpa.size(); ++c)
    map.kpa[c] = cell_force[c] / map.cell_area() * 1e3;  // N / mm^2 = 1e3 kPa (MS-2)
  if (outside) *outside = lost;
  return map;
}

}  // namespace seatfe::measure
