#pragma once
// Fixed-size linear-algebra aliases used across the library (Eigen, header-only).
#include <Eigen/Dense>
#include <cstdint>

namespace seatfe {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// Fourth-order tensor A_iJkL = dP_iJ / dF_kL stored as 9x9 with index (i,J) -> i + 3 J.
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Id = std::int64_t;  ///< a user id as written in a deck
}  // namespace seatfe
