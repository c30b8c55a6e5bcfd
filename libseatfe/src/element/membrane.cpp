#include "seatfe/element/membrane.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "seatfe/core/error.hpp"
#include "symmetric_store.hpp"

namespace seatfe::element {

using Mat32 = Eigen::Matrix<double, 3, 2>;

Membranes::Membranes(const Model& model) {
  for (const ShellElement& se : model.shells) {
    const Part* p = model.find_part(se.part_id);
    const Section* sec = p ? model.find_section(p->section_id) : nullptr;
    const Material* m = p ? model.find_material(p->material_id) : nullptr;
    if (!p || !sec || !m) throw InputError("", "shell " + std::to_string(se.id) + ": part missing");
    Tri base;
    base.id = se.id;
    base.part = se.part_id;
    base.thickness = sec->thickness;
    base.density = m->density;
    if (const auto* nh = std::get_if<NeoHookean>(&m->law)) {
      base.neo_hookean = true;  // incompressible through the thickness (EL-M2)
      base.mu = nh->mu();
    } else if (const auto* le = std::get_if<LinearElastic>(&m->law)) {
      base.neo_hookean = false;  // plane-stress Lame moduli (EL-M3)
      base.mu = le->E / (2.0 * (1.0 + le->nu));
      base.lambda = le->E * le->nu / (1.0 - le->nu * le->nu);
    } else {
      throw InputError("", "shell " + std::to_string(se.id) +
                               ": membranes take *MAT_ELASTIC or *MAT_HYPERELASTIC_RUBBER");
    }
    const int ntri = se.nn == 4 ? 2 : 1;
    for (int k = 0; k < ntri; ++k) {
      Tri t = base;
      t.n = k == 0 ? std::array<int, 3>{se.nodes[0], se.nodes[1], se.nodes[2]}
                   : std::array<int, 3>{se.nodes[0], se.nodes[2], se.nodes[3]};
      const Vec3 X1 = model.coords[t.n[0]], X2 = model.coords[t.n[1]], X3 = model.coords[t.n[2]];
      const Vec3 a = X2 - X1, b = X3 - X1, nrm = a.cross(b);
      t.area = 0.5 * nrm.norm();
      const double scale = std::max({a.squaredNorm(), b.squaredNorm(), (X3 - X2).squaredNorm()});
      if (!(t.area > 1e-10 * scale))
        throw InputError("", "shell " + std::to_string(se.id) + " (part " +
                                 std::to_string(se.part_id) + ") is degenerate (zero area)");
      // local reference axes in the triangle's plane: e1 along edge 1-2 (EL-M1)
      const Vec3 e1 = a.normalized(), e2 = nrm.normalized().cross(e1);
      const std::array<Eigen::Vector2d, 3> xi = {Eigen::Vector2d(0.0, 0.0),
                                                 Eigen::Vector2d(a.dot(e1), a.dot(e2)),
                                                 Eigen::Vector2d(b.dot(e1), b.dot(e2))};
      // linear shape functions: dN_a/dxi = (y_b - y_c, x_c - x_b) / (2 A), (a, b, c) cyclic
      for (int q = 0; q < 3; ++q) {
        const auto& pb = xi[(q + 1) % 3];
        const auto& pc = xi[(q + 2) % 3];
        t.G[q] = Eigen::Vector2d(pb.y() - pc.y(), pc.x() - pb.x()) / (2.0 * t.area);
      }
      tri_.push_back(t);
    }
  }
}

void Membranes::lump_mass(std::vector<double>& mass) const {
  for (const Tri& t : tri_)
    for (int a = 0; a < 3; ++a) mass[t.n[a]] += t.density * t.thickness * t.area / 3.0;  // EL-M6
}

Mat32 Membranes::deformation(const Tri& t, const double* x) {
  Mat32 F = Mat32::Zero();  // F = sum_a x_a G_a^T, 3 x 2 (EL-M1)
  for (int a = 0; a < 3; ++a) {
    const Vec3 xa(x[3 * t.n[a]], x[3 * t.n[a] + 1], x[3 * t.n[a] + 2]);
    F += xa * t.G[a].transpose();
  }
  return F;
}

void Membranes::material(const Tri& t, const Eigen::Matrix2d& C, Eigen::Matrix2d& S, double* W,
                         double (*D)[2][2][2]) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  if (t.neo_hookean) {
    // W = mu/2 (tr C + 1/det C - 3), S = mu (I - j C^-1), j = 1/det C = lambda_3^2 (EL-M2)
    const double j = 1.0 / C.determinant();
    const Eigen::Matrix2d Ci = C.inverse();
    S = t.mu * (I - j * Ci);
    if (W) *W = 0.5 * t.mu * (C.trace() + j - 3.0);
    if (D)  // C_IJKL = 2 mu j [Ci_IJ Ci_KL + (Ci_IK Ci_JL + Ci_IL Ci_JK) / 2] (EL-M5)
      for (int i = 0; i < 2; ++i)
        for (int jj = 0; jj < 2; ++jj)
          for (int k = 0; k < 2; ++k)
            for (int l = 0; l < 2; ++l)
              D[i][jj][k][l] =
                  2.0 * t.mu * j *
                  (Ci(i, jj) * Ci(k, l) + 0.5 * (Ci(i, k) * Ci(jj, l) + Ci(i, l) * Ci(jj, k)));
  } else {
    // E = (C - I)/2, S = lambda tr(E) I + 2 mu E, W = lambda/2 tr(E)^2 + mu E:E (EL-M3)
    const Eigen::Matrix2d E = 0.5 * (C - I);
    S = t.lambda * E.trace() * I + 2.0 * t.mu * E;
    if (W) *W = 0.5 * t.lambda * E.trace() * E.trace() + t.mu * (E.array() * E.array()).sum();
    if (D)
      for (int i = 0; i < 2; ++i)
        for (int jj = 0; jj < 2; ++jj)
          for (int k = 0; k < 2; ++k)
            for (int l = 0; l < 2; ++l)
              D[i][jj][k][l] =
                  t.lambda * I(i, jj) * I(k, l) + t.mu * (I(i, k) * I(jj, l) + I(i, l) * I(jj, k));
  }
}

