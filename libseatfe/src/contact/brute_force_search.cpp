// The test oracle: every segment is tried for every query.
#include "seatfe/contact/closest_point_search.hpp"

namespace seatfe::contact {

namespace {
class BruteForceSearch final : public ClosestPointSearch {
 public:
  explicit BruteForceSearch(const Surface& s) : s_(s) {}
  void update(const double* x) override { x_ = x; }
  bool closest(const Vec3& p, double radius, SurfaceHit& hit, int exclude,
               const Vec3* facing) const override {
    hit = SurfaceHit{};
    for (int k = 0; k < static_cast<int>(s_.size()); ++k) {
      const auto& n = s_.segments[static_cast<std::size_t>(k)];
      if (exclude >= 0 &&
          (n[0] == exclude || n[1] == exclude || n[2] == exclude || n[3] == exclude))
        continue;
      const SurfaceHit h = closest_on_segment(s_, k, x_, p);
      if (facing && h.normal.dot(*facing) >= 0.0) continue;
      if (h.distance2 <= radius * radius && closer_hit(h, hit, p)) hit = h;
    }
    return hit.segment >= 0;
  }

 private:
  const Surface& s_;
  const double* x_ = nullptr;
};
}  // namespace

std::unique_ptr<ClosestPointSearch> make_brute_force_search(const Surface& s) {
  return std::make_unique<BruteForceSearch>(s);
}

}  // namespace seatfe::contact
