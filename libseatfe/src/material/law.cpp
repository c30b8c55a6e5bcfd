#include "seatfe/material/law.hpp"

#include <string>

#include "seatfe/core/error.hpp"

namespace seatfe::material {

Law make_law(const Material& m, const Model& model) {
  if (const auto* p = std::get_if<LinearElastic>(&m.law)) return LinearElasticLaw(*p);
  if (const auto* p = std::get_if<NeoHookean>(&m.law)) return NeoHookeanLaw(*p);
  if (m.rigid() || std::holds_alternative<LinearDiscreteBeam>(m.law))
    throw InputError("", "material " + std::to_string(m.id) +
                             " is not a solid material (rigid or discrete beam)");
  const auto& f = std::get<LowDensityFoam>(m.law);
  const Curve* c = model.find_curve(f.curve_id);
  if (!c)
    throw InputError("", "material " + std::to_string(m.id) +
                             " (low-density foam) refers to missing curve " +
                             std::to_string(f.curve_id));
  return FoamLaw(f, *c);
}

}  // namespace seatfe::material
