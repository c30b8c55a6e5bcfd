#pragma once
// A material law ready for evaluation: the runtime counterpart of a Model's Material.
// Element kernels visit the variant once per block, never per integration point.
#include <type_traits>
#include <variant>

#include "seatfe/material/foam_law.hpp"
#include "seatfe/material/linear_elastic_law.hpp"
#include "seatfe/material/neo_hookean_law.hpp"

namespace seatfe::material {

using Law = std::variant<LinearElasticLaw, NeoHookeanLaw, FoamLaw>;

/// Builds the law of material `m`; needs the model for curves. Throws InputError.
Law make_law(const Material& m, const Model& model);

// Uniform calls across laws; `h` is the per-point history (foam Wmax), ignored by the others.
template <class L>
Mat3 pk1(const L& law, const Mat3& F, double h) {
  if constexpr (std::is_same_v<L, FoamLaw>)
    return law.stress(F, h);
  else
    return law.stress(F);
}
template <class L>
void dpk1(const L& law, const Mat3& F, double h, Mat9& A) {
  if constexpr (std::is_same_v<L, FoamLaw>)
    law.tangent(F, h, A);
  else
    law.tangent(F, A);
}
template <class L>
double update_history(const L& law, const Mat3& F, double h) {
  if constexpr (std::is_same_v<L, FoamLaw>)
    return law.update_history(F, h);
  else
    return h;
}
template <class L>
double strain_energy(const L& law, const Mat3& F) {
  return law.energy(F);
}

}  // namespace seatfe::material
