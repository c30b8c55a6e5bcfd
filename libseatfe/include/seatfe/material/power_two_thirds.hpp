#pragma once
// J^(-2/3) for the explicit hot path without a libm call near J = 1 (docs/theory/materials.md,
// NH-7): a Taylor seed and two Newton steps on z^-3 = J, full double precision.
#include <cmath>

namespace seatfe::material {

/// J^(-2/3) for J > 0, within a few ulps of pow (NH-7).
inline double pow_minus_two_thirds(double J) {
  const double e = J - 1.0;
  if (!(std::abs(e) <= 0.1)) {  // far from 1 (or not a number): the library's cube root
    const double c = std::cbrt(J);
    return 1.0 / (c * c);
  }
  // (1 + e)^(-1/3) = 1 - e/3 + 2e^2/9 - 14e^3/81 + 35e^4/243 - ..., error below 1.3e-6 (NH-7)
  double z = 1.0 + e * (-1.0 / 3.0 + e * (2.0 / 9.0 + e * (-14.0 / 81.0 + e * (35.0 / 243.0))));
  // Newton on f(z) = z^-3 - J: z <- z (4 - J z^3) / 3, quadratic, no division (NH-7)
  z = z * (4.0 - J * z * z * z) * (1.0 / 3.0);
  z = z * (4.0 - J * z * z * z) * (1.0 / 3.0);
  return z * z;
}

}  // namespace seatfe::material
