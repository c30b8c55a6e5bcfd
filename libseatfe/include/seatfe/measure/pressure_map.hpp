#pragma once
// A pressure mat on a cushion's top surface (docs/theory/measures.md, MS-2): rows x columns
// square sensors of one pitch; a sensor's pressure is the contact force through its cell over
// the cell area. Rows run along the support's local x (row 0 at the rear or bottom edge),
// columns along y.
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/core/types.hpp"

namespace seatfe::measure {

/// Where a mat lies: its corner, the unit directions of its rows (u, local x) and columns (v,
/// local y), and the outward normal of the cushion it covers (n = u x v).
struct MatPlacement {
  Vec3 origin = Vec3::Zero();
  Vec3 u = Vec3::UnitX();
  Vec3 v = Vec3::UnitY();
  int rows = 48, cols = 48;
  double pitch = 12.7;  ///< mm (XSENSOR X3 PRO V6)
  Vec3 normal() const { return u.cross(v).normalized(); }
};

/// A map of sensor pressures, kPa, row-major.
struct PressureMap {
  int rows = 0, cols = 0;
  double pitch = 0.0;  ///< mm
  std::vector<double> kpa;
  PressureMap() = default;
  PressureMap(int r, int c, double p) : rows(r), cols(c), pitch(p), kpa(std::size_t(r * c), 0.0) {}
  double& at(int r, int c) { return kpa[std::size_t(r * cols + c)]; }
  double at(int r, int c) const { return kpa[std::size_t(r * cols + c)]; }
  double cell_area() const { return pitch * pitch; }  ///< mm^2
  /// Force through the map, N: sum of p a over every sensor (MS-2).
  double force() const;
};

/// Builds the map of a loaded cushion surface (MS-2). Each node's normal force (into the
/// cushion) is shared among its segments by their quarter areas, each segment's force spread
/// over the cells by its exact overlap with each (projected on the mat) in the reference
/// configuration (the mat moves with the foam), and each cell's force divided by the cell area.
/// Tensile (pulling) normal forces count as zero. `coords`: the model's reference coordinates.
/// Total force is conserved for segments inside the mat; `outside` returns the force that fell off
/// the mat, N.
PressureMap pressure_map(const MatPlacement& mat, const contact::SurfaceLoad& load,
                         const std::vector<Vec3>& coords, double* outside = nullptr);

}  // namespace seatfe::measure
