#pragma once
// Compressible Neo-Hookean: first Piola-Kirchhoff stress and its tangent dP/dF.
// Theory: docs/theory/materials.md (sections "Neo-Hookean, decoupled" and "Neo-Hookean, FEBio").
#include "seatfe/core/types.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::material {

class NeoHookeanLaw {
 public:
  explicit NeoHookeanLaw(const NeoHookean& p);
  /// Strain energy per reference volume.
  double energy(const Mat3& F) const;
  /// First Piola-Kirchhoff stress.
  Mat3 stress(const Mat3& F) const;
  /// dP_iJ/dF_kL as 9x9 with index i + 3 J.
  void tangent(const Mat3& F, Mat9& A) const;
  /// Largest eigenvalue c_max of the tangent on strains at F, for the stable step (explicit.md, EX-2).
  double stability_modulus(const Mat3& F) const;
  /// Modulus of the stiffness-form hourglass control (elements.md, EL-8).
  double hourglass_modulus() const { return 2.0 * mu_; }
  double mu() const { return mu_; }
  double bulk() const { return K_; }

 private:
  double mu_, K_, lambda_;
  NeoHookean::Form form_;
};

}  // namespace seatfe::material
