#pragma once
// Soft tissue under the ischial tuberosities (docs/theory/measures.md, MS-7..8): mean thickness
// and volume of flesh inside a vertical cylinder centred under an IT, before and after loading,
// and the two reduction figures the experiment compares (volume-based R, thickness-based).
#include <array>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe::measure {

using Triangle = std::array<Vec3, 3>;

/// The closed boundary of a group of parts as triangles (each quadrilateral face split in two),
/// outward, at the coordinates X + u (u: 3 per node, or none for the reference configuration).
std::vector<Triangle> boundary_triangles(const Model& model, const std::vector<Id>& parts,
                                         const std::vector<double>* u = nullptr);

/// A vertical cylinder (axis along global z) through (x, y).
struct Cylinder {
  double x = 0.0, y = 0.0;
  double diameter = 20.0;  ///< mm (the experiment's ROIs: 20 and 50 mm)
};

struct TissueSample {
  double mean_thickness_mm = 0.0;  ///< mean over the lines that meet the bone (MS-7)
  double volume_mm3 = 0.0;         ///< flesh in the cylinder below the apex plane (MS-8)
  double apex_z = 0.0;             ///< lowest bone point inside the cylinder, mm
  int lines = 0, lines_on_bone = 0;
};

/// Measures one state (MS-7, MS-8). `flesh`: the flesh's closed boundary (bone interfaces
/// included); `bone`: the bone surfaces above it. `rings` x 4 `rings` lines sample the disk
/// (midpoint rule in r and theta, area-weighted). Throws std::invalid_argument when no line
/// of the cylinder meets the bone.
TissueSample measure_tissue(const std::vector<Triangle>& flesh, const std::vector<Triangle>& bone,
                            const Cylinder& roi, int rings = 12);

struct TissueChange {
  TissueSample preload, loaded;
  double r_volume_pct = 0.0;     ///< R = (1 - V_loaded / V_preload) x 100 (MS-8)
  double r_thickness_pct = 0.0;  ///< (1 - T_loaded / T_preload) x 100 (MS-7)
};

TissueChange tissue_change(const TissueSample& preload, const TissueSample& loaded);

}  // namespace seatfe::measure
