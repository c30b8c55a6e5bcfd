#include "seatfe/measure/support_frame.hpp"

#include <cmath>
#include <numbers>

namespace seatfe::measure {

SagittalForce to_local(SagittalForce g, double tilt_deg) {
  const double t = tilt_deg * std::numbers::pi / 180.0;
  return {g.fx * std::cos(t) + g.fz * std::sin(t),
          -g.fx * std::sin(t) + g.fz * std::cos(t)};  // (MS-1)
}

}  // namespace seatfe::measure
