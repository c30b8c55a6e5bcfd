#include "tangent_assembly.hpp"

#include <algorithm>
#include <sstream>

#include "../element/solid_kernel.hpp"
#include "discretisation.hpp"

namespace seatfe::solve::detail {

TangentAssembly::TangentAssembly(const std::vector<element::SolidBlock>& blocks,
                                 std::size_t num_nodes, const std::vector<int>& eq, int num_eq)
    : blocks_(blocks), nn_(num_nodes) {
  std::vector<Eigen::Triplet<double>> trip;
  for (const auto& b : blocks) {
    colours_.push_back(element::colour_chunks(b, nn_));
    if (b.rigid) continue;  // carried by its rigid body: no element stiffness (RB-6)
    for (std::size_t e = 0; e < b.size(); ++e)
      for (int a = 0; a < b.npe; ++a)
        for (int i = 0; i < 3; ++i) {
          const int r = eq[3 * static_cast<std::size_t>(b.conn[e * b.npe + a]) + i];
          if (r < 0) continue;
          for (int c = 0; c < b.npe; ++c)
            for (int k = 0; k < 3; ++k) {
              const int s = eq[3 * static_cast<std::size_t>(b.conn[e * b.npe + c]) + k];
              if (s >= 0) trip.emplace_back(r, s, 0.0);
            }
        }
  }
  K_.resize(num_eq, num_eq);
  K_.setFromTriplets(trip.begin(), trip.end());
  K_.makeCompressed();
  // value position of every element entry (binary search in its column, once)
  for (const auto& b : blocks) {
    const int n3 = 3 * b.npe;
    if (b.rigid) {
      pos_.emplace_back();
      continue;
    }
    std::vector<int> p(b.size() * static_cast<std::size_t>(n3 * n3), -1);
    for (std::size_t e = 0; e < b.size(); ++e)
      for (int cc = 0; cc < n3; ++cc) {
        const int s = eq[3 * static_cast<std::size_t>(b.conn[e * b.npe + cc / 3]) + cc % 3];
        if (s < 0) continue;
        const int* rows = K_.innerIndexPtr();
        const int beg = K_.outerIndexPtr()[s], end = K_.outerIndexPtr()[s + 1];
        for (int rr = 0; rr < n3; ++rr) {
          const int r = eq[3 * static_cast<std::size_t>(b.conn[e * b.npe + rr / 3]) + rr % 3];
          if (r < 0) continue;
          const int* it = std::lower_bound(rows + beg, rows + end, r);
          p[e * static_cast<std::size_t>(n3 * n3) + static_cast<std::size_t>(cc * n3 + rr)] =
              static_cast<int>(it - rows);
        }
      }
    pos_.push_back(std::move(p));
  }
}

bool TangentAssembly::evaluate(const double* X, const double* x,
                               const std::vector<std::vector<double>>& hist,
                               std::vector<double>& fint, bool tangent, std::string& err) {
  std::fill(fint.begin(), fint.end(), 0.0);
  if (tangent) std::fill(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), 0.0);
  double* val = K_.valuePtr();
  for (std::size_t k = 0; k < blocks_.size(); ++k) {
    const auto& b = blocks_[k];
    if (b.rigid) continue;
    const int n3 = 3 * b.npe;
    const std::size_t chunk = static_cast<std::size_t>(colours_[k].chunk);
    FirstInversion bad;
    for (const auto& col : colours_[k].colours) {
      const long nc = static_cast<long>(col.size());
#pragma omp parallel for schedule(static)
      for (long q = 0; q < nc; ++q) {
        Eigen::MatrixXd Ke;
        double f[24];
        const auto e0 = static_cast<std::size_t>(col[q]);
        for (std::size_t e = e0; e < std::min(b.size(), e0 + chunk); ++e) {
          const double J = element::element_force(b, e, X, x, hist[k].data(), f);
          if (!(J > 0.0)) {
            bad.record(static_cast<long>(e), J);
            continue;
          }
          element::detail::scatter_forces(b, e, f, 1, fint.data());
          if (!tangent) continue;
          element::element_tangent(b, e, X, x, hist[k].data(), Ke);
          const int* p = &pos_[k][e * static_cast<std::size_t>(n3 * n3)];
          for (int cc = 0; cc < n3; ++cc)
            for (int rr = 0; rr < n3; ++rr) {
              const int at = p[cc * n3 + rr];
              if (at >= 0) val[at] += Ke(rr, cc);
            }
        }
      }
    }
    if (bad.found()) {
      err = inverted_message(b, bad.element, bad.J);
      return false;
    }
  }
  return true;
}

}  // namespace seatfe::solve::detail
