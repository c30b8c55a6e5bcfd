// Element faces looked up by their nodes (find_element_faces): each exterior face of a hex and
// a tet box, its nodes handed over in another order, comes back as exterior_faces gives it
// (owner and outward order); an interior face comes back from the first element holding all
// its nodes; node lists that are no element's face are reported not found; the single lookup
// agrees.
#include <gtest/gtest.h>

#include <algorithm>

#include "seatfe/mesh/exterior_faces.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

// the first element (in block and element order) whose nodes include all of `nodes`
long first_holder(const Model& m, const std::array<int, 4>& nodes) {
  const ElementBlock& b = m.blocks[0];
  const int npe = nodes_per_element(b.type);
  for (std::size_t e = 0; e < b.size(); ++e) {
    const int* cn = &b.connectivity[e * npe];
    if (std::all_of(nodes.begin(), nodes.end(),
                    [&](int n) { return std::find(cn, cn + npe, n) != cn + npe; }))
      return static_cast<long>(e);
  }
  return -1;
}

}  // namespace

TEST(ElementFaces, FoundByTheirNodesInAnyOrder) {
  for (auto type : {ElementType::Hex8, ElementType::Tet4}) {
    BoxSpec s;
    s.size = Vec3(3, 2, 2);
    s.divisions = {3, 2, 2};
    s.type = type;
    const Model m =
        test::box_model(s, LinearElastic{1, 0.3}, 1e-9, type == ElementType::Tet4 ? 10 : 1);
    const std::vector<ElementFace> ext = exterior_faces(m, {m.blocks[0].part_id});
    ASSERT_FALSE(ext.empty());
    std::vector<std::array<int, 4>> lists;
    for (const auto& f : ext) {
      std::array<int, 4> r = f.nodes;
      if (f.num_nodes == 4)
        std::rotate(r.begin(), r.begin() + 2, r.end());
      else
        r = {f.nodes[2], f.nodes[0], f.nodes[1], f.nodes[1]};
      lists.push_back(r);
    }
    // an interior face: element 0's face shared with its neighbour along x (hex: local face
    // 3, nodes 1 2 6 5; tet: the box's first hex's six tets share faces among themselves)
    const ElementBlock& b = m.blocks[0];
    const int* c0 = &b.connectivity[0];
    const std::array<int, 4> inner = type == ElementType::Hex8
                                         ? std::array<int, 4>{c0[1], c0[2], c0[6], c0[5]}
                                         : std::array<int, 4>{c0[0], c0[1], c0[2], c0[2]};
    lists.push_back(inner);
    lists.push_back({-5, -6, -7, -8});  // no element's
    std::vector<char> found;
    const std::vector<ElementFace> got = find_element_faces(m, lists, found);
    ASSERT_EQ(got.size(), lists.size());
    for (std::size_t k = 0; k < ext.size(); ++k) {
      ASSERT_TRUE(found[k]) << k;
      EXPECT_EQ(got[k].nodes, ext[k].nodes) << k;
      EXPECT_EQ(got[k].element, ext[k].element) << k;
      ElementFace one;
      ASSERT_TRUE(find_element_face(m, lists[k], one));
      EXPECT_EQ(one.nodes, got[k].nodes);
    }
    const std::size_t q = ext.size();
    ASSERT_TRUE(found[q]);
    EXPECT_EQ(static_cast<long>(got[q].element), first_holder(m, inner));
    EXPECT_FALSE(found[q + 1]);
    ElementFace none;
    EXPECT_FALSE(find_element_face(m, lists[q + 1], none));
  }
}
