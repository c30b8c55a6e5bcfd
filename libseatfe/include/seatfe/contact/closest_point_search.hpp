#pragma once
// Closest point on a contact surface to a query point: Embree's BVH point query (refitted as
// the surface moves) or a brute-force scan kept as the test oracle. Embree stays behind this
// header.
#include <array>
#include <limits>
#include <memory>

#include "seatfe/contact/surface.hpp"

namespace seatfe::contact {

struct SurfaceHit {
  int segment = -1;
  std::array<double, 4> w{};  ///< weights of the segment's nodes at the closest point (sum 1)
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  ///< outward unit normal of the facet holding the point
  double distance2 = std::numeric_limits<double>::infinity();
  /// where on its facet the point lies: 0 inside, 1 on an edge (unit direction `edge`), 2 at a
  /// vertex; the gap's gradient depends on it (contact.md CT-10)
  int feature = 0;
  Vec3 edge = Vec3::Zero();
};

class ClosestPointSearch {
 public:
  virtual ~ClosestPointSearch() = default;
  /// Current coordinates of every model node (3 per node); the surface follows them.
  virtual void update(const double* x) = 0;
  /// The closest point within `radius` of p, skipping segments that hold node `exclude` and,
  /// with `facing`, facets whose outward normal does not face against it (n . facing < 0 is
  /// kept: the surfaces look at each other, CT-2); false when there is none.
  virtual bool closest(const Vec3& p, double radius, SurfaceHit& hit, int exclude = -1,
                       const Vec3* facing = nullptr) const = 0;
  /// Number of full hierarchy builds so far (refits not counted).
  virtual long builds() const { return 0; }
  /// Number of hierarchy updates (refits and builds) so far: updates where no node moved more
  /// than the box margin leave the hierarchy as it is (CT-3).
  virtual long refits() const { return 0; }
};

std::unique_ptr<ClosestPointSearch> make_embree_search(const Surface& s);
std::unique_ptr<ClosestPointSearch> make_brute_force_search(const Surface& s);

/// Closest point on segment k of s at coordinates x (CT-2): the facet split used by both
/// searches (a quadrilateral is four triangles around its centroid).
SurfaceHit closest_on_segment(const Surface& s, int k, const double* x, const Vec3& p);

/// Whether hit h of query point p beats `best` (CT-3): the smaller distance; at an exact tie
/// (p over an edge or a vertex the two segments share) the facet whose normal is the more
/// aligned with p - point (p lies the more over it), then the lower segment index, so the
/// answer does not depend on the order the segments are tried in.
bool closer_hit(const SurfaceHit& h, const SurfaceHit& best, const Vec3& p);

}  // namespace seatfe::contact
