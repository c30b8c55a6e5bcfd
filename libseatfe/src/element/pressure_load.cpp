#include "seatfe/element/pressure_load.hpp"

#include "seatfe/core/cross_matrix.hpp"
#include "seatfe/core/error.hpp"

namespace seatfe::element {

namespace {
Vec3 at(const double* x, int n) { return Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]); }
}  // namespace

PressureLoads::PressureLoads(const Model& model) {
  for (const PressureLoad& pl : model.pressure_loads) {
    const SegmentSet* ss = model.find_segment_set(pl.segment_set);
    if (!ss)
      throw InputError(
          "", "*LOAD_SEGMENT_SET refers to missing segment set " + std::to_string(pl.segment_set));
    Load l;
    l.curve = pl.curve_id;
    l.sf = pl.sf;
    for (const auto& s : ss->segments) {
      l.tri.push_back({s[0], s[1], s[2]});
      if (s[3] != s[2]) l.tri.push_back({s[0], s[2], s[3]});  // a quadrilateral: two triangles
    }
    loads_.push_back(std::move(l));
  }
}

void PressureLoads::add_forces(std::size_t k, double p, const double* x, double* f) const {
  for (const auto& t : loads_[k].tri) {
    // a = (x2 - x1) x (x3 - x1) / 2; f_a = -p a / 3 on each node (LD-1)
    const Vec3 a = 0.5 * (at(x, t[1]) - at(x, t[0])).cross(at(x, t[2]) - at(x, t[0]));
    for (int n : t)
      for (int i = 0; i < 3; ++i) f[3 * n + i] -= p * a[i] / 3.0;
  }
}

void PressureLoads::stiffness(std::size_t k, double p, const double* x,
                              std::vector<MembraneEntry>& out) const {
  for (const auto& t : loads_[k].tri) {
    // d a / d x_b = [x_d - x_c]x / 2, (b, c, d) cyclic (LD-2); d(-f_a)/dx_b = p/3 d a/dx_b
    Mat3 D[3];
    for (int b = 0; b < 3; ++b)
      D[b] = (p / 6.0) * cross_matrix(at(x, t[(b + 2) % 3]) - at(x, t[(b + 1) % 3]));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        // symmetrised: (K_ab + K_ba^T) / 2, the exact load stiffness summed over a closed
        // surface (LD-3)
        const Mat3 Ks = 0.5 * (D[b] + D[a].transpose());
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) out.push_back({3 * t[a] + i, 3 * t[b] + j, Ks(i, j)});
      }
  }
}

}  // namespace seatfe::element
