#pragma once
// Private: the normal penalty law and the Coulomb return map (docs/theory/contact.md).
#include <cmath>

#include "seatfe/core/types.hpp"

namespace seatfe::contact::detail {

/// Normal force for penetration d >= 0 with stiffness k; smoothed (C1) over [0, d0] when
/// d0 > 0 (CT-6): F = k d^2 / (2 d0) below d0, k (d - d0/2) above. dF is dF/dd.
inline double penalty_force(double k, double d, double d0, double& dF) {
  if (d <= 0.0) return dF = 0.0, 0.0;
  if (d0 > 0.0 && d < d0) return dF = k * d / d0, 0.5 * k * d * d / d0;
  dF = k;
  return k * (d - 0.5 * d0);
}

/// Friction coefficient at slip rate v: mu = FD + (FS - FD) exp(-DC v) (CT-5).
inline double friction_coefficient(double fs, double fd, double dc, double v) {
  return fd + (fs - fd) * std::exp(-dc * v);
}

/// Elastic-slip Coulomb return map (CT-5): trial f* = f_old - kt slip (tangential parts), and
/// if |f*| > mu fn it is scaled back onto the cone. Returns true when sliding.
inline bool coulomb_return(const Vec3& f_old, const Vec3& slip, double kt, double mu, double fn,
                           Vec3& f, double& trial_norm) {
  f = f_old - kt * slip;
  trial_norm = f.norm();
  const double limit = mu * fn;
  if (trial_norm > limit) {
    f *= trial_norm > 0.0 ? limit / trial_norm : 0.0;
    return true;
  }
  return false;
}

}  // namespace seatfe::contact::detail
