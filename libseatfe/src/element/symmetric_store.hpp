#pragma once
// Private: a symmetric 3 x 3 tensor as its six components in the order the library stores
// stresses and G0 (xx, yy, zz, xy, yz, zx; docs/theory/elements.md).
#include "seatfe/core/types.hpp"

namespace seatfe::element::detail {

inline void store_symmetric(const Mat3& A, double* o) {
  o[0] = A(0, 0);
  o[1] = A(1, 1);
  o[2] = A(2, 2);
  o[3] = A(0, 1);
  o[4] = A(1, 2);
  o[5] = A(2, 0);
}

}  // namespace seatfe::element::detail