bool Membranes::element_force(std::size_t k, const double* x, double fe[9], double* energy) const {
  const Tri& t = tri_[k];
  const Mat32 F = deformation(t, x);
  const Eigen::Matrix2d C = F.transpose() * F;
  if (!(C.determinant() > 1e-12)) return false;  // the triangle has collapsed
  Eigen::Matrix2d S;
  double W = 0.0;
  material(t, C, S, &W, nullptr);
  const double tA = t.thickness * t.area;
  for (int a = 0; a < 3; ++a) {  // f_a = t A0 F S G_a (EL-M4)
    const Vec3 fa = tA * F * (S * t.G[a]);
    for (int i = 0; i < 3; ++i) fe[3 * a + i] = fa[i];
  }
  if (energy) *energy = tA * W;
  return true;
}

void Membranes::element_tangent(std::size_t k, const double* x,
                                Eigen::Matrix<double, 9, 9>& K) const {
  const Tri& t = tri_[k];
  const Mat32 F = deformation(t, x);
  const Eigen::Matrix2d C = F.transpose() * F;
  Eigen::Matrix2d S;
  double D[2][2][2][2];
  material(t, C, S, nullptr, D);
  const double tA = t.thickness * t.area;
  // K_(a i)(b k) = t A0 [delta_ik G_a.S G_b + F_iI D_IJKL F_kK G_aJ G_bL] (EL-M5)
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double geo = t.G[a].dot(S * t.G[b]);
      for (int i = 0; i < 3; ++i)
        for (int kk = 0; kk < 3; ++kk) {
          double m = 0.0;
          for (int I = 0; I < 2; ++I)
            for (int J = 0; J < 2; ++J)
              for (int Kx = 0; Kx < 2; ++Kx)
                for (int L = 0; L < 2; ++L)
                  m += F(i, I) * D[I][J][Kx][L] * F(kk, Kx) * t.G[a][J] * t.G[b][L];
          K(3 * a + i, 3 * b + kk) = tA * ((i == kk ? geo : 0.0) + m);
        }
    }
}

