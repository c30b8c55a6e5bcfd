// The lanes over a chunk (batch_chunk.hpp, elements.md EL-16), in both variants (baseline; and
// x86-64-v3 where the processor has it) and in the one the solver runs: the global forces
// assembled from the chunk equal those assembled element by element by the scalar kernel, for
// Neo-Hookean and foam, tet4 and hex8; a chunk whose length is not a multiple of the batch stops
// at the last whole batch; an inverted element is reported and adds no force.
#include <gtest/gtest.h>

#include <random>

#include "element/batch_chunk.hpp"
#include "element/foam_batch.hpp"
#include "element/solid_batch.hpp"
#include "element/solid_kernel.hpp"
#include "seatfe/core/version.hpp"
#include "seatfe/element/solid_block.hpp"
#include "support/block_model.hpp"
#include "support/foam_curve.hpp"

using namespace seatfe;

namespace {

/// A 5 x 3 x 2 block (30 hex8, 300 tet4: the last batch of hex8 is partial) of material `mat`
/// and its deformed coordinates: a sheared compression plus 0.3 mm of random nodal noise.
struct Case {
  Model m;
  element::SolidBlock b;
  element::detail::BlockLanes lanes;
  std::vector<double> x;
};

using MatLaw = decltype(Material::law);

Case make(ElementType type, const MatLaw& mat) {
  BoxSpec spec;
  spec.type = type;
  spec.size = Vec3(50, 30, 20);
  spec.divisions = {5, 3, 2};
  Case c{test::box_model(spec, mat, 5e-11, type == ElementType::Tet4 ? 10 : 1), {}, {}, {}};
  c.m.curves.push_back(test::physics_foam_curve(10, 1.15));  // the seat foam, x 1.15
  c.b = element::SolidBlock::build(c.m.blocks[0], c.m);
  c.lanes = element::detail::make_lanes(c.b);
  Mat3 F;
  F << 1.05, 0.1, 0.05, -0.05, 0.97, 0.2, 0.02, -0.1, 0.6;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Vec3& X : c.m.coords) {
    const Vec3 y = F * X + 0.3 * Vec3(u(rng), u(rng), u(rng));
    c.x.insert(c.x.end(), {y.x(), y.y(), y.z()});
  }
  return c;
}

MatLaw foam() {
  LowDensityFoam f;
  f.E = 0.05;
  f.curve_id = 10;
  f.hu = 0.65;
  f.shape = 8;
  return f;
}

/// Global forces of elements [0, end) by the scalar kernel, skipping inverted ones.
template <class Law>
std::vector<double> scalar_forces(const Case& c, const Law& law, std::size_t end,
                                  const std::vector<double>& h) {
  std::vector<double> f(c.x.size(), 0.0), hn(c.b.size());
  for (std::size_t e = 0; e < end; ++e) {
    double fe[24];
    const double J = element::detail::force(c.b, law, e, c.m.coords.front().data(), c.x.data(),
                                            nullptr, h.data(), fe, hn.data());
    if (!(J > 0.0)) continue;
    for (int a = 0; a < c.b.npe; ++a)
      for (int i = 0; i < 3; ++i) f[3 * c.b.conn[e * c.b.npe + a] + i] += fe[3 * a + i];
  }
  return f;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b, double& scale) {
  double d = 0.0;
  scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return d;
}

enum class Variant { Dispatched, Baseline, V3 };

const char* name(Variant v) {
  return v == Variant::Baseline ? "baseline" : v == Variant::V3 ? "x86-64-v3" : element_lanes_isa();
}

template <class Law>
void check(Case& c, bool invert, Variant v) {
  const auto& law = std::get<Law>(c.b.law);
  ASSERT_TRUE(element::detail::batch_applies(c.b, law));
  if (invert) {  // node 6 of element 5 pulled through its node 0
    const int n = c.b.conn[5 * c.b.npe + c.b.npe - 2], m0 = c.b.conn[5 * c.b.npe];
    for (int k = 0; k < 3; ++k)
      c.x[3 * n + k] = c.x[3 * m0 + k] - 0.5 * (c.x[3 * n + k] - c.x[3 * m0 + k]);
  }
  const std::vector<double> h(c.b.size(), 0.0);
  std::vector<double> hn(c.b.size(), -1.0), fint(c.x.size(), 0.0);
  element::detail::ChunkResult r;
  if constexpr (std::is_same_v<Law, material::FoamLaw>) {
    std::vector<double> frames = element::detail::initial_frames(c.b.size());
    auto* fn = v == Variant::Baseline ? &element::detail::foam_chunk_baseline
               : v == Variant::V3     ? &element::detail::foam_chunk_v3
                                      : &element::detail::foam_chunk;
    r = fn(c.b, c.lanes, law, 0, c.b.size(), c.x.data(), h.data(), hn.data(), frames.data(),
           fint.data());
  } else {
    auto* fn = v == Variant::Baseline ? &element::detail::nh_chunk_baseline
               : v == Variant::V3     ? &element::detail::nh_chunk_v3
                                      : &element::detail::nh_chunk;
    r = fn(c.b, c.lanes, law, 0, c.b.size(), c.x.data(), h.data(), hn.data(), fint.data());
  }
  const std::size_t W = element::detail::kBatch;
  EXPECT_EQ(r.end, c.b.size() / W * W);
  for (std::size_t e = 0; e < r.end; ++e) EXPECT_GE(hn[e], 0.0) << "history of element " << e;
  for (std::size_t e = r.end; e < c.b.size(); ++e) EXPECT_EQ(hn[e], -1.0) << "past the end";
  if (invert) {
    EXPECT_EQ(r.bad, 5);
    EXPECT_LE(r.bad_J, 0.0);
  } else {
    EXPECT_EQ(r.bad, -1);
  }
  double scale = 0.0;
  const double d = max_diff(fint, scalar_forces(c, law, r.end, h), scale);
  std::printf("%s, %s: max |f_chunk - f_scalar| %.3g of %.3g N\n", name(v),
              c.b.npe == 8 ? "hex8" : "tet4", d, scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LE(d, 1e-10 * scale);  // EL-13, EL-14 (FMA rounds once: last bits may differ)
}

// the variants this processor can run: the baseline always, x86-64-v3 where it has it
std::vector<Variant> variants() {
  std::vector<Variant> v{Variant::Dispatched, Variant::Baseline};
  if (element::detail::lanes_v3_supported()) v.push_back(Variant::V3);
  return v;
}

TEST(BatchChunk, NeoHookeanHex8AndTet4MatchTheScalarKernel) {
  const MatLaw nh = NeoHookean::from_moduli(0.003, 0.15);
  for (Variant v : variants())
    for (ElementType t : {ElementType::Hex8, ElementType::Tet4}) {
      Case c = make(t, nh);
      check<material::NeoHookeanLaw>(c, false, v);
    }
}

TEST(BatchChunk, FoamHex8AndTet4MatchTheScalarKernel) {
  for (Variant v : variants())
    for (ElementType t : {ElementType::Hex8, ElementType::Tet4}) {
      Case c = make(t, foam());
      check<material::FoamLaw>(c, false, v);
    }
}

TEST(BatchChunk, AnInvertedElementIsReportedAndAddsNoForce) {
  for (Variant v : variants()) {
    Case a = make(ElementType::Hex8, NeoHookean::from_moduli(0.003, 0.15));
    check<material::NeoHookeanLaw>(a, true, v);
    Case b = make(ElementType::Hex8, foam());
    check<material::FoamLaw>(b, true, v);
  }
}

}  // namespace
