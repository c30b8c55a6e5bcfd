// Element tangents against central differences of the internal force, and the internal force
// against central differences of the element energy, for every element and material.
#include <gtest/gtest.h>

#include <random>

#include "seatfe/element/solid_block.hpp"
#include "support/block_model.hpp"
#include "support/foam_curve.hpp"

using namespace seatfe;

namespace {
struct Case {
  ElementType type;
  int elform;
  int law;  // 0 NH, 1 foam (loading branch), 2 linear elastic, 3 NH logarithmic (FEBio's)
};
std::string CaseName(const ::testing::TestParamInfo<Case>& i) {
  static const char* laws[] = {"neohookean", "foam", "elastic", "neohookean_log"};
  return std::string(to_string(i.param.type)) + "_elform" + std::to_string(i.param.elform) + "_" +
         laws[i.param.law];
}
}  // namespace

class SolidTangent : public ::testing::TestWithParam<Case> {};

TEST_P(SolidTangent, MatchesFiniteDifferences) {
  const Case c = GetParam();
  BoxSpec s;
  s.size = Vec3(12.7, 12.7, 12.5);
  s.type = c.type;
  decltype(Material::law) law = NeoHookean::from_moduli(0.003, 0.1);
  if (c.law == 1) {
    LowDensityFoam f;
    f.E = 0.05;
    f.curve_id = 10;
    law = f;
  } else if (c.law == 2) {
    law = LinearElastic{1.0, 0.3};
  } else if (c.law == 3) {
    law = NeoHookean::from_moduli(0.003, 0.1, NeoHookean::Form::Logarithmic);
  }
  Model m = test::box_model(s, law, 1e-9, c.elform);
  m.curves.push_back(test::physics_foam_curve());
  const element::SolidBlock b = element::SolidBlock::build(m.blocks[0], m);
  std::mt19937 r(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<double> X(3 * m.num_nodes()), x(3 * m.num_nodes());
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    for (int k = 0; k < 3; ++k) {
      X[3 * i + k] = m.coords[i][k];
      x[3 * i + k] = X[3 * i + k] + u(r) - (k == 2 ? 0.15 * X[3 * i + k] : 0.0);  // compressed
    }
  std::vector<double> h(b.size() * b.ngp, 0.0);
  const int n3 = 3 * b.npe;
  for (std::size_t e = 0; e < b.size(); ++e) {
    Eigen::MatrixXd K, Kfd(n3, n3);
    element::element_tangent(b, e, X.data(), x.data(), h.data(), K);
    std::vector<double> f0(n3), fp(n3), fm(n3);
    element::element_force(b, e, X.data(), x.data(), h.data(), f0.data());
    const double hstep = 1e-6;
    for (int col = 0; col < n3; ++col) {
      const int node = b.conn[e * b.npe + col / 3];
      const std::size_t d = 3 * static_cast<std::size_t>(node) + col % 3;
      const double x0 = x[d];
      x[d] = x0 + hstep;
      element::element_force(b, e, X.data(), x.data(), h.data(), fp.data());
      const double Wp = element::element_energy(b, e, X.data(), x.data(), h.data());
      x[d] = x0 - hstep;
      element::element_force(b, e, X.data(), x.data(), h.data(), fm.data());
      const double Wm = element::element_energy(b, e, X.data(), x.data(), h.data());
      x[d] = x0;
      for (int row = 0; row < n3; ++row) Kfd(row, col) = (fp[row] - fm[row]) / (2 * hstep);
      double fnorm = 0.0;
      for (double v : f0) fnorm = std::max(fnorm, std::abs(v));
      EXPECT_NEAR((Wp - Wm) / (2 * hstep), f0[col], 1e-5 * fnorm) << "f = dW/dx";
    }
    EXPECT_LT((K - Kfd).norm(), 1e-5 * K.norm()) << "element " << e;
    EXPECT_LT((K - K.transpose()).norm(), 1e-10 * K.norm()) << "hyperelastic: symmetric";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Elements, SolidTangent,
    ::testing::Values(Case{ElementType::Hex8, 1, 0}, Case{ElementType::Hex8, 2, 0},
                      Case{ElementType::Tet4, 10, 0}, Case{ElementType::Hex8, 1, 1},
                      Case{ElementType::Hex8, 2, 1}, Case{ElementType::Tet4, 10, 1},
                      Case{ElementType::Hex8, 1, 2}, Case{ElementType::Tet4, 10, 2},
                      Case{ElementType::Hex8, 2, 3}, Case{ElementType::Tet4, 10, 3}),
    CaseName);
