#pragma once
// Private: what both solvers build from a Model: element blocks, reference coordinates, lumped
// nodal masses and the kind of every dof (free, fixed, or prescribed by motion q).
#include <map>
#include <string>
#include <vector>

#include "seatfe/element/solid_block.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::solve::detail {

inline constexpr int kFree = -1, kFixed = -2;

struct Discretisation {
  std::vector<element::SolidBlock> blocks;
  std::vector<double> X;      ///< reference coordinates, 3 per node
  std::vector<double> mass;   ///< lumped mass per node (explicit.md, EX-1)
  std::vector<int> dof_kind;  ///< kFree, kFixed, or the index of the prescribed motion
  std::map<Id, const Curve*> curves;

  /// Validates the model and builds everything; throws InputError.
  explicit Discretisation(const Model& model);
  std::size_t num_nodes() const { return mass.size(); }
};

/// "element E (part P) inverted (det F = J)".
std::string inverted_message(const element::SolidBlock& b, long e, double J);

}  // namespace seatfe::solve::detail
