#pragma once
// Private: the sliding interface between the flesh and the pelvis around the ischial
// tuberosities (docs/theory/body.md, BD-9): the flesh side of the interface gets its own nodes,
// so the flesh can slide on the bone through a tiebreak contact instead of moving with it.
#include <array>
#include <cstddef>
#include <vector>

#include "seatfe/core/types.hpp"
#include "seatfe/generate/tet_mesher.hpp"

namespace seatfe::generate::detail {

struct SlidingSplit {
  /// The interface triangles, mesh node indices, each outward from its own side: flesh faces
  /// on the new (flesh) nodes, bone faces on the original (bone) nodes.
  std::vector<std::array<int, 3>> flesh_faces, bone_faces;
  std::size_t new_nodes = 0;  ///< flesh nodes split from the bone (appended to mesh.points)
};

/// Splits the flesh from the bone tetrahedra of `bone_label` (is_bone[e] and label[e] equal to
/// it) over their shared faces whose centroid lies within `radius` of one of `centres`. A node of
/// such a face gets a flesh copy unless it also lies on a shared face outside the region (the
/// rim stays tied, so the flesh cannot peel off at the region's edge); every flesh tetrahedron
/// is renumbered to the copies. Faces whose three nodes all stay tied are not part of the
/// interface. The new nodes are appended to mesh.points at their originals' positions.
SlidingSplit split_flesh_from_bone(TetMesh& mesh, const std::vector<bool>& is_bone,
                                   const std::vector<int>& label, int bone_label,
                                   const std::vector<Vec3>& centres, double radius);

}  // namespace seatfe::generate::detail
