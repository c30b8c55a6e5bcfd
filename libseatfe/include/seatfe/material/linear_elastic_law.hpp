#pragma once
// Linear elastic: Hooke's law in small strain, St. Venant-Kirchhoff in large deformation.
// Theory: docs/theory/materials.md ("Linear elastic").
#include "seatfe/core/types.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::material {

class LinearElasticLaw {
 public:
  explicit LinearElasticLaw(const LinearElastic& p);
  double energy(const Mat3& F) const;
  Mat3 stress(const Mat3& F) const;
  void tangent(const Mat3& F, Mat9& A) const;
  /// Largest eigenvalue c_max of the tangent on strains at F, for the stable step (explicit.md,
  /// EX-2).
  double stability_modulus(const Mat3& F) const;
  double hourglass_modulus() const { return 2.0 * mu_; }

 private:
  double lambda_, mu_;
};

}  // namespace seatfe::material
