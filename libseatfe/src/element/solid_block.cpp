#include "seatfe/element/solid_block.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "hex8_nodes.hpp"
#include "seatfe/core/error.hpp"
#include "solid_kernel.hpp"
#include "symmetric_store.hpp"

namespace seatfe::element {

using detail::kHexNodes;

namespace {
// Tet4 dN/dxi for N = (1 - xi - eta - zeta, xi, eta, zeta).
constexpr double kTetDN[4][3] = {{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

std::string elem_name(Id eid, Id pid) {
  std::ostringstream s;
  s << "element " << eid << " (part " << pid << ")";
  return s.str();
}
}  // namespace

namespace {

using Xnodes = Eigen::Matrix<double, 8, 3>;

/// B = dN/dX at one point from the shape functions' derivatives dN/dxi (EL-4), and det J
void reference_gradients(const Xnodes& Xe, const double (*dN)[3], int npe, double* Bout,
                         double& detJ) {
  Mat3 J = Mat3::Zero();  // J_ij = dX_i / dxi_j
  for (int a = 0; a < npe; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J(i, j) += Xe(a, i) * dN[a][j];
  detJ = J.determinant();
  const Mat3 Jinv = J.inverse();
  for (int a = 0; a < npe; ++a)
    for (int j = 0; j < 3; ++j)  // dN/dX_j = sum_k dN/dxi_k (J^-1)_kj (EL-4)
      Bout[3 * a + j] = dN[a][0] * Jinv(0, j) + dN[a][1] * Jinv(1, j) + dN[a][2] * Jinv(2, j);
}

/// "element E (part P) is inverted ..." for a non-positive reference Jacobian
[[noreturn]] void inverted_in_input(Id element, Id part, double detJ) {
  std::ostringstream s;
  s << elem_name(element, part) << " is inverted or degenerate in the input (reference Jacobian "
    << detJ << "); check its node order";
  throw InputError("", s.str());
}

}  // namespace

/// the part's section, formulation, density and material law
void SolidBlock::set_part(const ElementBlock& eb, const Model& model) {
  const Part* part = model.find_part(eb.part_id);
  if (!part)
    throw InputError("", "element block refers to missing part " + std::to_string(eb.part_id));
  const Section* sec = model.find_section(part->section_id);
  const Material* mat = model.find_material(part->material_id);
  if (!sec || !mat)
    throw InputError("", "part " + std::to_string(part->id) + ": missing section or material");
  formulation = sec->formulation();
  if (eb.type == ElementType::Tet4 && formulation != SolidFormulation::NodalPressure)
    formulation = SolidFormulation::Reduced;
  if (eb.type == ElementType::Hex8 && formulation == SolidFormulation::NodalPressure)
    throw InputError("", "part " + std::to_string(part->id) +
                             ": ELFORM 13 (nodal-pressure tetrahedron) needs tet4 elements");
  density = mat->density;
  if (const auto* rm = std::get_if<RigidMaterial>(&mat->law)) {
    rigid = true;  // kept for output (zero strain); elastic constants for completeness only
    law = material::LinearElasticLaw(LinearElastic{rm->E, rm->nu});
  } else {
    law = material::make_law(*mat, model);
  }
}

/// G0 = sum_g w_g sum_a B_a B_a^T / V, for the stable-step bound (explicit.md, EX-2)
void SolidBlock::store_G0(std::size_t el) {
  Mat3 G = Mat3::Zero();
  for (int g = 0; g < ngp; ++g) {
    const double* Bg = &B[(el * ngp + g) * npe * 3];
    for (int a = 0; a < npe; ++a) {
      const Vec3 ba(Bg[3 * a], Bg[3 * a + 1], Bg[3 * a + 2]);
      G += wJ[el * ngp + g] * ba * ba.transpose();
    }
  }
  G /= volume[el];
  detail::store_symmetric(G, &G0[el * 6]);
}

/// a hexahedron's reference gradients: at its 2x2x2 Gauss points, or (reduced) their
/// volume mean; 2x2x2 Gauss is exact for the volume and for the mean gradient of a trilinear
/// hex; its volume returned, false with det J where one is not positive
bool SolidBlock::hex_reference(std::size_t e, const Xnodes& Xe, bool reduced, double& detJ) {
  const double gp = 1.0 / std::sqrt(3.0);
  double vol = 0.0;
  double Bbar[24] = {};
  for (int g = 0; g < 8; ++g) {
    double dN[8][3];
    hex8_dshape(kHexNodes[g][0] * gp, kHexNodes[g][1] * gp, kHexNodes[g][2] * gp, dN);
    double Btmp[24];
    double* Bg = reduced ? Btmp : &B[(e * 8 + g) * 24];
    reference_gradients(Xe, dN, 8, Bg, detJ);
    if (!(detJ > 0.0)) return false;
    vol += detJ;
    if (!reduced) wJ[e * 8 + g] = detJ;
    for (int k = 0; k < 24; ++k) Bbar[k] += detJ * Bg[k];
  }
  volume[e] = vol;
  if (reduced) {
    // uniform gradient B_bar = (1/V) int grad N dV, Flanagan & Belytschko 1981 (EL-6)
    double* Bc = &B[e * 24];
    for (int k = 0; k < 24; ++k) Bc[k] = Bbar[k] / vol;
    wJ[e] = vol;
  }
  return true;
}

/// a reduced hexahedron's hourglass base vectors and stiffness (Flanagan & Belytschko 1981)
void SolidBlock::hourglass_base(std::size_t e, const Xnodes& Xe, double qm, double hgmod) {
  const double* Bc = &B[e * 24];
  const double V0 = volume[e];
  // gamma_a^m = (h_a^m - (sum_b h_b^m X_bj) B_aj) / 8, Flanagan & Belytschko 1981 (EL-7)
  double bb = 0.0;
  for (int a = 0; a < 8; ++a)
    for (int j = 0; j < 3; ++j) bb += Bc[3 * a + j] * Bc[3 * a + j];
  for (int m = 0; m < 4; ++m) {
    const double* hm = detail::kHourglassBase[m];
    double hx[3] = {0, 0, 0};
    for (int a = 0; a < 8; ++a)
      for (int j = 0; j < 3; ++j) hx[j] += hm[a] * Xe(a, j);
    for (int j = 0; j < 3; ++j) hX[e * 12 + m * 3 + j] = hx[j];
    for (int a = 0; a < 8; ++a)
      gamma[e * 32 + a * 4 + m] =
          0.125 * (hm[a] - (hx[0] * Bc[3 * a] + hx[1] * Bc[3 * a + 1] + hx[2] * Bc[3 * a + 2]));
  }
  // k = QM M V0 (B:B) / 3 with gamma carrying the 1/8 (EL-8)
  khg[e] = qm * hgmod * V0 * bb / 3.0 * 8.0;
  for (int m = 0; m < 4; ++m)
    for (int i = 0; i < 3; ++i) {
      double q = 0.0;
      for (int a = 0; a < 8; ++a) q += gamma[e * 32 + a * 4 + m] * Xe(a, i);
      gammaX[e * 12 + m * 3 + i] = q;  // zero up to round-off (EL-7)
    }
}

SolidBlock SolidBlock::build(const ElementBlock& eb, const Model& model) {
  SolidBlock b;
  b.type = eb.type;
  b.part_id = eb.part_id;
  b.ids = eb.element_ids;
  b.conn = eb.connectivity;
  b.npe = nodes_per_element(eb.type);
  b.set_part(eb, model);
  const bool hex = eb.type == ElementType::Hex8;
  const bool reduced = hex && b.formulation == SolidFormulation::Reduced;
  b.ngp = hex && !reduced ? 8 : 1;
  const std::size_t ne = eb.size();
  b.B.resize(ne * b.ngp * b.npe * 3);
  b.wJ.resize(ne * b.ngp);
  b.volume.resize(ne);
  if (reduced) {
    b.gamma.resize(ne * 32);
    b.khg.resize(ne);
    b.gammaX.resize(ne * 12);
    b.hX.resize(ne * 12);
  }
  b.G0.resize(ne * 6);
  const double hgmod = std::visit([](const auto& l) { return l.hourglass_modulus(); }, b.law);
  // QM of the part's *HOURGLASS, else the section's (elements.md, EL-8)
  const Part* part = model.find_part(eb.part_id);
  const Hourglass* hg = part->hourglass_id ? model.find_hourglass(part->hourglass_id) : nullptr;
  const double qm = hg ? hg->qm : model.find_section(part->section_id)->hourglass_coefficient;
  for (std::size_t e = 0; e < ne; ++e) {
    Xnodes Xe;
    for (int a = 0; a < b.npe; ++a) Xe.row(a) = model.coords[b.conn[e * b.npe + a]].transpose();
    double detJ = 0.0;
    if (!hex) {
      reference_gradients(Xe, kTetDN, 4, &b.B[e * 12], detJ);
      if (!(detJ > 0.0)) inverted_in_input(eb.element_ids[e], eb.part_id, detJ);
      b.wJ[e] = detJ / 6.0;
      b.volume[e] = detJ / 6.0;
    } else {
      if (!b.hex_reference(e, Xe, reduced, detJ))
        inverted_in_input(eb.element_ids[e], eb.part_id, detJ);
      if (reduced) b.hourglass_base(e, Xe, qm, hgmod);
    }
    b.store_G0(e);
  }
  return b;
}

double element_force(const SolidBlock& b, std::size_t e, const double* X, const double* x,
                     const double* h, double* fe) {
  return std::visit(
      [&](const auto& law) { return detail::force(b, law, e, X, x, nullptr, h, fe, nullptr); },
      b.law);
}

namespace {

// K_(ai)(bk) = sum_g wJ_g sum_JL B_aJ A_iJkL B_bL (elements.md, EL-9) on the lower block
// triangle b <= a, each 3 x 3 block (i, k) kept contiguous so that the compiler's vector lanes
// run along it: the moduli as blocks A_JL(i, k) = A(i + 3J, k + 3L), then per node a
// C_aL = wJ sum_J B_aJ A_JL, then block (a, b) += sum_L C_aL B_bL. A is major-symmetric
// (A_iJkL = A_kLiJ, a hyperelastic law's second derivative), so is K: the upper blocks are
// mirrored. The AVX2/FMA clone is chosen at load time where the processor has them.
template <int NPE, class Law>
__attribute__((target_clones("avx2,fma", "default"))) void tangent_blocks(
    const SolidBlock& b, std::size_t e, const double* xe, const double* h, const Law& law,
    double (&Kb)[NPE * (NPE + 1) / 2][9]) {
  for (auto& blk : Kb)
    for (double& v : blk) v = 0.0;
  if constexpr (std::is_same_v<Law, material::NeoHookeanLaw>) {
    // the Neo-Hookean terms contracted with the gradients (EL-9a): with g_a = F B_a and
    // h_a = H B_a, block (a, c) += w [c (B_a . B_c) I + (s_g g_a + s_h h_a) h_c^T
    // + s_g h_a g_c^T + gamma h_c h_a^T]
    for (int g = 0; g < b.ngp; ++g) {
      const double* Bg = detail::grad(b, e, g);
      const Mat3 F = detail::def_grad(Bg, xe, NPE);
      const auto t = law.tangent_terms(F);
      const double w = b.wJ[e * b.ngp + g];
      double gv[NPE][3], hv[NPE][3], pw[NPE][3], qw[NPE][3], rw[NPE][3];
      for (int a = 0; a < NPE; ++a)
        for (int i = 0; i < 3; ++i) {
          const double* B = Bg + 3 * a;
          gv[a][i] = F(i, 0) * B[0] + F(i, 1) * B[1] + F(i, 2) * B[2];
          hv[a][i] = t.H(i, 0) * B[0] + t.H(i, 1) * B[1] + t.H(i, 2) * B[2];
        }
      for (int a = 0; a < NPE; ++a)
        for (int i = 0; i < 3; ++i) {
          pw[a][i] = w * (t.s_g * gv[a][i] + t.s_h * hv[a][i]);
          qw[a][i] = w * t.s_g * hv[a][i];
          rw[a][i] = w * t.gamma * hv[a][i];
        }
      int p = 0;
      for (int a = 0; a < NPE; ++a)
        for (int c = 0; c <= a; ++c, ++p) {
          const double* Ba = Bg + 3 * a;
          const double* Bc = Bg + 3 * c;
          const double d = w * t.c * (Ba[0] * Bc[0] + Ba[1] * Bc[1] + Ba[2] * Bc[2]);
          for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k)
              Kb[p][3 * i + k] += pw[a][i] * hv[c][k] + qw[a][i] * gv[c][k] + hv[c][i] * rw[a][k] +
                                  (i == k ? d : 0.0);
        }
    }
    return;
  }
  Mat9 A;
  for (int g = 0; g < b.ngp; ++g) {
    const double* Bg = detail::grad(b, e, g);
    const Mat3 F = detail::def_grad(Bg, xe, NPE);
    material::dpk1(law, F, h ? h[e * b.ngp + g] : 0.0, A);
    const double w = b.wJ[e * b.ngp + g];
    double Ab[3][3][9];  // Ab[J][L][3 i + k]
    for (int J = 0; J < 3; ++J)
      for (int L = 0; L < 3; ++L)
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) Ab[J][L][3 * i + k] = A(i + 3 * J, k + 3 * L);
    double C[NPE][3][9];
    for (int a = 0; a < NPE; ++a) {
      const double b0 = w * Bg[3 * a], b1 = w * Bg[3 * a + 1], b2 = w * Bg[3 * a + 2];
      for (int L = 0; L < 3; ++L)
        for (int q = 0; q < 9; ++q)
          C[a][L][q] = b0 * Ab[0][L][q] + b1 * Ab[1][L][q] + b2 * Ab[2][L][q];
    }
    int p = 0;
    for (int a = 0; a < NPE; ++a)
      for (int c = 0; c <= a; ++c, ++p) {
        const double g0 = Bg[3 * c], g1 = Bg[3 * c + 1], g2 = Bg[3 * c + 2];
        for (int q = 0; q < 9; ++q) Kb[p][q] += C[a][0][q] * g0 + C[a][1][q] * g1 + C[a][2][q] * g2;
      }
  }
}

template <int NPE, class Law>
void element_tangent_t(const SolidBlock& b, std::size_t e, const double* xe, const double* h,
                       const Law& law, Eigen::MatrixXd& Ke) {
  double Kb[NPE * (NPE + 1) / 2][9];
  tangent_blocks<NPE>(b, e, xe, h, law, Kb);
  int p = 0;
  for (int a = 0; a < NPE; ++a)
    for (int c = 0; c <= a; ++c, ++p)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          Ke(3 * a + i, 3 * c + k) = Kb[p][3 * i + k];
          Ke(3 * c + k, 3 * a + i) = Kb[p][3 * i + k];
        }
}

}  // namespace

void element_tangent(const SolidBlock& b, std::size_t e, const double* X, const double* x,
                     const double* h, Eigen::MatrixXd& Ke) {
  (void)X;
  const int n3 = 3 * b.npe;
  Ke.resize(n3, n3);
  double xe[24];
  detail::gather(b, e, x, xe);
  std::visit(
      [&](const auto& law) {
        if (b.npe == 8)
          element_tangent_t<8>(b, e, xe, h, law, Ke);
        else
          element_tangent_t<4>(b, e, xe, h, law, Ke);
      },
      b.law);
  if (b.has_hourglass()) {
    const double* gm = &b.gamma[e * 32];
    for (int a = 0; a < 8; ++a)
      for (int c = 0; c < 8; ++c) {
        double s = 0.0;
        for (int m = 0; m < 4; ++m) s += gm[a * 4 + m] * gm[c * 4 + m];
        for (int i = 0; i < 3; ++i) Ke(3 * a + i, 3 * c + i) += b.khg[e] * s;  // (EL-10)
      }
  }
}

double element_energy(const SolidBlock& b, std::size_t e, const double* X, const double* x,
                      const double* h) {
  double xe[24];
  detail::gather(b, e, x, xe);
  double W = 0.0;
  std::visit(
      [&](const auto& law) {
        for (int g = 0; g < b.ngp; ++g) {
          const Mat3 F = detail::def_grad(detail::grad(b, e, g), xe, b.npe);
          W += b.wJ[e * b.ngp + g] * material::strain_energy(law, F);
        }
      },
      b.law);
  (void)h;
  if (b.has_hourglass()) {
    const int* c = &b.conn[e * 8];
    const double* gm = &b.gamma[e * 32];
    for (int m = 0; m < 4; ++m) {
      double q[3] = {0, 0, 0};
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i) q[i] += gm[a * 4 + m] * (xe[3 * a + i] - X[3 * c[a] + i]);
      W += 0.5 * b.khg[e] * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);  // (EL-11)
    }
  }
  return W;
}

