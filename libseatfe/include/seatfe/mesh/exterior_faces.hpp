#pragma once
// Faces of solid elements, oriented with the outward normal, and the exterior (unshared) faces
// of a group of parts: the raw material of contact surfaces and of pressure outputs.
#include <array>
#include <cstddef>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe {

/// The faces of a positively oriented 4-node tetrahedron, node positions within the element,
/// counter-clockwise seen from outside (the fourth node is opposite).
inline constexpr int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

struct ElementFace {
  std::array<int, 4> nodes{};  ///< node indices, counter-clockwise seen from outside; a
                               ///< triangle repeats its third node
  int num_nodes = 4;
  std::size_t block = 0;    ///< element block of the owning element
  std::size_t element = 0;  ///< element within the block
};

/// Faces of the elements of `parts` that no other element of those parts shares, outward.
std::vector<ElementFace> exterior_faces(const Model& model, const std::vector<Id>& parts);

/// The element face with the same nodes as `nodes` (any order), searched among all elements,
/// oriented outward; false when no element has such a face.
bool find_element_face(const Model& model, const std::array<int, 4>& nodes, ElementFace& out);

/// find_element_face for each node list, in one pass over the elements (O(elements + lists));
/// found[k] is false where no element has list k's face.
std::vector<ElementFace> find_element_faces(const Model& model,
                                            const std::vector<std::array<int, 4>>& nodes,
                                            std::vector<char>& found);

/// Volume of element e of block b in the reference configuration (tetrahedral split).
double reference_volume(const Model& model, std::size_t block, std::size_t element);

}  // namespace seatfe
