// The one-point foam batch kernel (tet4, hex8 with hourglass control) (foam_batch.hpp,
// elements.md EL-14) against the scalar kernel it replaces in the explicit solver, whose
// principal stretches come from Eigen's closed-form eigen-decomposition: the same forces and
// history element by element, from a cold start (identity frames) and warm-started from the
// frames of a nearby state, on the loading and unloading branches, at repeated principal
// stretches (hydrostatic compression, rest), with a corrupt frame, and with an inverted element.
#include <gtest/gtest.h>

#include <random>

#include "element/foam_batch.hpp"
#include "element/solid_kernel.hpp"
#include "seatfe/element/solid_block.hpp"
#include "support/block_model.hpp"
#include "support/foam_curve.hpp"

using namespace seatfe;

namespace {

struct FoamBlock {
  Model m;
  element::SolidBlock b;
  std::vector<double> frames;
  element::detail::BlockLanes lanes;
};

/// A 4 x 3 x 2 foam block (24 elements, six batches) of the seat foam's curve (HU 0.65, SHAPE 8).
FoamBlock make_block(ElementType type) {
  BoxSpec spec;
  spec.type = type;
  spec.size = Vec3(40, 30, 20);
  spec.divisions = {4, 3, 2};
  LowDensityFoam f;
  f.E = 0.05;
  f.curve_id = 10;
  f.hu = 0.65;
  f.shape = 8;
  FoamBlock r{test::box_model(spec, f, 5e-11, type == ElementType::Tet4 ? 10 : 1), {}, {}, {}};
  r.m.curves.push_back(test::physics_foam_curve(10, 1.15));  // the seat foam, x 1.15
  r.b = element::SolidBlock::build(r.m.blocks[0], r.m);
  r.frames = element::detail::initial_frames(r.b.size());
  r.lanes = element::detail::make_lanes(r.b);
  return r;
}

/// Current coordinates: X mapped by F plus a random nodal perturbation of `noise` mm.
std::vector<double> deform(const Model& m, const Mat3& F, double noise, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x;
  for (const Vec3& X : m.coords) {
    const Vec3 y = F * X + noise * Vec3(u(rng), u(rng), u(rng));
    x.insert(x.end(), {y.x(), y.y(), y.z()});
  }
  return x;
}

struct Diff {
  double err = 0.0, scale = 0.0, herr = 0.0, hscale = 0.0;
  int inverted = 0;
};

/// Batch against scalar kernel over the block at x with history h: largest |f_b - f_s| next to
/// the largest |f|, the same for the new history; inverted lanes compared by their J only.
template <int NPE>
Diff compare(FoamBlock& s, const std::vector<double>& x, const std::vector<double>& h) {
  const auto& law = std::get<material::FoamLaw>(s.b.law);
  EXPECT_TRUE(element::detail::batch_applies(s.b, law));
  constexpr int W = element::detail::kBatch;
  EXPECT_EQ(s.b.size() % W, 0u);
  Diff d;
  std::vector<double> hb(s.b.size()), hs(s.b.size());
  for (std::size_t e0 = 0; e0 < s.b.size(); e0 += W) {
    double fb[24][W], Jb[W];
    element::detail::foam_batch<NPE>(s.b, s.lanes, law, e0, x.data(), h.data(), hb.data(),
                                     s.frames.data(), fb, Jb);
    for (int l = 0; l < W; ++l) {
      const std::size_t e = e0 + static_cast<std::size_t>(l);
      double f[24];
      const double J = element::detail::force_t<NPE, 1, material::FoamLaw>(
          s.b, law, e, s.m.coords.front().data(), x.data(), nullptr, h.data(), f, hs.data());
      EXPECT_NEAR(Jb[l], J, 1e-12 * std::abs(J));
      if (!(J > 0.0)) {
        ++d.inverted;
        EXPECT_FALSE(Jb[l] > 0.0);
        continue;
      }
      for (int k = 0; k < 3 * NPE; ++k) {
        d.err = std::max(d.err, std::abs(fb[k][l] - f[k]));
        d.scale = std::max(d.scale, std::abs(f[k]));
      }
      d.herr = std::max(d.herr, std::abs(hb[e] - hs[e]));
      d.hscale = std::max(d.hscale, std::abs(hs[e]));
    }
  }
  return d;
}

template <int NPE>
void expect_close(FoamBlock& s, const std::vector<double>& x, const std::vector<double>& h,
                  const char* what, double floor = 0.0) {
  const Diff d = compare<NPE>(s, x, h);
  std::printf("%s: max |f_batch - f_scalar| %.3g of %.3g N, history %.3g of %.3g\n", what, d.err,
              d.scale, d.herr, d.hscale);
  EXPECT_EQ(d.inverted, 0);
  // the stress is a smooth function of C; the Jacobi tolerance (1e-13 of the diagonal) and
  // Eigen's closed form each leave about 1e-13 relative: allow 1e-10 of the largest force
  EXPECT_LE(d.err, 1e-10 * d.scale + floor);
  EXPECT_LE(d.herr, 1e-10 * d.hscale + floor);
}

Mat3 compression(double s) {  // sheared compression to nominal strain 1 - s along z
  Mat3 F;
  F << 1.05, 0.1, 0.05, -0.05, 0.97, 0.2, 0.02, -0.1, s;
  return F;
}

template <int NPE>
void loading_and_unloading(ElementType type) {
  FoamBlock s = make_block(type);
  ASSERT_EQ(s.b.npe, NPE);
  std::vector<double> h0(s.b.size(), 0.0);
  for (double st : {0.9, 0.55, 0.3}) {  // cold start for the first, warm for the others
    const auto x = deform(s.m, compression(st), 0.3);
    expect_close<NPE>(s, x, h0, "loading");
  }
  // unloading: a history above W0 (D < 1 and its SHAPE power), from the warm frames
  std::vector<double> hbig(s.b.size(), 2e-3);
  expect_close<NPE>(s, deform(s.m, compression(0.5), 0.3, 9), hbig, "unloading");
  // small steps from the last frames, as the explicit solver calls it
  for (int step = 0; step < 5; ++step) {
    const double st = 0.5 + 0.001 * step;
    expect_close<NPE>(s, deform(s.m, compression(st), 0.3, 9), h0, "small step");
  }
}

TEST(FoamBatch, Hex8MatchesTheScalarKernelLoadingAndUnloading) {
  loading_and_unloading<8>(ElementType::Hex8);
}

TEST(FoamBatch, Tet4MatchesTheScalarKernelLoadingAndUnloading) {
  loading_and_unloading<4>(ElementType::Tet4);
}

TEST(FoamBatch, RepeatedStretchesRestAndACorruptFrame) {
  FoamBlock s = make_block(ElementType::Hex8);
  std::vector<double> h0(s.b.size(), 0.0);
  // rest (all stretches 1: zero force) from a rotated frame, then hydrostatic compression and a
  // rigid rotation of it (three equal stretches), then a pair of equal stretches
  std::vector<double> x = deform(s.m, Mat3::Identity(), 0.0);
  expect_close<8>(s, x, h0, "rest", 1e-12);  // zero force: round-off of the lengths only
  expect_close<8>(s, deform(s.m, 0.8 * Mat3::Identity(), 0.0), h0, "hydrostatic");
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  expect_close<8>(s, deform(s.m, 0.8 * R, 0.0), h0, "hydrostatic, rotated");
  // a pair of equal stretches against the closed form: F = R diag(1, 1, 0.6) gives
  // S = diag(0, 0, tau(0.6) / 0.6) (tau(1) = 0) and f_a = w J0 F S B_a (no hourglass mode).
  // Eigen's closed-form eigenvalues lose about sqrt(eps) at a repeated root (the scalar kernel's
  // error, printed); the Jacobi rotations do not.
  {
    const Mat3 F = R * Vec3(1.0, 1.0, 0.6).asDiagonal();
    const auto xp = deform(s.m, F, 0.0);
    const auto& law = std::get<material::FoamLaw>(s.b.law);
    const Mat3 S = Vec3(0.0, 0.0, law.tau(0.6) / 0.6).asDiagonal();
    const Mat3 P = F * S;
    double eb = 0.0, es = 0.0, scale = 0.0;
    std::vector<double> hb(s.b.size());
    for (std::size_t e0 = 0; e0 < s.b.size(); e0 += element::detail::kBatch) {
      double fb[24][element::detail::kBatch], Jb[element::detail::kBatch];
      element::detail::foam_batch<8>(s.b, s.lanes, law, e0, xp.data(), h0.data(), hb.data(),
                                     s.frames.data(), fb, Jb);
      for (int l = 0; l < element::detail::kBatch; ++l) {
        const std::size_t e = e0 + static_cast<std::size_t>(l);
        double f[24];
        element::detail::force_t<8, 1, material::FoamLaw>(s.b, law, e, nullptr, xp.data(), nullptr,
                                                          h0.data(), f, nullptr);
        const double* Bg = element::detail::grad(s.b, e, 0);
        for (int a = 0; a < 8; ++a)
          for (int i = 0; i < 3; ++i) {
            const double fx = s.b.wJ[e] * (P(i, 0) * Bg[3 * a] + P(i, 1) * Bg[3 * a + 1] +
                                           P(i, 2) * Bg[3 * a + 2]);
            eb = std::max(eb, std::abs(fb[3 * a + i][l] - fx));
            es = std::max(es, std::abs(f[3 * a + i] - fx));
            scale = std::max(scale, std::abs(fx));
          }
      }
    }
    std::printf("pair of equal stretches: max |f - f_exact| batch %.3g, scalar %.3g of %.3g N\n",
                eb, es, scale);
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(eb, 1e-12 * scale);
  }
  // a corrupt warm start (not orthonormal, NaN) restarts from the identity
  for (std::size_t k = 0; k < 6; ++k) s.frames[k] = std::nan("");
  for (std::size_t k = 6; k < 12; ++k) s.frames[k] = 3.0;
  expect_close<8>(s, deform(s.m, compression(0.6), 0.3), h0, "corrupt frame");
  for (std::size_t k = 0; k < 12; ++k) EXPECT_TRUE(std::isfinite(s.frames[k]));
}

TEST(FoamBatch, AnInvertedElementIsReportedAndSparesItsBatch) {
  FoamBlock s = make_block(ElementType::Hex8);
  std::vector<double> x = deform(s.m, compression(0.7), 0.0);
  const int n = s.b.conn[5 * 8 + 6];
  const int m0 = s.b.conn[5 * 8 + 0];
  for (int k = 0; k < 3; ++k) x[3 * n + k] = x[3 * m0 + k] - 0.5 * (x[3 * n + k] - x[3 * m0 + k]);
  const Diff d = compare<8>(s, x, std::vector<double>(s.b.size(), 0.0));
  EXPECT_GE(d.inverted, 1);
  EXPECT_LE(d.err, 1e-10 * d.scale);
}

}  // namespace
