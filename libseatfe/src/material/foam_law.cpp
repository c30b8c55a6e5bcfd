#include "seatfe/material/foam_law.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace seatfe::material {

FoamLaw::FoamLaw(const LowDensityFoam& p, const Curve& c)
    : E_(p.E), tc_(p.tc), hu_(p.hu), shape_(p.shape), damp_(p.damp) {
  // an integral SHAPE (the usual 1 to 16) takes the power by repeated squaring
  ishape_ = shape_ >= 1.0 && shape_ <= 64.0 && shape_ == std::floor(shape_)
                ? static_cast<int>(shape_)
                : 0;
  // Loading curve points (sfa (a + offa), sfo (o + offo)), starting at (0, 0).
  if (c.a.empty() || c.sfa * (c.a.front() + c.offa) > 0.0) {
    eps_.push_back(0.0);
    sig_.push_back(0.0);
  }
  for (std::size_t k = 0; k < c.a.size(); ++k) {
    eps_.push_back(c.sfa * (c.a[k] + c.offa));
    sig_.push_back(c.sfo * (c.o[k] + c.offo));
  }
  // Cumulative energy, trapezoid rule, exact on a piecewise linear curve (materials.md, FM-4).
  wcum_.assign(eps_.size(), 0.0);
  max_slope_ = E_;
  initial_slope_ = E_;
  for (std::size_t k = 1; k < eps_.size(); ++k) {
    const double de = eps_[k] - eps_[k - 1];
    wcum_[k] = wcum_[k - 1] + 0.5 * (sig_[k] + sig_[k - 1]) * de;
    const double s = de > 0 ? (sig_[k] - sig_[k - 1]) / de : 0.0;
    slope_.push_back(s);  // segment k - 1
    max_slope_ = std::max(max_slope_, s);
    if (k == 1) initial_slope_ = std::max(s, 1e-12);
  }
}

namespace {
// r^n for a small integer n by repeated squaring; std::pow otherwise (FM-5's SHAPE power).
double power(double r, double n, int in) {
  if (in <= 0) return std::pow(r, n);
  double p = 1.0, b = r;
  for (int e = in; e > 0; e >>= 1) {
    if (e & 1) p *= b;
    b *= b;
  }
  return p;
}
}  // namespace

double FoamLaw::tau(double l) const {  // FM-1, FM-2 (tau_w, the header)
  double t, wl;
  tau_w(l, t, wl);
  return t;
}

double FoamLaw::dtau(double l) const {
  if (l >= 1.0) return E_ * (l - 1.0) < tc_ ? E_ : 0.0;
  if (eps_.size() < 2) return 0.0;
  return slope_[segment(1.0 - l)];  // d(-sig(1-l))/dl = sig'
}

double FoamLaw::w(double l) const {  // FM-4 (tau_w, the header)
  double t, wl;
  tau_w(l, t, wl);
  return wl;
}

namespace {
struct Principal {
  Eigen::Vector3d l;  // principal stretches
  Mat3 N;             // reference directions (columns)
};
Principal principal(const Mat3& F) {
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(F.transpose() * F);  // C = F^T F = sum l_i^2 N_i N_i^T
  Principal p;
  p.l = es.eigenvalues().cwiseMax(1e-300).cwiseSqrt();
  p.N = es.eigenvectors();
  return p;
}
}  // namespace

double FoamLaw::energy(const Mat3& F) const {
  const Principal p = principal(F);
  return w(p.l[0]) + w(p.l[1]) + w(p.l[2]);  // W0 = sum_i w(l_i) (FM-4)
}

double FoamLaw::unloading_below_max(double W, double wmax) const {
  // D = 1 - (1 - HU)(1 - (W / Wmax)^SHAPE) on unloading (OpenRadioss LAW90; materials.md FM-5)
  return 1.0 - (1.0 - hu_) * (1.0 - power(W / wmax, shape_, ishape_));
}

Mat3 FoamLaw::stress(const Mat3& F, double wmax) const {
  double h = wmax;
  return stress_update(F, h);
}

