// Closest-point search with Embree: one user primitive per segment, bounds computed from the
// double coordinates, padded by a margin and rounded outward, rtcPointQuery with a callback that
// measures in double and shrinks the query radius (docs/theory/contact.md, CT-3). The hierarchy
// is refitted only when a surface node has moved more than the margin (along any axis) since
// the last refit, so every box still holds its segment, and rebuilt every kRebuildEvery refits.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "seatfe/contact/closest_point_search.hpp"

namespace seatfe::contact {

namespace {

constexpr long kRebuildEvery = 200;

float down(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) <= v ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                     : std::nextafter(std::nextafter(f, -INFINITY), -INFINITY);
}
float up(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) >= v ? std::nextafter(f, std::numeric_limits<float>::infinity())
                                     : std::nextafter(std::nextafter(f, INFINITY), INFINITY);
}

class EmbreeSearch final : public ClosestPointSearch {
 public:
  explicit EmbreeSearch(const Surface& s) : s_(s) {
    double h = 0.0;  // margin: a quarter of the mean segment size (CT-3)
    for (double v : s_.seg_size) h += v;
    margin_ = s_.seg_size.empty() ? 0.0 : 0.25 * h / static_cast<double>(s_.seg_size.size());
    device_ = rtcNewDevice("threads=1");
    if (!device_) throw std::runtime_error("Embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_LOW);
    geom_ = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom_, static_cast<unsigned>(s_.size()));
    rtcSetGeometryUserData(geom_, this);
    rtcSetGeometryBoundsFunction(geom_, &EmbreeSearch::bounds, this);
    // point queries only: an intersect callback that never reports a hit
    rtcSetGeometryIntersectFunction(geom_, [](const RTCIntersectFunctionNArguments*) {});
    rtcSetGeometryOccludedFunction(geom_, [](const RTCOccludedFunctionNArguments*) {});
    rtcAttachGeometry(scene_, geom_);
  }
  ~EmbreeSearch() override {
    rtcReleaseGeometry(geom_);
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeSearch(const EmbreeSearch&) = delete;
  EmbreeSearch& operator=(const EmbreeSearch&) = delete;

  void update(const double* x) override {
    x_ = x;
    if (!x_ref_.empty()) {  // every node within the margin of where the boxes were made?
      double moved = 0.0;
      const long nn = static_cast<long>(s_.nodes.size());
#pragma omp parallel for reduction(max : moved) schedule(static) if (nn > 20000)
      for (long i = 0; i < nn; ++i)
        for (int k = 0; k < 3; ++k)
          moved = std::max(moved, std::abs(x[3 * s_.nodes[std::size_t(i)] + k] -
                                           x_ref_[3 * std::size_t(i) + std::size_t(k)]));
      if (moved <= margin_) return;
    }
    x_ref_.resize(3 * s_.nodes.size());
    for (std::size_t i = 0; i < s_.nodes.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) x_ref_[3 * i + k] = x[3 * std::size_t(s_.nodes[i]) + k];
    const bool rebuild = updates_ % kRebuildEvery == 0;
    rtcSetGeometryBuildQuality(geom_, rebuild ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_REFIT);
    if (rebuild) ++builds_;
    ++updates_;
    rtcCommitGeometry(geom_);
    rtcCommitScene(scene_);
  }

  long builds() const override { return builds_; }
  long refits() const override { return updates_; }

  bool closest(const Vec3& p, double radius, SurfaceHit& hit, int exclude,
               const Vec3* facing) const override {
    Query q{this, p, exclude, facing, radius * radius, SurfaceHit{}};
    RTCPointQuery pq;
    pq.x = static_cast<float>(p.x());
    pq.y = static_cast<float>(p.y());
    pq.z = static_cast<float>(p.z());
    pq.time = 0.0f;
    // the float query point is off by up to one ulp of the coordinates: pad the radius
    const double pad =
        4.0 * std::numeric_limits<float>::epsilon() * (p.cwiseAbs().maxCoeff() + 1.0);
    pq.radius = up(radius + pad);
    RTCPointQueryContext ctx;
    rtcInitPointQueryContext(&ctx);
    rtcPointQuery(scene_, &pq, &ctx, &EmbreeSearch::query, &q);
    hit = q.best;
    return hit.segment >= 0;
  }

 private:
  struct Query {
    const EmbreeSearch* self;
    Vec3 p;
    int exclude;
    const Vec3* facing;
    double r2;
    SurfaceHit best;
  };

  static void bounds(const RTCBoundsFunctionArguments* args) {
    const auto* self = static_cast<const EmbreeSearch*>(args->geometryUserPtr);
    const auto& n = self->s_.segments[args->primID];
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) {
        const double v = self->x_[3 * n[a] + k];
        lo[k] = std::min(lo[k], v - self->margin_);
        hi[k] = std::max(hi[k], v + self->margin_);
      }
    RTCBounds* b = args->bounds_o;
    b->lower_x = down(lo[0]);
    b->lower_y = down(lo[1]);
    b->lower_z = down(lo[2]);
    b->upper_x = up(hi[0]);
    b->upper_y = up(hi[1]);
    b->upper_z = up(hi[2]);
  }

  static bool query(RTCPointQueryFunctionArguments* args) {
    auto* q = static_cast<Query*>(args->userPtr);
    const EmbreeSearch& self = *q->self;
    const int k = static_cast<int>(args->primID);
    const auto& n = self.s_.segments[static_cast<std::size_t>(k)];
    if (q->exclude >= 0 &&
        (n[0] == q->exclude || n[1] == q->exclude || n[2] == q->exclude || n[3] == q->exclude))
      return false;
    const SurfaceHit h = closest_on_segment(self.s_, k, self.x_, q->p);
    if (q->facing && h.normal.dot(*q->facing) >= 0.0) return false;
    // exact ties decided by closer_hit, not by the hierarchy's traversal order, which differs
    // between a refit and a build and between Embree's AVX2 and AVX-512 builders (CT-3)
    if (h.distance2 > q->r2 || !closer_hit(h, q->best, q->p)) return false;
    q->best = h;
    // shrink the search sphere to the closest point found so far (rounded up)
    const double pad =
        4.0 * std::numeric_limits<float>::epsilon() * (q->p.cwiseAbs().maxCoeff() + 1.0);
    args->query->radius = std::min(args->query->radius, up(std::sqrt(h.distance2) + pad));
    return true;
  }

  const Surface& s_;
  const double* x_ = nullptr;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  RTCGeometry geom_ = nullptr;
  long updates_ = 0, builds_ = 0;  // refits and rebuilds
  double margin_ = 0.0;
  std::vector<double> x_ref_;  // surface node coordinates at the last refit
};

}  // namespace

std::unique_ptr<ClosestPointSearch> make_embree_search(const Surface& s) {
  return std::make_unique<EmbreeSearch>(s);
}

}  // namespace seatfe::contact