Mat3 deformation_gradient(const SolidBlock& b, std::size_t e, int g, const double* x) {
  double xe[24];
  detail::gather(b, e, x, xe);
  return detail::def_grad(detail::grad(b, e, g), xe, b.npe);
}

void element_cauchy(const SolidBlock& b, std::size_t e, const double* x, const double* h,
                    double s[6]) {
  double xe[24];
  detail::gather(b, e, x, xe);
  Mat3 sig = Mat3::Zero();
  double wsum = 0.0;
  std::visit(
      [&](const auto& law) {
        for (int g = 0; g < b.ngp; ++g) {
          const Mat3 F = detail::def_grad(detail::grad(b, e, g), xe, b.npe);
          const double J = F.determinant();
          const Mat3 P = material::pk1(law, F, h ? h[e * b.ngp + g] : 0.0);
          const double w = b.wJ[e * b.ngp + g];
          sig += w * (P * F.transpose() / J);  // sigma = P F^T / J (materials.md, MT-1)
          wsum += w;
        }
      },
      b.law);
  sig /= wsum;
  detail::store_symmetric(sig, s);
}

double max_frequency_sq(const SolidBlock& b, std::size_t e, const double* x, const double* frame) {
  double xe[24];
  detail::gather(b, e, x, xe);
  // the element's mean deformation gradient stands for all its points here
  Mat3 F = Mat3::Zero();
  for (int g = 0; g < b.ngp; ++g)
    F += b.wJ[e * b.ngp + g] * detail::def_grad(detail::grad(b, e, g), xe, b.npe);
  F /= b.volume[e];
  double M = 0.0;
  std::visit(
      [&](const auto& law) {
        if constexpr (std::is_same_v<std::decay_t<decltype(law)>, material::FoamLaw>)
          M = frame ? law.wave_modulus(F, frame) : law.stability_modulus(F);
        else
          M = law.stability_modulus(F);
      },
      b.law);
  const double* o = &b.G0[e * 6];
  Mat3 G0;
  G0 << o[0], o[3], o[5], o[3], o[1], o[4], o[5], o[4], o[2];
  const Mat3 Finv = F.inverse();
  const Mat3 G = Finv.transpose() * G0 * Finv;  // current sum b_a b_a^T with b_a = B_a F^-1
  // Gershgorin bound on lambda_max (>= the largest eigenvalue, exact for diagonal G)
  double lmax = 0.0;
  for (int r = 0; r < 3; ++r)
    lmax = std::max(lmax, std::abs(G(r, 0)) + std::abs(G(r, 1)) + std::abs(G(r, 2)));
  // omega^2 <= npe c_max lambda_max(sum_g w_g sum_a b_a b_a^T) / (rho V) (explicit.md, EX-2)
  double w2 = b.npe * M * lmax / b.density;
  const double ms = b.mass_scale.empty() ? 1.0 : b.mass_scale[e];  // scaled mass (EX-12)
  if (b.has_hourglass()) {
    const double* gm = &b.gamma[e * 32];
    double gmax = 0.0;
    for (int m = 0; m < 4; ++m) {
      double s = 0.0;
      for (int a = 0; a < 8; ++a) s += gm[a * 4 + m] * gm[a * 4 + m];
      gmax = std::max(gmax, s);
    }
    w2 += b.khg[e] * gmax * 8.0 / (b.density * b.volume[e]);  // hourglass modes (EX-2)
  }
  w2 /= ms;
  return w2;
}

}  // namespace seatfe::element
