#pragma once
// A load curve (*DEFINE_CURVE): piecewise linear, abscissa strictly increasing.
#include <string>
#include <vector>

#include "seatfe/core/types.hpp"

namespace seatfe {

struct Curve {
  Id id = 0;
  int sidr = 0;  ///< 0 transient only, 1 dynamic relaxation only, 2 both (LS-DYNA SIDR)
  double sfa = 1.0, sfo = 1.0, offa = 0.0, offo = 0.0;  ///< abscissa/ordinate scale, offset
  std::vector<double> a, o;                             ///< points as written in the deck
  std::string title;

  /// Value at abscissa t on the points (sfa (a + offa), sfo (o + offo)), LS-DYNA manual
  /// *DEFINE_CURVE; constant beyond the ends.
  double operator()(double t) const;
  /// Slope d value / d t at t (right-sided at a kink, zero beyond the ends).
  double slope(double t) const;
  bool operator==(const Curve&) const = default;
};

}  // namespace seatfe
