#pragma once
// Membrane elements (*ELEMENT_SHELL with *SECTION_SHELL): constant-strain triangles in total
// Lagrangian form, in-plane stress only (no bending), for skin and other thin layers. A
// quadrilateral is two triangles (1-2-3, 1-3-4). Materials: Neo-Hookean, incompressible through
// the thickness (*MAT_HYPERELASTIC_RUBBER: mu = 2 C10, PR not used), or St. Venant-Kirchhoff
// in plane stress (*MAT_ELASTIC). Theory: docs/theory/elements.md, EL-M1..M6.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe::element {

struct MembraneEntry {
  int row, col;  ///< dofs, 3 node + k
  double value;
};

class Membranes {
 public:
  Membranes() = default;
  /// Every shell of the model; throws InputError naming a degenerate element.
  explicit Membranes(const Model& model);

  bool empty() const { return tri_.empty(); }
  std::size_t size() const { return tri_.size(); }  ///< triangles
  int node(std::size_t t, int a) const { return tri_[t].n[a]; }
  Id element_id(std::size_t t) const { return tri_[t].id; }

  /// Adds rho t A0 / 3 to each node of every triangle (EL-M6).
  void lump_mass(std::vector<double>& mass) const;
  /// Adds the internal forces at x (3 per model node). Returns false, with the element and its
  /// thickness stretch in `err`, when a triangle has degenerated (zero or flipped area).
  bool add_forces(const double* x, double* f, std::string& err) const;
  /// Strain energy at x (EL-M2, EL-M3).
  double energy(const double* x) const;
  /// Appends the consistent tangent d f / d x, dof-level entries (EL-M5).
  void tangent(const double* x, std::vector<MembraneEntry>& out) const;
  /// Largest squared natural frequency of the triangles with their own lumped masses, a
  /// Gershgorin bound on the element tangent (EL-M6); 0 when empty.
  double max_frequency_sq(const double* x) const;

  /// One triangle: internal force (9, node-major) and energy; false if degenerate.
  bool element_force(std::size_t t, const double* x, double fe[9], double* energy) const;
  void element_tangent(std::size_t t, const double* x, Eigen::Matrix<double, 9, 9>& K) const;
  /// Cauchy stress of triangle t in global axes (xx yy zz xy yz zx), plane stress (EL-M4).
  void cauchy(std::size_t t, const double* x, double s[6]) const;

 private:
  struct Tri {
    Id id = 0, part = 0;
    std::array<int, 3> n{};
    std::array<Eigen::Vector2d, 3> G;  ///< dN_a / d(local reference coordinates)
    double area = 0.0, thickness = 0.0, density = 0.0;
    bool neo_hookean = true;
    double mu = 0.0, lambda = 0.0;  ///< NH: mu; SVK: Lame moduli of plane stress
  };
  std::vector<Tri> tri_;
  mutable std::vector<double> fe_;  // add_forces: the element forces before they are gathered
  /// S (2x2 second Piola-Kirchhoff) and optionally the tangent moduli C_IJKL = 2 dS_IJ/dC_KL
  /// (stored [I][J][K][L]) at right Cauchy-Green C; W per unit reference volume.
  static void material(const Tri& t, const Eigen::Matrix2d& C, Eigen::Matrix2d& S, double* W,
                       double (*D)[2][2][2]);
  static Eigen::Matrix<double, 3, 2> deformation(const Tri& t, const double* x);
};

}  // namespace seatfe::element