Mat3 FoamLaw::stress_update(const Mat3& F, double& wmax) const {
  const Principal p = principal(F);
  double t[3], wl[3];
  for (int i = 0; i < 3; ++i) tau_w(p.l[i], t[i], wl[i]);
  // P0 = sum_i tau(l_i) n_i N_i^T = F sum_i tau_i / l_i N_i N_i^T (FM-3)
  Mat3 S = Mat3::Zero();
  for (int i = 0; i < 3; ++i) S += (t[i] / p.l[i]) * p.N.col(i) * p.N.col(i).transpose();
  double D = 1.0;
  if (hu_ < 1.0) {
    const double W = wl[0] + wl[1] + wl[2];
    D = unloading_factor(W, wmax);  // (FM-5)
    wmax = std::max(wmax, W);
  }
  return D * (F * S);
}

void FoamLaw::tangent(const Mat3& F, double wmax, Mat9& A) const {
  const Principal p = principal(F);
  Mat3 n;
  for (int i = 0; i < 3; ++i) n.col(i) = F * p.N.col(i) / p.l[i];
  double t[3], dt[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = tau(p.l[i]);
    dt[i] = dtau(p.l[i]);
  }
  auto vec = [](const Mat3& M) { return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(M.data()); };
  A.setZero();
  Mat3 P0 = Mat3::Zero();
  // Principal-stretch tangent (Simo & Taylor 1991; materials.md FM-6)
  for (int i = 0; i < 3; ++i) {
    const Mat3 Mii = n.col(i) * p.N.col(i).transpose();
    P0 += t[i] * Mii;
    A += dt[i] * vec(Mii) * vec(Mii).transpose();
    for (int j = 0; j < 3; ++j) {
      if (j == i) continue;
      const double li = p.l[i], lj = p.l[j];
      double alpha, beta;
      if (std::abs(li - lj) < 1e-6 * (li + lj)) {  // equal stretches: limits (FM-7)
        const double l = 0.5 * (li + lj), d2 = 0.5 * (dt[i] + dt[j]), d1 = 0.5 * (t[i] + t[j]);
        alpha = (d2 * l + d1) / (2.0 * l);
        beta = (d2 * l - d1) / (2.0 * l);
      } else {
        const double den = li * li - lj * lj;
        alpha = (t[i] * li - t[j] * lj) / den;
        beta = (t[i] * lj - t[j] * li) / den;
      }
      const Mat3 Mij = n.col(i) * p.N.col(j).transpose();
      const Mat3 Mji = n.col(j) * p.N.col(i).transpose();
      A += vec(Mij) * (alpha * vec(Mij) + beta * vec(Mji)).transpose();
    }
  }
  if (hu_ < 1.0) {
    // P = D(W0) P0: A = D A0 + D'(W0) P0 (x) P0, since dW0/dF = P0 (FM-8)
    const double W = w(p.l[0]) + w(p.l[1]) + w(p.l[2]);
    const double D = unloading_factor(W, wmax);
    double dD = 0.0;
    if (W < wmax && wmax > 0.0) dD = (1.0 - hu_) * shape_ * std::pow(W / wmax, shape_ - 1.0) / wmax;
    A = D * A + dD * vec(P0) * vec(P0).transpose();
  }
}

double FoamLaw::update_history(const Mat3& F, double wmax) const {
  return hu_ < 1.0 ? std::max(wmax, energy(F)) : 0.0;
}

Mat3 FoamLaw::viscous_stress(const Mat3& F, const Mat3& Fdot, double rho, double length) const {
  if (damp_ <= 0.0) return Mat3::Zero();
  // sigma_v = DAMP rho c h d, d = sym(Fdot F^-1); P_v = J sigma_v F^-T (materials.md FM-9)
  const Mat3 Finv = F.inverse();
  const Mat3 L = Fdot * Finv;
  const Mat3 d = 0.5 * (L + L.transpose());
  const double c = std::sqrt(wave_modulus(F) / rho);
  return F.determinant() * damp_ * rho * c * length * d * Finv.transpose();
}

double FoamLaw::wave_modulus(const Mat3& F) const {
  const Principal p = principal(F);
  double m = E_;
  for (int i = 0; i < 3; ++i) m = std::max(m, dtau(p.l[i]));
  return m;
}

double FoamLaw::wave_modulus(const Mat3& F, const double* frame) const {
  const Vec3 n0(frame[0], frame[1], frame[2]), n1(frame[3], frame[4], frame[5]);
  const Vec3 n[3] = {n0, n1, n0.cross(n1)};
  double m = E_;
  for (const Vec3& v : n) {  // Rayleigh quotient: the eigenvalue for an eigenvector (EL-14)
    const double l = (F * v).norm();
    m = std::max(m, dtau(l));
  }
  return m;
}

}  // namespace seatfe::material
