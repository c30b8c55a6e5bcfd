// Far nodes skip the closest-point search (docs/theory/contact.md, CT-3): the skip must be
// exact. Two blocks close in on each other from eight search radii apart (both move, one
// deforms, each by about a twentieth of a radius per step) and are then pressed together; at
// every step the forces of the contact system that has been skipping since the start are
// compared with those of a fresh system (no skip history: every node searched) at the same
// coordinates, and so are the nodes found within the search radius. Leaving the node's own motion
// or the master surface's motion out of the bound makes it fail.
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/mesh/box_mesh.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

Model two_blocks(double gap) {
  BoxSpec lo;
  lo.size = Vec3(12, 12, 2);
  lo.divisions = {6, 6, 1};
  BoxSpec up;
  up.origin = Vec3(1.3, 0.7, 2.0 + gap);
  up.size = Vec3(8, 8, 2);
  up.divisions = {7, 7, 1};
  return test::two_blocks_in_contact(lo, up);  // frictionless: no history besides the skips
}

TEST(FarNodes, SkippingTheSearchChangesNoForce) {
  const double gap = 8.0;  // the search radius is half the largest segment: 1 mm here
  const Model m = two_blocks(gap);
  contact::ContactSystem cs(m, {}, {contact::Scheme::Implicit});
  std::vector<double> x;
  for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
  const std::vector<double> X = x;
  long searched = 0, possible = 0;
  int steps_in_contact = 0;
  const int steps = 100;
  for (int s = 1; s <= steps; ++s) {
    const double t = std::min(1.0, double(s) / (0.8 * steps));  // then 20 steps pressed
    for (std::size_t i = 0; i < m.num_nodes(); ++i) {
      const double* P = &X[3 * i];
      if (m.node_ids[i] >= 1000) {  // down by half the gap + 0.1, a tilt and a slide
        x[3 * i] = P[0] + 0.6 * t + 0.002 * s;
        x[3 * i + 2] = P[2] - (0.5 * gap + 0.1) * t + 0.01 * t * (P[0] - 5.0);
      } else {  // the lower block comes up by half the gap, and its top waves
        x[3 * i + 2] = P[2] + 0.5 * gap * t * P[2] / 2.0 +
                       0.03 * std::sin(0.06 * s + 0.7 * P[0]) * std::cos(0.5 * P[1]);
      }
    }
    std::vector<double> f(x.size(), 0.0), g(x.size(), 0.0);
    cs.evaluate(x.data(), 1.0, f);
    contact::ContactSystem fresh(m, {}, {contact::Scheme::Implicit});
    fresh.evaluate(x.data(), 1.0, g);
    const auto r = cs.results()[0], rf = fresh.results()[0];
    ASSERT_EQ(r.near_nodes, rf.near_nodes) << "step " << s;  // within the radius: found
    ASSERT_EQ(r.active_nodes, rf.active_nodes) << "step " << s;
    double fmax = 0.0, dmax = 0.0;
    for (std::size_t d = 0; d < f.size(); ++d) {
      fmax = std::max(fmax, std::abs(g[d]));
      dmax = std::max(dmax, std::abs(f[d] - g[d]));
    }
    ASSERT_LE(dmax, 1e-12 * fmax) << "step " << s;
    steps_in_contact += r.active_nodes > 0;
    searched += r.searched_nodes;
    possible += rf.searched_nodes;
  }
  EXPECT_GT(steps_in_contact, 5);  // the blocks did meet
  // most of the way down every node is far: the skipping system searched far fewer
  EXPECT_LT(static_cast<double>(searched), 0.3 * static_cast<double>(possible));
}

}  // namespace
