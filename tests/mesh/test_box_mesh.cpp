// Box meshes: node and element counts, positive volumes, faces.
#include <gtest/gtest.h>

#include "seatfe/element/solid_block.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

TEST(BoxMesh, HexAndTetCountsAndVolume) {
  for (auto type : {ElementType::Hex8, ElementType::Tet4}) {
    BoxSpec s;
    s.size = Vec3(4, 3, 2);
    s.divisions = {4, 3, 2};
    s.type = type;
    BoxGrid g;
    Model m =
        test::box_model(s, LinearElastic{1, 0.3}, 1e-9, type == ElementType::Tet4 ? 10 : 1, &g);
    EXPECT_EQ(m.num_nodes(), 5u * 4u * 3u);
    EXPECT_EQ(m.num_elements(), (type == ElementType::Hex8 ? 1u : 6u) * 24u);
    const auto b = element::SolidBlock::build(m.blocks[0], m);
    double V = 0.0;
    for (double v : b.volume) {
      EXPECT_GT(v, 0.0);
      V += v;
    }
    EXPECT_NEAR(V, 24.0, 1e-12);
    EXPECT_EQ(g.face(2, 1).size(), 20u);
    for (int n : g.face(0, 0)) EXPECT_DOUBLE_EQ(m.coords[n].x(), 0.0);
  }
}
