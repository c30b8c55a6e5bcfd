// The body's implicit shape (body.md BD-4): the gluteal cleft between the two cheeks and its own
// smooth-union width.
#include <gtest/gtest.h>

#include <cmath>

#include "generate/body_shape.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/generate/body.hpp"
#include "seatfe/mesh/model.hpp"

using namespace seatfe;

namespace {

/// The height straight below (x, y) where `value` changes sign: found by bisection between a
/// point inside the buttock (at the IT) and one well below it.
template <class F>
double surface_height(const generate::detail::BodyShape& b, double x, double y, F value) {
  double lo = -200.0, hi = b.it_apex[0].z();
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    (value(Vec3(x, y, mid)) < 0.0 ? hi : lo) = mid;
  }
  return hi;
}

double skin_height(const generate::detail::BodyShape& b, double x, double y) {
  return surface_height(b, x, y, [&b](const Vec3& p) { return b.flesh_value(p); });
}

/// The cleft's depth at the ITs' x: the surface at the midline above the one under an IT, of
/// the whole flesh or of the two cheeks alone (their own blend)
double cleft_depth(const generate::detail::BodyShape& b, bool cheeks_only) {
  const Vec3& it = b.it_apex[0];
  auto cheeks = [&b](const Vec3& p) {
    return generate::detail::smooth_min(b.flesh[0].eval(p), b.flesh[1].eval(p), b.cleft_blend);
  };
  auto at = [&](double y) {
    return cheeks_only ? surface_height(b, it.x(), y, cheeks) : skin_height(b, it.x(), y);
  };
  return at(0.0) - at(it.y());
}

}  // namespace

TEST(BodyShape, TheCleftsOwnBlendDeepensItByTheBlendsBulge) {
  // BD-4: the cheeks are ellipsoids of half-axes (0.55 x 236, 184 - 56, 0.6 x 176) = (129.8,
  // 128, 105.6) mm centred under the ITs, 56 mm off the midline. Before any blend the midline's
  // skin lies r_z (1 - sqrt(1 - (56 / 128)^2)) = 10.6 mm above the lowest point; where the two
  // cheeks meet, their values are equal and the smooth minimum lowers the flesh's value by k / 4,
  // which moves the surface by (k / 4) / |d value / dz| with |d value / dz| = sqrt(1 - (56 /
  // 128)^2) = 0.899 for this ellipsoid's value (|q / r| - 1) min r: (25 - 1) / 4 / 0.899 = 6.7 mm
  // more depth with a 1 mm blend than with the flesh's 25 mm one (3.7 mm of depth left at 25).
  generate::BodySpec spec;
  spec.dims = generate::Anthropometry{};  // the reference subject: the dimensions above
  const generate::BodyPosture flat{};     // SPA 0: the pan frame is the global one
  const auto wide = generate::detail::body_shape(spec, flat);
  EXPECT_DOUBLE_EQ(wide.cleft_blend, wide.blend) << "by default the flesh's blend";
  spec.cleft_blend = 1.0;
  const auto sharp = generate::detail::body_shape(spec, flat);
  EXPECT_DOUBLE_EQ(sharp.cleft_blend, 1.0);
  EXPECT_NEAR(cleft_depth(sharp, true), 10.6 - 0.25 / 0.899, 0.3);
  EXPECT_NEAR(cleft_depth(wide, true), 10.6 - 6.25 / 0.899, 0.5);
  // the whole flesh: the thighs' blend (k = 25 mm in both) lowers the skin under the ITs more
  // than at the midline, the same way in both
  EXPECT_NEAR(cleft_depth(sharp, false) - cleft_depth(wide, false), 6.7, 1.0);
  // under the ITs the other cheek is 112 mm away, outside any blend: the same skin
  const Vec3& it = sharp.it_apex[0];
  EXPECT_NEAR(skin_height(sharp, it.x(), it.y()), skin_height(wide, it.x(), it.y()), 1e-9);
}

TEST(BodyShape, RefusesACleftBlendOutOfRange) {
  generate::BodySpec spec;
  spec.cleft_blend = 0.5;
  Model m;
  EXPECT_THROW(generate::add_body(m, spec, {}), InputError);
}
