#pragma once
// Implicit solids for the body's geometry (docs/theory/body.md, BD-4): each returns a value
// that is negative inside, positive outside and about the distance to the surface near it.
// Only the sign decides what the mesher sees; the magnitude drives the smooth blends.
#include <algorithm>
#include <cmath>

#include "seatfe/core/types.hpp"

namespace seatfe::generate::detail {

/// A capsule whose cross-section is an ellipse with half-axes (lateral, other) varying
/// linearly from end a to end b; `lateral` is a unit vector across the axis (BD-4).
struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::UnitX();
  double ra_lat = 1.0, ra = 1.0, rb_lat = 1.0, rb = 1.0;
  Vec3 lateral = Vec3::UnitY();
  double eval(const Vec3& p) const {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const Vec3 d = p - (a + u * ab);
    const Vec3 e = ab / std::sqrt(len2);
    Vec3 lat = lateral - lateral.dot(e) * e;
    lat.normalize();
    const double r = ra + u * (rb - ra), rl = ra_lat + u * (rb_lat - ra_lat);
    const double dl = d.dot(lat);
    const double dr2 = std::max(d.squaredNorm() - dl * dl, 0.0);
    // distance in the section scaled to the round radius r (BD-4)
    return std::sqrt(dr2 + (dl * r / rl) * (dl * r / rl)) - r;
  }
};

/// An ellipsoid with semi-axes `radii` along the columns of `axes` (BD-4).
struct Ellipsoid {
  Vec3 centre = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 radii = Vec3::Ones();
  double eval(const Vec3& p) const {
    const Vec3 q = axes.transpose() * (p - centre);
    return (q.cwiseQuotient(radii).norm() - 1.0) * radii.minCoeff();
  }
};

/// A box with half extents `half` along the columns of `axes`, edges rounded by `round` (BD-4).
struct RoundBox {
  Vec3 centre = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 half = Vec3::Ones();
  double round = 0.0;
  double eval(const Vec3& p) const {
    const Vec3 q = (axes.transpose() * (p - centre)).cwiseAbs() - (half - Vec3::Constant(round));
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - round;
  }
};

/// Polynomial smooth minimum with blend width k (BD-4): equals min(a, b) when |a - b| >= k.
inline double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k / 4.0;
}

}  // namespace seatfe::generate::detail
