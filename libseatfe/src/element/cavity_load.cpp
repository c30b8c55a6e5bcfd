#include "seatfe/element/cavity_load.hpp"

#include <array>
#include <cmath>

#include "seatfe/core/cross_matrix.hpp"
#include "seatfe/core/error.hpp"

namespace seatfe::element {

namespace {
Vec3 at(const double* x, int n) { return Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]); }

/// The triangles of a segment: for each, the weights of the segment's 4 nodes in its three
/// corners (a quadrilateral: (n_i, n_i+1, centroid), CV-1).
struct Tri {
  std::array<std::array<double, 4>, 3> w{};
};
/// At most four triangles, without allocating: the cavity is evaluated every explicit cycle.
struct Tris {
  std::array<Tri, 4> t{};
  int n = 0;
  const Tri* begin() const { return t.data(); }
  const Tri* end() const { return t.data() + n; }
};
Tris triangles(const std::array<int, 4>& s) {
  Tris out;
  if (s[3] == s[2]) {
    for (int c = 0; c < 3; ++c) out.t[0].w[c][c] = 1.0;
    out.n = 1;
    return out;
  }
  for (int i = 0; i < 4; ++i) {
    Tri& t = out.t[i];
    t.w[0][i] = 1.0;
    t.w[1][(i + 1) % 4] = 1.0;
    for (int k = 0; k < 4; ++k) t.w[2][k] = 0.25;
  }
  out.n = 4;
  return out;
}
Vec3 corner(const Tri& t, int c, const std::array<int, 4>& s, const double* x) {
  Vec3 p = Vec3::Zero();
  for (int k = 0; k < 4; ++k)
    if (t.w[c][k] != 0.0) p += t.w[c][k] * at(x, s[k]);
  return p;
}
}  // namespace

CavityLoad::CavityLoad(const Model& model, const Cavity& cavity) : id_(cavity.id), K_(cavity.bulk) {
  const SegmentSet* ss = model.find_segment_set(cavity.segment_set);
  if (!ss)
    throw InputError("", "cavity " + std::to_string(cavity.id) + ": missing segment set " +
                             std::to_string(cavity.segment_set));
  seg_ = ss->segments;
  std::vector<double> X;
  for (const auto& c : model.coords) X.insert(X.end(), {c.x(), c.y(), c.z()});
  V0_ = volume(X.data());
  if (!(V0_ > 0.0))
    throw InputError("", "cavity " + std::to_string(cavity.id) + ": the segment set " +
                             std::to_string(cavity.segment_set) + " encloses volume " +
                             std::to_string(V0_) +
                             " (not a closed surface with normals out of the cavity?)");
}

double CavityLoad::volume(const double* x) const {
  double V = 0.0;
  for (const auto& s : seg_)
    for (const Tri& t : triangles(s)) {
      const Vec3 a = corner(t, 0, s, x), b = corner(t, 1, s, x), c = corner(t, 2, s, x);
      V += a.dot(b.cross(c)) / 6.0;  // (CV-1)
    }
  return V;
}

double CavityLoad::pressure(double V) const { return K_ * std::log(V0_ / V); }  // (CV-2)

double CavityLoad::energy(double V) const {
  return K_ * (V * std::log(V / V0_) - V + V0_);  // (CV-5)
}

void CavityLoad::volume_gradient(const double* x, std::vector<double>& g) const {
  std::fill(g.begin(), g.end(), 0.0);
  for (const auto& s : seg_)
    for (const Tri& t : triangles(s)) {
      const Vec3 a = corner(t, 0, s, x), b = corner(t, 1, s, x), c = corner(t, 2, s, x);
      // dV/da = b x c / 6, dV/db = c x a / 6, dV/dc = a x b / 6, spread by the weights (CV-3)
      const Vec3 d[3] = {b.cross(c) / 6.0, c.cross(a) / 6.0, a.cross(b) / 6.0};
      for (int cr = 0; cr < 3; ++cr)
        for (int k = 0; k < 4; ++k)
          if (t.w[cr][k] != 0.0)
            for (int i = 0; i < 3; ++i) g[3 * s[k] + i] += t.w[cr][k] * d[cr][i];
    }
}

void CavityLoad::volume_hessian(const double* x, double scale,
                                std::vector<CavityEntry>& out) const {
  for (const auto& s : seg_)
    for (const Tri& t : triangles(s)) {
      const Vec3 a = corner(t, 0, s, x), b = corner(t, 1, s, x), c = corner(t, 2, s, x);
      // d2V/da db = -[c]x / 6, d2V/da dc = [b]x / 6, d2V/db dc = -[a]x / 6, and the transposes
      // (CV-4); the diagonal corner blocks are zero
      Mat3 H[3][3];
      H[0][0] = H[1][1] = H[2][2] = Mat3::Zero();
      H[0][1] = -cross_matrix(c) / 6.0;
      H[0][2] = cross_matrix(b) / 6.0;
      H[1][2] = -cross_matrix(a) / 6.0;
      H[1][0] = H[0][1].transpose();
      H[2][0] = H[0][2].transpose();
      H[2][1] = H[1][2].transpose();
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          if (p == q) continue;
          for (int j = 0; j < 4; ++j) {
            if (t.w[p][j] == 0.0) continue;
            for (int k = 0; k < 4; ++k) {
              if (t.w[q][k] == 0.0) continue;
              const double wjk = scale * t.w[p][j] * t.w[q][k];
              for (int r = 0; r < 3; ++r)
                for (int cc = 0; cc < 3; ++cc)
                  if (H[p][q](r, cc) != 0.0)
                    out.push_back({3 * s[j] + r, 3 * s[k] + cc, wjk * H[p][q](r, cc)});
            }
          }
        }
    }
}

}  // namespace seatfe::element
