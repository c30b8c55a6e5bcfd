// The cavity load: the enclosed volume of a box's surface (exact, and after an affine map), and
// its gradient and Hessian against central differences (cavity.md CV-1, CV-3, CV-4).
#include <gtest/gtest.h>

#include <random>

#include "seatfe/element/cavity_load.hpp"
#include "seatfe/mesh/exterior_faces.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

Model box_with_cavity(std::array<int, 3> div, ElementType type = ElementType::Hex8) {
  BoxSpec s;
  s.size = Vec3(4, 3, 2);
  s.divisions = div;
  s.type = type;
  Model m = test::box_model(s, NeoHookean{0.1, 0.45}, 1e-9);
  SegmentSet ss{1, "skin", {}};
  for (const auto& f : exterior_faces(m, {1})) ss.segments.push_back(f.nodes);
  m.segment_sets.push_back(ss);
  m.cavities.push_back({1, 1, 10.0});
  return m;
}

std::vector<double> coords(const Model& m) {
  std::vector<double> x;
  for (const auto& c : m.coords) x.insert(x.end(), {c.x(), c.y(), c.z()});
  return x;
}

TEST(CavityLoad, VolumeOfABoxAndOfItsAffineImage) {
  for (ElementType t : {ElementType::Hex8, ElementType::Tet4}) {
    const Model m = box_with_cavity({3, 2, 2}, t);
    element::CavityLoad c(m, m.cavities[0]);
    EXPECT_NEAR(c.reference_volume(), 24.0, 1e-12);
    Mat3 A = test::random_F(3, 0.3);
    std::vector<double> x = coords(m);
    for (std::size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3 y = A * m.coords[i] + Vec3(1, 2, 3);
      for (int k = 0; k < 3; ++k) x[3 * i + k] = y[k];
    }
    EXPECT_NEAR(c.volume(x.data()), A.determinant() * 24.0, 1e-11);  // linear map: exact
    EXPECT_NEAR(c.pressure(c.volume(x.data())), 10.0 * std::log(1.0 / A.determinant()), 1e-12);
  }
}

TEST(CavityLoad, GradientAndHessianMatchDifferences) {
  const Model m = box_with_cavity({2, 2, 1});
  element::CavityLoad c(m, m.cavities[0]);
  std::vector<double> x = coords(m);
  std::mt19937 r(5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (double& v : x) v += u(r);  // warped quadrilaterals
  std::vector<double> g(x.size()), gp(x.size()), gm(x.size());
  c.volume_gradient(x.data(), g);
  std::vector<element::CavityEntry> H;
  c.volume_hessian(x.data(), 1.0, H);
  Eigen::MatrixXd Hd = Eigen::MatrixXd::Zero(x.size(), x.size());
  for (const auto& e : H) Hd(e.row, e.col) += e.value;
  const double h = 1e-6;
  double worst_g = 0.0, worst_h = 0.0;
  for (std::size_t d = 0; d < x.size(); ++d) {
    std::vector<double> xp = x, xm = x;
    xp[d] += h;
    xm[d] -= h;
    worst_g =
        std::max(worst_g, std::abs((c.volume(xp.data()) - c.volume(xm.data())) / (2 * h) - g[d]));
    c.volume_gradient(xp.data(), gp);
    c.volume_gradient(xm.data(), gm);
    for (std::size_t k = 0; k < x.size(); ++k)
      worst_h = std::max(worst_h, std::abs((gp[k] - gm[k]) / (2 * h) - Hd(k, d)));
  }
  EXPECT_LT(worst_g, 1e-8);
  EXPECT_LT(worst_h, 1e-7);
  EXPECT_LT((Hd - Hd.transpose()).norm(), 1e-12);  // a closed surface: symmetric
}

}  // namespace