bool Membranes::add_forces(const double* x, double* f, std::string& err) const {
  // the element forces in parallel, gathered in element order (deterministic)
  const auto n = static_cast<long>(tri_.size());
  fe_.resize(9 * tri_.size());
  long bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (long k = 0; k < n; ++k)
    if (!element_force(static_cast<std::size_t>(k), x, &fe_[9 * static_cast<std::size_t>(k)],
                       nullptr))
      bad = std::min(bad, k);
  if (bad < n) {
    std::ostringstream o;
    const Tri& t = tri_[static_cast<std::size_t>(bad)];
    o << "shell " << t.id << " (part " << t.part << ") collapsed (zero area)";
    err = o.str();
    return false;
  }
  for (std::size_t k = 0; k < tri_.size(); ++k)
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 3; ++i) f[3 * tri_[k].n[a] + i] += fe_[9 * k + 3 * a + i];
  return true;
}

double Membranes::energy(const double* x) const {
  double W = 0.0;
  for (std::size_t k = 0; k < tri_.size(); ++k) {
    double fe[9], w = 0.0;
    if (element_force(k, x, fe, &w)) W += w;
  }
  return W;
}

void Membranes::tangent(const double* x, std::vector<MembraneEntry>& out) const {
  Eigen::Matrix<double, 9, 9> K;
  for (std::size_t k = 0; k < tri_.size(); ++k) {
    element_tangent(k, x, K);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            out.push_back({3 * tri_[k].n[a] + i, 3 * tri_[k].n[b] + j, K(3 * a + i, 3 * b + j)});
  }
}

double Membranes::max_frequency_sq(const double* x) const {
  double w2 = 0.0;
  const auto n = static_cast<long>(tri_.size());
#pragma omp parallel for schedule(static) reduction(max : w2)
  for (long kk = 0; kk < n; ++kk) {
    const auto k = static_cast<std::size_t>(kk);
    Eigen::Matrix<double, 9, 9> K;
    element_tangent(k, x, K);
    const double m = tri_[k].density * tri_[k].thickness * tri_[k].area / 3.0;
    for (int r = 0; r < 9; ++r)  // Gershgorin: lambda_max(M^-1 K) <= max row sum / m (EL-M6)
      w2 = std::max(w2, K.row(r).cwiseAbs().sum() / m);
  }
  return w2;
}

void Membranes::cauchy(std::size_t k, const double* x, double s[6]) const {
  const Tri& t = tri_[k];
  const Mat32 F = deformation(t, x);
  const Eigen::Matrix2d C = F.transpose() * F;
  Eigen::Matrix2d S;
  material(t, C, S, nullptr, nullptr);
  // sigma = F S F^T / J, J = sqrt(det C) lambda_3: 1 for the incompressible Neo-Hookean;
  // St. Venant-Kirchhoff: lambda_3^2 = 1 + 2 E33, E33 = -nu/(1 - nu) tr E from sigma_33 = 0,
  // and nu/(1 - nu) = lambda_ps / (2 mu) (EL-M4)
  double J = 1.0;
  if (!t.neo_hookean) {
    const double E33 = -t.lambda / (2.0 * t.mu) * 0.5 * (C.trace() - 2.0);
    J = std::sqrt(C.determinant()) * std::sqrt(std::max(1e-12, 1.0 + 2.0 * E33));
  }
  const Mat3 sig = F * S * F.transpose() / J;
  detail::store_symmetric(sig, s);
}

}  // namespace seatfe::element
