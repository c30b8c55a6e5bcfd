#include "seatfe/mesh/curve.hpp"

#include <algorithm>

namespace seatfe {

namespace {
// Index k with a'_k <= t < a'_{k+1}; scaled abscissa a' = sfa (a + offa) (docs/theory/loads.md).
std::size_t segment(const Curve& c, double t) {
  const double u = t / c.sfa - c.offa;  // compare in unscaled abscissa
  auto it = std::upper_bound(c.a.begin(), c.a.end(), u);
  std::size_t k = static_cast<std::size_t>(it - c.a.begin());
  return k == 0 ? 0 : k - 1;
}
}  // namespace

double Curve::operator()(double t) const {
  if (a.empty()) return 0.0;
  const double u = t / sfa - offa;
  double v;
  if (u <= a.front()) {
    v = o.front();
  } else if (u >= a.back()) {
    v = o.back();
  } else {
    const std::size_t k = segment(*this, t);
    const double s = (u - a[k]) / (a[k + 1] - a[k]);  // linear interpolation
    v = o[k] + s * (o[k + 1] - o[k]);
  }
  return sfo * (v + offo);
}

double Curve::slope(double t) const {
  if (a.size() < 2) return 0.0;
  const double u = t / sfa - offa;
  if (u < a.front() || u >= a.back()) return 0.0;
  const std::size_t k = segment(*this, t);
  return sfo * (o[k + 1] - o[k]) / ((a[k + 1] - a[k]) * sfa);
}

}  // namespace seatfe
