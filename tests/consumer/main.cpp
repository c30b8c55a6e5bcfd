// Builds a one-element model with the installed library and checks a closed-form answer.
#include <cmath>
#include <cstdio>

#include "seatfe/core/version.hpp"
#include "seatfe/material/neo_hookean_law.hpp"

int main() {
  const seatfe::material::NeoHookeanLaw m(seatfe::NeoHookean::from_moduli(1.0, 10.0));
  seatfe::Mat3 F = seatfe::Mat3::Identity();
  F(0, 1) = 0.3;  // simple shear: sigma_12 = mu g at J = 1
  const double s12 = (m.stress(F) * F.transpose())(0, 1);
  std::printf("seatfe %s: sigma12 = %.6f (expected 0.3)\n", seatfe::version(), s12);
  return std::abs(s12 - 0.3) < 1e-12 ? 0 : 1;
}
