#pragma once
// The load of a fluid-filled cavity on its closed surface: volume by the divergence theorem over
// the surface triangulated as the contact surfaces are (a quadrilateral is four triangles around
// its centroid), pressure p = K ln(V0 / V), nodal forces p dV/dx, and the load stiffness.
// Theory: docs/theory/cavity.md.
#include <array>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe::element {

struct CavityEntry {
  int row, col;  ///< dofs, 3 node + k
  double value;
};

class CavityLoad {
 public:
  /// Builds the cavity's surface from its segment set; V0 from the reference coordinates.
  CavityLoad(const Model& model, const Cavity& cavity);

  Id id() const { return id_; }
  double bulk() const { return K_; }
  double reference_volume() const { return V0_; }
  /// V = sum over triangles (a, b, c) of a . (b x c) / 6 (CV-1).
  double volume(const double* x) const;
  /// p = K ln(V0 / V) (CV-2).
  double pressure(double V) const;
  /// dV/dx for every dof (3 per node of the model; zero off the surface) (CV-3).
  void volume_gradient(const double* x, std::vector<double>& g) const;
  /// Appends scale * d2V/dx2 (CV-4), dof-level entries.
  void volume_hessian(const double* x, double scale, std::vector<CavityEntry>& out) const;
  /// Energy stored in the fluid, K (V ln(V / V0) - V + V0) (CV-5).
  double energy(double V) const;
  const std::vector<std::array<int, 4>>& segments() const { return seg_; }

 private:
  Id id_ = 0;
  double K_ = 0.0, V0_ = 0.0;
  std::vector<std::array<int, 4>> seg_;  // node indices, a triangle repeats [2]
};

}  // namespace seatfe::element
