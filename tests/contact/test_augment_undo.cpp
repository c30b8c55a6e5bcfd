// The augmented Lagrangian's round can be dropped (docs/theory/contact.md, CT-11): after
// augment() the same coordinates carry a larger force (the offset added to the penetration),
// and undo_augment() brings back exactly the forces before it, so a quasi-static run that
// drops a round that did not converge reports the converged solve's forces.
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/mesh/box_mesh.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

TEST(AugmentUndo, DroppedRoundRestoresTheForces) {
  BoxSpec lo;
  lo.size = Vec3(12, 12, 2);
  lo.divisions = {6, 6, 1};
  BoxSpec up;
  up.origin = Vec3(1.3, 0.7, 1.98);  // 0.02 mm into the lower block
  up.size = Vec3(8, 8, 2);
  up.divisions = {7, 7, 1};
  const Model m = test::two_blocks_in_contact(lo, up);
  contact::ContactOptions o{contact::Scheme::Implicit};
  o.augment_deformable = true;
  contact::ContactSystem cs(m, {}, o);
  std::vector<double> x;
  for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
  auto forces = [&] {
    std::vector<double> f(x.size(), 0.0);
    cs.evaluate(x.data(), 1.0, f);
    return f;
  };
  const std::vector<double> f0 = forces();
  const double pen = cs.augment();
  EXPECT_NEAR(pen, 0.02, 1e-3);  // the largest penetration before the update
  const std::vector<double> f1 = forces();
  const std::vector<double> f2 = (cs.undo_augment(), forces());
  double fmax = 0.0, grew = 0.0, back = 0.0;
  for (std::size_t d = 0; d < f0.size(); ++d) {
    fmax = std::max(fmax, std::abs(f0[d]));
    grew = std::max(grew, std::abs(f1[d]) - std::abs(f0[d]));
    back = std::max(back, std::abs(f2[d] - f0[d]));
  }
  ASSERT_GT(fmax, 0.0) << "the blocks are in contact";
  EXPECT_GT(grew, 0.5 * fmax) << "the round's offset doubles the penetration's force";
  EXPECT_EQ(back, 0.0) << "undo_augment restores the offsets exactly";
}

}  // namespace
