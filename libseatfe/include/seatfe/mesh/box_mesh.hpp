#pragma once
// Structured meshes of a box: hexahedra, or each hexahedron split into six tetrahedra.
// Used by the seat builder, the verification tests and the benchmarks.
#include <array>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe {

struct BoxSpec {
  Vec3 origin = Vec3::Zero();
  Vec3 size = Vec3::Ones();
  std::array<int, 3> divisions{1, 1, 1};
  ElementType type = ElementType::Hex8;
  Id part_id = 1;
  Id first_node_id = 1;  ///< ids are consecutive from here
  Id first_element_id = 1;
};

/// The node grid of a box that was added to a model.
struct BoxGrid {
  std::array<int, 3> n{};       ///< divisions
  std::vector<int> node_index;  ///< (n0+1)(n1+1)(n2+1) model node indices, x fastest
  int node(int i, int j, int k) const {
    return node_index[static_cast<std::size_t>((k * (n[1] + 1) + j) * (n[0] + 1) + i)];
  }
  /// Nodes on the face where coordinate `axis` is at its minimum (side 0) or maximum (side 1).
  std::vector<int> face(int axis, int side) const;
};

/// Appends the nodes and one element block of a box to `model` (the part must be added by the
/// caller). Returns the node grid.
BoxGrid add_box(Model& model, const BoxSpec& spec);

}  // namespace seatfe
