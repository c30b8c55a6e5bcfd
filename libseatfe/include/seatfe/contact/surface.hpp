#pragma once
// A contact surface: outward segments (element faces) with their penalty base stiffness, and the
// distinct nodes on it with their tributary areas. Theory: docs/theory/contact.md.
#include <array>
#include <string>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe::contact {

struct Surface {
  std::string name;                           ///< e.g. "contact 1 slave (part 2)", for messages
  std::vector<std::array<int, 4>> segments;   ///< node indices, outward; a triangle repeats [2]
  std::vector<double> seg_stiffness;          ///< K A^2 / V of the owning element (CT-1)
  std::vector<double> seg_size;               ///< sqrt of the reference area, mm
  std::vector<int> nodes;                     ///< distinct node indices, ascending
  std::vector<double> node_stiffness;         ///< share of the adjacent segments' stiffness (CT-1)
  std::vector<double> node_area;              ///< reference tributary area (CT-8)
  std::vector<int> adj_start, adj;            ///< segments around node i: adj[adj_start[i]..]
  std::vector<std::array<int, 4>> seg_local;  ///< the segments' nodes as indices into nodes
  std::size_t size() const { return segments.size(); }
  static bool is_triangle(const std::array<int, 4>& s) { return s[3] == s[2]; }
};

/// Builds the surface named by `ref`: the exterior faces of a part or a part set, or the
/// segments of a segment set (each must be a face of a solid element). Throws InputError.
Surface build_surface(const Model& model, const SurfaceRef& ref, const std::string& name);

/// The exterior faces of a group of parts as a surface.
Surface build_surface_of_parts(const Model& model, const std::vector<Id>& parts,
                               const std::string& name);

/// Bulk modulus used for the penalty stiffness of a material (CT-1); for MAT_57 the largest
/// slope of its curve when the curve is given (LS-DYNA's KCON default), at least E / 3.
double contact_bulk_modulus(const Material& m, const Curve* curve = nullptr);

}  // namespace seatfe::contact
