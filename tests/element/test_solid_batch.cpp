// The one-point Neo-Hookean batch kernel (tet4, hex8 with hourglass control) (solid_batch.hpp,
// elements.md EL-13) against the scalar kernel it replaces in the explicit solver: the same forces
// element by element, for deformations near J = 1 (the series for J^-2/3), far from it (the cube
// root), and with an inverted element in a batch (its J reported, its neighbours unaffected).
#include <gtest/gtest.h>

#include <random>

#include "element/solid_batch.hpp"
#include "element/solid_kernel.hpp"
#include "seatfe/element/solid_block.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

struct Batched {
  Model m;
  element::SolidBlock b;
  std::vector<double> x;
};

/// A distorted 4 x 3 x 2 hex8 one-point block (24 elements, six batches), deformed by a
/// homogeneous isochoric stretch `s` with shear, scaled to the volume ratio `vol`, and a random
/// nodal perturbation of `noise` mm.
Batched make(double s, double vol, double noise, ElementType type = ElementType::Hex8) {
  BoxSpec spec;
  spec.type = type;
  spec.size = Vec3(40, 30, 20);
  spec.divisions = {4, 3, 2};
  BoxGrid g;
  Batched r{test::box_model(spec, NeoHookean::from_moduli(0.003, 0.15), 1e-9, 1, &g), {}, {}};
  r.b = element::SolidBlock::build(r.m.blocks[0], r.m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 F;
  F << s, 0.1, 0.0, 0.05, 1.0 / std::sqrt(s), 0.2, 0.0, -0.1, 1.0 / std::sqrt(s);
  F *= std::cbrt(vol / F.determinant());
  for (const Vec3& X : r.m.coords) {
    const Vec3 y = F * X + noise * Vec3(u(rng), u(rng), u(rng));
    r.x.insert(r.x.end(), {y.x(), y.y(), y.z()});
  }
  return r;
}

/// Largest |f_batch - f_scalar| over all elements, next to the largest |f|; inverted lanes are
/// compared by their J only.
template <int NPE>
void compare(const Batched& s, double& err, double& scale, int& inverted) {
  const auto& law = std::get<material::NeoHookeanLaw>(s.b.law);
  ASSERT_TRUE(element::detail::batch_applies(s.b, law));
  constexpr int W = element::detail::kBatch;
  ASSERT_EQ(s.b.size() % W, 0u);
  const element::detail::BlockLanes lanes = element::detail::make_lanes(s.b);
  err = scale = 0.0;
  inverted = 0;
  for (std::size_t e0 = 0; e0 < s.b.size(); e0 += W) {
    double fb[24][W], Jb[W];
    element::detail::nh_batch<NPE>(s.b, lanes, law, e0, s.x.data(), fb, Jb);
    for (int l = 0; l < W; ++l) {
      double f[24];
      const double J = element::detail::force_t<NPE, 1, material::NeoHookeanLaw>(
          s.b, law, e0 + l, s.m.coords.front().data(), s.x.data(), nullptr, nullptr, f, nullptr);
      EXPECT_NEAR(Jb[l], J, 1e-12 * std::abs(J));
      if (!(J > 0.0)) {
        ++inverted;
        EXPECT_FALSE(Jb[l] > 0.0);
        continue;
      }
      for (int k = 0; k < 3 * NPE; ++k) {
        err = std::max(err, std::abs(fb[k][l] - f[k]));
        scale = std::max(scale, std::abs(f[k]));
      }
    }
  }
}

/// Batch against scalar kernel, |J - 1| < 0.1 everywhere and then beyond it.
void expect_matches(ElementType type) {
  for (double vol : {1.02, 1.4}) {
    const Batched st = make(1.3, vol, 0.3, type);
    double err = 0.0, scale = 0.0;
    int inv = 0;
    if (type == ElementType::Tet4) {
      ASSERT_EQ(st.b.npe, 4);
      compare<4>(st, err, scale, inv);
    } else {
      compare<8>(st, err, scale, inv);
    }
    std::printf("%s, J about %.2f: max |f_batch - f_scalar| %.3g of %.3g N\n", to_string(type), vol,
                err, scale);
    EXPECT_EQ(inv, 0);
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(err, 1e-13 * scale);  // the same arithmetic up to the order of a few sums
  }
}

TEST(SolidBatch, MatchesTheScalarKernelNearAndFarFromJEqualOne) {
  expect_matches(ElementType::Hex8);
}

TEST(SolidBatch, AnInvertedElementIsReportedAndSparesItsBatch) {
  Batched st = make(1.1, 1.0, 0.0);
  // push one corner node of element 5 through the element: it inverts, its batch-mates not
  const int n = st.b.conn[5 * 8 + 6];
  const int m0 = st.b.conn[5 * 8 + 0];
  for (int k = 0; k < 3; ++k)
    st.x[3 * n + k] = st.x[3 * m0 + k] - 0.5 * (st.x[3 * n + k] - st.x[3 * m0 + k]);
  double err = 0.0, scale = 0.0;
  int inv = 0;
  compare<8>(st, err, scale, inv);
  EXPECT_GE(inv, 1);
  EXPECT_LE(err, 1e-13 * scale);
}

TEST(SolidBatch, Tet4MatchesTheScalarKernel) { expect_matches(ElementType::Tet4); }

}  // namespace
