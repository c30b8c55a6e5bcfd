#pragma once
// Private: what both solvers build from a Model: element blocks, reference coordinates, lumped
// nodal masses and the kind of every dof (free, fixed, or prescribed by motion q).
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "../core/scoped_timer.hpp"
#include "seatfe/element/membrane.hpp"
#include "seatfe/element/nodal_pressure.hpp"
#include "seatfe/element/solid_block.hpp"
#include "seatfe/mesh/model.hpp"
#include "seatfe/rigid/joint.hpp"
#include "seatfe/rigid/rigid_body.hpp"
#include "seatfe/solve/explicit_solver.hpp"

namespace seatfe::solve::detail {

inline constexpr int kFree = -1, kFixed = -2, kRigid = -3;

struct Discretisation {
  std::vector<element::SolidBlock> blocks;
  /// per block: its nodal-pressure correction (empty unless ELFORM 13; elements.md, EL-17);
  /// holds a pointer into `blocks`, so a Discretisation is neither copied nor moved
  std::vector<element::NodalPressure> nodal_pressure;
  element::Membranes membranes;  ///< the shells (elements.md, EL-M1)
  std::vector<double> X;         ///< reference coordinates, 3 per node
  std::vector<double> mass;      ///< lumped mass per node (explicit.md, EX-1)
  std::vector<int> dof_kind;     ///< kFree, kFixed, or the index of the prescribed motion
  std::map<Id, const Curve*> curves;
  std::vector<rigid::RigidBody> bodies;  ///< one per *MAT_RIGID part
  std::vector<rigid::Joint> joints;      ///< one per discrete beam

  /// Validates the model and builds everything; throws InputError.
  explicit Discretisation(const Model& model);
  Discretisation(const Discretisation&) = delete;
  Discretisation& operator=(const Discretisation&) = delete;
  std::size_t num_nodes() const { return mass.size(); }

 private:
  void elements_and_masses(const Model& model);
  std::vector<int> rigid_owners(const Model& model);
  void make_bodies(const Model& model, const std::vector<int>& body_of);
  void make_joints(const Model& model, const std::vector<int>& body_of);
  void constrain_dofs(const Model& model, const std::vector<int>& body_of);
};

/// "element E (part P) inverted (det F = J)".
std::string inverted_message(const element::SolidBlock& b, long e, double J);

/// The lowest-numbered inverted element of a parallel element loop (thread-safe record).
struct FirstInversion {
  long element = -1;
  double J = 0.0;
  void record(long e, double detJ) {
#pragma omp critical(seatfe_first_inversion)
    if (element < 0 || e < element) {
      element = e;
      J = detJ;
    }
  }
  bool found() const { return element >= 0; }
};

/// Support forces per SPC set and per prescribed-motion set from the reactions of every dof
/// (explicit.md, EX-7).
std::vector<SetReaction> set_reactions(const Model& model, const std::vector<double>& react);

using seatfe::detail::ScopedTimer;  // the solver statistics' timer (core/scoped_timer.hpp)

}  // namespace seatfe::solve::detail
