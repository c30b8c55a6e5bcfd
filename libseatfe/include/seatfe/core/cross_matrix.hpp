#pragma once
// [a]x, the matrix of the cross product: [a]x w = a x w.
#include "seatfe/core/types.hpp"

namespace seatfe {

inline Mat3 cross_matrix(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace seatfe
