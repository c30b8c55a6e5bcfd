#pragma once
// Follower pressure on segment sets (*LOAD_SEGMENT_SET, docs/theory/loads.md, LD-1..LD-3): each
// segment a triangle (a quadrilateral two, 1-2-3 and 1-3-4) loaded by -p a / 3 at each of its
// nodes, a the current area vector; the load stiffness for the quasi-static tangent.
#include <array>
#include <vector>

#include "seatfe/element/membrane.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::element {

class PressureLoads {
 public:
  PressureLoads() = default;
  explicit PressureLoads(const Model& model);
  bool empty() const { return loads_.empty(); }
  /// The loads' curve ids and scale factors, one per *LOAD_SEGMENT_SET.
  std::size_t size() const { return loads_.size(); }
  Id curve(std::size_t k) const { return loads_[k].curve; }
  double scale(std::size_t k) const { return loads_[k].sf; }
  /// Adds the nodal forces of load k at pressure p and positions x (LD-1).
  void add_forces(std::size_t k, double p, const double* x, double* f) const;
  /// Appends d(-f)/dx of load k, symmetrised: exact for closed surfaces (LD-2, LD-3).
  void stiffness(std::size_t k, double p, const double* x, std::vector<MembraneEntry>& out) const;

 private:
  struct Load {
    Id curve = 0;
    double sf = 1.0;
    std::vector<std::array<int, 3>> tri;
  };
  std::vector<Load> loads_;
};

}  // namespace seatfe::element
