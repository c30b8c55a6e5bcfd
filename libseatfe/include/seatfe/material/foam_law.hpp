#pragma once
// Low-density foam after LS-DYNA MAT_57: uncoupled principal nominal stresses from a curve,
// linear in tension, hysteretic unloading through an energy-based factor (HU, SHAPE).
// Theory: docs/theory/materials.md ("Low-density foam").
#include <algorithm>
#include <vector>

#include "seatfe/core/types.hpp"
#include "seatfe/mesh/model.hpp"

namespace seatfe::material {

class FoamLaw {
 public:
  /// `curve` is the loading curve (nominal compressive strain -> nominal compressive stress,
  /// both positive); its scale factors are applied (SFO is the stress scale).
  FoamLaw(const LowDensityFoam& p, const Curve& curve);

  /// Nominal stress for a principal stretch (negative in compression) on the loading path.
  double tau(double stretch) const;
  /// d tau / d stretch.
  double dtau(double stretch) const;
  /// Energy of the loading path per reference volume for one principal stretch.
  double w(double stretch) const;

  /// Loading-path (undamaged) strain energy W0(F) = sum_i w(lambda_i).
  double energy(const Mat3& F) const;
  /// P = D(W0, Wmax) P0(F). `wmax` is the history (largest W0 so far).
  Mat3 stress(const Mat3& F, double wmax) const;
  void tangent(const Mat3& F, double wmax, Mat9& A) const;
  /// Unloading factor D = 1 - (1 - HU) (1 - (W/Wmax)^SHAPE) for W < Wmax, else 1 (the
  /// loading path, most calls: inline).
  double unloading_factor(double W, double wmax) const {
    if (hu_ >= 1.0 || wmax <= 0.0 || W >= wmax) return 1.0;
    return unloading_below_max(W, wmax);
  }
  /// Stress at F and, in the same eigen-decomposition, the history after it: wmax becomes
  /// max(wmax, W0(F)). The explicit solver's call.
  Mat3 stress_update(const Mat3& F, double& wmax) const;
  /// New history after a converged state at F.
  double update_history(const Mat3& F, double wmax) const;

  /// Viscous (DAMP) first Piola-Kirchhoff stress for rate Fdot; explicit solver only.
  Mat3 viscous_stress(const Mat3& F, const Mat3& Fdot, double rho, double length) const;

  /// Largest principal tangent modulus at F, at least E (wave speed; no Poisson coupling, so
  /// it is also the stable-step modulus, explicit.md EX-2).
  double wave_modulus(const Mat3& F) const;
  /// The same from a principal frame of C = F^T F known to round-off (its first two columns
  /// N0, N1, six doubles): l_i^2 = N_i^T C N_i, N2 = N0 x N1 (the foam lanes' frame, EL-14).
  double wave_modulus(const Mat3& F, const double* frame) const;
  double stability_modulus(const Mat3& F) const { return wave_modulus(F); }
  double hourglass_modulus() const { return initial_slope_; }
  bool has_history() const { return hu_ < 1.0; }
  double damp() const { return damp_; }

  /// tau and w of one stretch with one curve-segment lookup (the explicit path's pair; inline,
  /// the foam lanes call it for every stretch).
  void tau_w(double stretch, double& t, double& w) const {
    if (stretch >= 1.0) {  // tension: tau = E eps capped at TC, W its integral (FM-2, FM-4)
      const double e = stretch - 1.0, ec = tc_ / E_;
      t = std::min(E_ * e, tc_);
      w = e <= ec ? 0.5 * E_ * e * e : 0.5 * tc_ * ec + tc_ * (e - ec);
    } else if (eps_.size() < 2) {
      t = w = 0.0;  // no curve: no compressive stress
    } else {
      compression(1.0 - stretch, t, w);  // one segment lookup for both
    }
  }

 private:
  double unloading_below_max(double W, double wmax) const;  // FM-5 for 0 <= W < Wmax
  /// Segment k of the curve with eps_k <= e < eps_k+1, the last one beyond: a count of the
  /// points at or below e, without branches (a curve has a few tens of points).
  std::size_t segment(double e) const {
    std::size_t k = 0;
    for (std::size_t i = 1; i + 1 < eps_.size(); ++i) k += eps_[i] <= e;
    return k;
  }
  /// tau and w on the curve at compressive nominal strain e, linear and extrapolated beyond the
  /// last point: tau = -sig(e) (FM-1) and w its integral (FM-4).
  void compression(double e, double& t, double& w) const {
    const std::size_t k = segment(e);
    const double s = slope_[k], de = e - eps_[k];
    t = -(sig_[k] + s * de);
    w = wcum_[k] + sig_[k] * de + 0.5 * s * de * de;
  }
  std::vector<double> eps_, sig_, wcum_;  // curve points incl. (0,0), cumulative energy
  std::vector<double> slope_;             // per segment k: (sig_k+1 - sig_k) / (eps_k+1 - eps_k)
  double E_, tc_, hu_, shape_, damp_;
  int ishape_ = 0;  // SHAPE when it is an integer in [1, 64], else 0
  double max_slope_, initial_slope_;
};

}  // namespace seatfe::material
