#include "discretisation.hpp"

#include <sstream>

#include "seatfe/core/error.hpp"

namespace seatfe::solve::detail {

Discretisation::Discretisation(const Model& model) {
  model.validate();
  if (model.blocks.empty()) throw InputError("", "model has no elements");
  const std::size_t nn = model.num_nodes();
  for (const auto& c : model.curves) curves[c.id] = &c;
  X.resize(3 * nn);
  for (std::size_t i = 0; i < nn; ++i)
    for (int k = 0; k < 3; ++k) X[3 * i + k] = model.coords[i][k];
  for (const auto& eb : model.blocks) blocks.push_back(element::SolidBlock::build(eb, model));
  mass.assign(nn, 0.0);
  for (const auto& b : blocks)
    for (std::size_t e = 0; e < b.size(); ++e)
      for (int q = 0; q < b.npe; ++q)  // row-sum lumping (explicit.md, EX-1)
        mass[b.conn[e * b.npe + q]] += b.density * b.volume[e] / b.npe;
  dof_kind.assign(3 * nn, kFree);
  for (std::size_t i = 0; i < nn; ++i)
    if (mass[i] == 0.0)
      for (int k = 0; k < 3; ++k) dof_kind[3 * i + k] = kFixed;  // node on no element
  for (const auto& s : model.spcs)
    for (int n : s.nodes)
      for (int k = 0; k < 3; ++k)
        if (s.dof[k]) dof_kind[3 * n + k] = kFixed;
  for (std::size_t q = 0; q < model.motions.size(); ++q)
    for (int n : model.motions[q].nodes)
      dof_kind[3 * n + model.motions[q].dof - 1] = static_cast<int>(q);
}

std::string inverted_message(const element::SolidBlock& b, long e, double J) {
  std::ostringstream o;
  o << "element " << b.ids[static_cast<std::size_t>(e)] << " (part " << b.part_id
    << ") inverted (det F = " << J << ")";
  return o.str();
}

std::vector<SetReaction> set_reactions(const Model& model, const std::vector<double>& react) {
  std::vector<SetReaction> out;
  for (const auto& spc : model.spcs) {
    SetReaction r{"spc", spc.set_id, Vec3::Zero()};
    for (int n : spc.nodes)
      for (int k = 0; k < 3; ++k)
        if (spc.dof[k]) r.force[k] += react[3 * static_cast<std::size_t>(n) + k];
    out.push_back(r);
  }
  for (const auto& pm : model.motions) {
    SetReaction r{"prescribed_motion", pm.set_id, Vec3::Zero()};
    for (int n : pm.nodes)
      r.force[pm.dof - 1] += react[3 * static_cast<std::size_t>(n) + pm.dof - 1];
    out.push_back(r);
  }
  return out;
}

}  // namespace seatfe::solve::detail
