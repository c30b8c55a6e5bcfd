#pragma once
// Tetrahedral meshing of a labelled implicit domain (CGAL Mesh_3 behind this header): every
// point of space has a label (0 outside, > 0 the subdomain it lies in); the mesh conforms to
// the surfaces between labels, with a target edge length that varies in space.
// Theory: docs/theory/body.md, BD-5.
#include <array>
#include <functional>
#include <vector>

#include "seatfe/core/types.hpp"

namespace seatfe::generate {

struct LabelledDomain {
  std::function<int(const Vec3&)> label;      ///< 0 outside; subdomain labels > 0
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  ///< a box that holds every labelled point, mm
  std::function<double(const Vec3&)> size;    ///< target edge length at a point, mm
  /// Cells of these labels may be as large as `free_cell_size` (rigid parts: only their
  /// surface matters); their surfaces still follow `size`.
  std::vector<int> free_labels;
  double free_cell_size = 1e3;
  double facet_distance = 1.0;  ///< largest distance of a surface facet from the surface, mm
  double facet_angle_deg = 25.0;
  double radius_edge_ratio = 3.0;
  double relative_error = 1e-5;  ///< of the surface point search, over the box diagonal
  /// Sliver exudation (weight pumping). It ends by itself, so the mesh is the same on every
  /// run and machine.
  bool exude = true;
  /// A time limit on it (0: none; a limit makes the mesh depend on the machine).
  double exude_time_s = 0.0;
  /// Sliver perturbation time limit (0: no perturbation). It ends only on its limit, so a mesh
  /// built with it depends on the machine's speed and load.
  double perturb_time_s = 0.0;
  double odt_time_s = 0.0;         ///< optimal Delaunay smoothing time limit (0: none)
  double sliver_bound_deg = 15.0;  ///< dihedral angle the sliver passes aim above
  unsigned seed = 1;               ///< the same seed gives the same mesh
  /// Points inside the subdomains (at least one per connected component, above all small
  /// ones): the surfaces around them are found by rays from each before refinement, so no
  /// subdomain is missed however small it is.
  std::vector<Vec3> seeds;
};

struct TetMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;  ///< positively oriented (volume > 0)
  std::vector<int> labels;               ///< per tet: the subdomain label
};

/// Meshes every subdomain of `domain`. Throws std::invalid_argument for an empty box or a
/// missing function, std::runtime_error when the mesher returns no tetrahedra.
TetMesh mesh_labelled_domain(const LabelledDomain& domain);

/// Shortest altitude over longest edge of a tetrahedron, 0 (flat) to sqrt(2/3) (regular).
double tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace seatfe::generate
