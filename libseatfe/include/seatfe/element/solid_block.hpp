#pragma once
// Reference-configuration data of a block of solid elements (total Lagrangian): shape-function
// gradients at the integration points, weights, hourglass vectors. Built once per run.
// Theory: docs/theory/elements.md.
#include <Eigen/Core>
#include <vector>

#include "seatfe/core/types.hpp"
#include "seatfe/material/law.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::element {

struct SolidBlock {
  ElementType type = ElementType::Hex8;
  SolidFormulation formulation = SolidFormulation::Reduced;
  int npe = 8;  ///< nodes per element
  int ngp = 1;  ///< integration points per element
  Id part_id = 0;
  bool rigid = false;  ///< *MAT_RIGID: carried by a rigid body, no internal forces
  std::vector<Id> ids;
  std::vector<int> conn;       ///< ne * npe node indices
  std::vector<double> B;       ///< ne * ngp * npe * 3: dN_a / dX_j
  std::vector<double> wJ;      ///< ne * ngp: weight times reference Jacobian determinant
  std::vector<double> gamma;   ///< ne * 8 * 4 hourglass vectors (hex8 reduced only)
  std::vector<double> khg;     ///< ne hourglass stiffness (hex8 reduced only)
  std::vector<double> gammaX;  ///< ne * 4 * 3: sum_a gamma_a^m X_a, so q_m = gamma^m . x - gammaX_m
  /// ne * 4 * 3: hX_mj = sum_a h_a^m X_aj (hex8 reduced), so q_m = (h^m . x - F hX_m) / 8
  /// without the 32 gamma values (the batch kernels, elements.md EL-15)
  std::vector<double> hX;
  std::vector<double> G0;      ///< ne * 6: sum_g w_g sum_a B_a B_a^T / V (xx yy zz xy yz zx)
  std::vector<double> volume;  ///< ne exact reference volumes (for lumped mass)
  double density = 0.0;
  /// Explicit mass scaling: per element, the factor on its mass (empty: none; explicit.md EX-12).
  std::vector<double> mass_scale;
  material::Law law = material::LinearElasticLaw(LinearElastic{});

  std::size_t size() const { return ids.size(); }
  bool has_hourglass() const { return !khg.empty(); }

  /// Builds the block; throws InputError naming the element when one is inverted or degenerate.
  static SolidBlock build(const ElementBlock& eb, const Model& model);

 private:
  void set_part(const ElementBlock& eb, const Model& model);
  void store_G0(std::size_t el);
  bool hex_reference(std::size_t e, const Eigen::Matrix<double, 8, 3>& Xe, bool reduced,
                     double& detJ);
  void hourglass_base(std::size_t e, const Eigen::Matrix<double, 8, 3>& Xe, double qm,
                      double hgmod);
};

/// Hexahedron shape-function derivatives dN_a/dxi_j at natural point (xi, eta, zeta).
void hex8_dshape(double xi, double eta, double zeta, double dN[8][3]);

/// Internal force of element e: fe has npe*3 entries (node-major). x: current coordinates
/// (3 per node). `h` is the history of its integration points. Returns min det F.
double element_force(const SolidBlock& b, std::size_t e, const double* X, const double* x,
                     const double* h, double* fe);

/// Consistent tangent d fe / d x of element e (npe*3 square, node-major).
void element_tangent(const SolidBlock& b, std::size_t e, const double* X, const double* x,
                     const double* h, Eigen::MatrixXd& Ke);

/// Strain energy of element e (material plus hourglass), for checks and bookkeeping.
double element_energy(const SolidBlock& b, std::size_t e, const double* X, const double* x,
                      const double* h);

/// Volume-averaged Cauchy stress of element e (xx, yy, zz, xy, yz, zx).
void element_cauchy(const SolidBlock& b, std::size_t e, const double* x, const double* h,
                    double s[6]);

/// Deformation gradient at integration point g of element e.
Mat3 deformation_gradient(const SolidBlock& b, std::size_t e, int g, const double* x);

/// Bound on the squared highest natural frequency of element e with lumped mass in the current
/// configuration (explicit.md, EX-2); the stable step is 2 / omega. `frame` (may be null): for a
/// foam element, its principal frame from the last force evaluation (two columns, 6 doubles),
/// which gives the principal stretches without an eigen-decomposition.
double max_frequency_sq(const SolidBlock& b, std::size_t e, const double* x,
                        const double* frame = nullptr);

}  // namespace seatfe::element
