#pragma once
// The output fields of one solver state beside displacement and velocity: element Cauchy
// stress and the contact's nodal forces and pressures. Every writer of states (the command
// line's VTU sink, the C API) takes them from here.
#include <algorithm>
#include <vector>

#include "seatfe/element/solid_block.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::solve {

struct StateFields {
  std::vector<double> stress;  ///< 6 per element (xx yy zz xy yz zx), block order, then shells
  std::vector<double> contact_force;     ///< 3 per node, N, summed over interfaces (empty: none)
  std::vector<double> contact_pressure;  ///< 1 per node, MPa, the largest over interfaces
};

/// The fields at displacement u of a solver (ExplicitSolver or QuasiStaticSolver: blocks(),
/// history(b), contact()); the contact's fields are those of its last evaluation.
template <class Solver>
StateFields state_fields(const Model& model, const Solver& solver, const std::vector<double>& u) {
  StateFields f;
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < model.num_nodes(); ++i)
    for (int k = 0; k < 3; ++k) x[3 * i + k] = model.coords[i][k] + u[3 * i + k];
  for (std::size_t b = 0; b < solver.blocks().size(); ++b) {
    const auto& blk = solver.blocks()[b];
    for (std::size_t e = 0; e < blk.size(); ++e) {
      double s6[6];
      element::element_cauchy(blk, e, x.data(), solver.history(b).data(), s6);
      f.stress.insert(f.stress.end(), s6, s6 + 6);
    }
  }
  // membranes: each shell's Cauchy stress, the mean of its triangles' (EL-M4)
  const auto& mem = solver.membranes();
  std::size_t tri = 0;
  for (const auto& se : model.shells) {
    const int nt = se.nn == 4 ? 2 : 1;
    double s6[6] = {0, 0, 0, 0, 0, 0};
    for (int q = 0; q < nt && tri < mem.size(); ++q, ++tri) {
      double t6[6];
      mem.cauchy(tri, x.data(), t6);
      for (int k = 0; k < 6; ++k) s6[k] += t6[k] / nt;
    }
    f.stress.insert(f.stress.end(), s6, s6 + 6);
  }
  if (const auto* cs = solver.contact()) {
    f.contact_force.assign(3 * model.num_nodes(), 0.0);
    f.contact_pressure.assign(model.num_nodes(), 0.0);
    for (const auto& L : cs->surface_loads())
      for (std::size_t i = 0; i < L.surface->nodes.size(); ++i) {
        const auto n = static_cast<std::size_t>(L.surface->nodes[i]);
        for (int k = 0; k < 3; ++k) f.contact_force[3 * n + k] += L.node_force[3 * i + k];
        f.contact_pressure[n] = std::max(f.contact_pressure[n], L.node_pressure[i]);
      }
    for (const auto& W : cs->wall_loads())  // rigid walls (CT-12)
      for (std::size_t i = 0; i < W.nodes.size(); ++i) {
        const auto n = static_cast<std::size_t>(W.nodes[i]);
        for (int k = 0; k < 3; ++k) f.contact_force[3 * n + k] += W.node_force[3 * i + k];
        f.contact_pressure[n] = std::max(f.contact_pressure[n], W.node_pressure[i]);
      }
  }
  return f;
}

}  // namespace seatfe::solve
