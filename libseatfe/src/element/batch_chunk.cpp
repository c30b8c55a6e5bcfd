// The element lanes over a chunk, compiled per instruction set (batch_chunk.hpp; elements.md
// EL-16).
#include "batch_chunk.hpp"

#include "foam_batch.hpp"
#include "solid_batch.hpp"

// GCC's function multi-versioning: each entry point is compiled for x86-64-v3 and for the
// baseline, an ifunc resolver picks one at load time; `flatten` inlines the lanes into each
// clone, so the header templates are compiled for the clone's instruction set and no AVX2 copy
// of an inline function can be linked into baseline code.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define SEATFE_LANES_CLONES __attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#define SEATFE_LANES_HAVE_CLONES 1
#else
#define SEATFE_LANES_CLONES
#define SEATFE_LANES_HAVE_CLONES 0
#endif

namespace seatfe::element::detail {

namespace {

// element e's forces f[r * stride] onto its nodes (deterministic: in element order)
inline void scatter(const SolidBlock& b, std::size_t e, const double* f, int stride, double* fint) {
  const int* cn = &b.conn[e * static_cast<std::size_t>(b.npe)];
  for (int a = 0; a < b.npe; ++a) {
    double* fn = &fint[3 * static_cast<std::size_t>(cn[a])];
    for (int i = 0; i < 3; ++i) fn[i] += f[(3 * a + i) * stride];
  }
}

// a batch's lanes: inverted ones recorded, the others scattered
inline void scatter_batch(const SolidBlock& b, std::size_t e, const double (*fb)[kBatch],
                          const double* Jb, double* fint, ChunkResult& r) {
  for (int l = 0; l < kBatch; ++l) {
    const std::size_t el = e + static_cast<std::size_t>(l);
    if (!(Jb[l] > 0.0)) {
      if (r.bad < 0) {
        r.bad = static_cast<long>(el);
        r.bad_J = Jb[l];
      }
    } else {
      scatter(b, el, &fb[0][l], kBatch, fint);
    }
  }
}

}  // namespace

SEATFE_LANES_CLONES
ChunkResult nh_chunk(const SolidBlock& b, const BlockLanes& L, const material::NeoHookeanLaw& law,
                     std::size_t e0, std::size_t e1, const double* x, const double* h,
                     double* h_new, double* fint) {
  constexpr std::size_t W = kBatch;
  ChunkResult r;
  std::size_t e = e0;
  for (; e + W <= e1; e += W) {
    alignas(64) double fb[24][kBatch];  // fb[3 a + i][lane]
    alignas(32) double Jb[kBatch];
    if (b.npe == 8)
      nh_batch<8>(b, L, law, e, x, fb, Jb);
    else
      nh_batch<4>(b, L, law, e, x, fb, Jb);
    if (h_new)
      for (std::size_t l = 0; l < W; ++l) h_new[e + l] = h ? h[e + l] : 0.0;
    scatter_batch(b, e, fb, Jb, fint, r);
  }
  r.end = e;
  return r;
}

SEATFE_LANES_CLONES
ChunkResult foam_chunk(const SolidBlock& b, const BlockLanes& L, const material::FoamLaw& law,
                       std::size_t e0, std::size_t e1, const double* x, const double* h,
                       double* h_new, double* frame, double* fint) {
  constexpr std::size_t W = kBatch;
  ChunkResult r;
  std::size_t e = e0;
  for (; e + W <= e1; e += W) {
    alignas(64) double fb[24][kBatch];
    alignas(32) double Jb[kBatch];
    if (b.npe == 8)
      foam_batch<8>(b, L, law, e, x, h, h_new, frame, fb, Jb);
    else
      foam_batch<4>(b, L, law, e, x, h, h_new, frame, fb, Jb);
    scatter_batch(b, e, fb, Jb, fint, r);
  }
  r.end = e;
  return r;
}

const char* lanes_isa() {
#if SEATFE_LANES_HAVE_CLONES
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3" : "baseline";
#else
  return "baseline";
#endif
}

}  // namespace seatfe::element::detail
