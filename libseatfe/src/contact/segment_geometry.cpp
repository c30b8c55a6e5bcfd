// Closest point on a segment: a triangle is itself, a quadrilateral four triangles around its
// centroid (docs/theory/contact.md, CT-2).
#include <cmath>

#include "seatfe/contact/closest_point_search.hpp"

namespace seatfe::contact {

namespace {
/// Closest point of triangle (a, b, c) to p by its Voronoi regions; barycentric weights out,
/// and the feature that holds the point (0 the face, 1 an edge along `edge`, 2 a vertex).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double w[3],
                         int& feature, Vec3& edge) {
  feature = 2;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return w[0] = 1, w[1] = w[2] = 0, a;  // vertex a
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return w[1] = 1, w[0] = w[2] = 0, b;  // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {  // edge ab
    const double t = d1 / (d1 - d3);
    feature = 1, edge = ab.normalized();
    return w[0] = 1 - t, w[1] = t, w[2] = 0, Vec3(a + t * ab);
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return w[2] = 1, w[0] = w[1] = 0, c;  // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {  // edge ac
    const double t = d2 / (d2 - d6);
    feature = 1, edge = ac.normalized();
    return w[0] = 1 - t, w[2] = t, w[1] = 0, Vec3(a + t * ac);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {  // edge bc
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    feature = 1, edge = (c - b).normalized();
    return w[1] = 1 - t, w[2] = t, w[0] = 0, Vec3(b + t * (c - b));
  }
  feature = 0;
  const double den = 1.0 / (va + vb + vc);  // interior
  w[1] = vb * den;
  w[2] = vc * den;
  w[0] = 1.0 - w[1] - w[2];
  return a + w[1] * ab + w[2] * ac;
}
}  // namespace

SurfaceHit closest_on_segment(const Surface& s, int k, const double* x, const Vec3& p) {
  const auto& n = s.segments[static_cast<std::size_t>(k)];
  auto X = [&](int a) { return Vec3(x[3 * n[a]], x[3 * n[a] + 1], x[3 * n[a] + 2]); };
  SurfaceHit best;
  best.segment = k;
  double w[3];
  if (Surface::is_triangle(n)) {
    const Vec3 a = X(0), b = X(1), c = X(2);
    best.point = closest_on_triangle(p, a, b, c, w, best.feature, best.edge);
    best.w = {w[0], w[1], w[2], 0.0};
    best.normal = (b - a).cross(c - a).normalized();
    best.distance2 = (p - best.point).squaredNorm();
    return best;
  }
  const Vec3 xs[4] = {X(0), X(1), X(2), X(3)};
  const Vec3 c = 0.25 * (xs[0] + xs[1] + xs[2] + xs[3]);
  int tb = 0;
  for (int t = 0; t < 4; ++t) {
    const int i = t, j = (t + 1) % 4;
    int feature = 0;
    Vec3 edge = Vec3::Zero();
    const Vec3 q = closest_on_triangle(p, xs[i], xs[j], c, w, feature, edge);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best.distance2) {
      best.feature = feature;
      best.edge = edge;
      best.distance2 = d2;
      best.point = q;
      best.w = {0.25 * w[2], 0.25 * w[2], 0.25 * w[2], 0.25 * w[2]};  // centroid: 1/4 each
      best.w[i] += w[0];
      best.w[j] += w[1];
      tb = t;
    }
  }
  // the normal of the triangle holding the point, normalised once
  const int i = tb, j = (tb + 1) % 4;
  best.normal = (xs[j] - xs[i]).cross(c - xs[i]).normalized();
  return best;
}

bool closer_hit(const SurfaceHit& h, const SurfaceHit& best, const Vec3& p) {
  if (h.distance2 != best.distance2) return h.distance2 < best.distance2;
  if (best.segment < 0) return true;
  // the same point on both: |n . (p - point)| ranks the facets by cos of the angle (CT-3)
  const double ah = std::abs(h.normal.dot(p - h.point));
  const double ab = std::abs(best.normal.dot(p - best.point));
  if (ah != ab) return ah > ab;
  return h.segment < best.segment;
}

}  // namespace seatfe::contact
