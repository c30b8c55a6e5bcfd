// Frame against frame (docs/theory/measures.md, MS-9).
#include "seatfe/measure/frame_comparison.hpp"

#include <cmath>

namespace seatfe::measure {

std::vector<ComparisonRow> compare_frames(const Frame& sim, const Frame& exp) {
  std::vector<ComparisonRow> rows;
  auto add = [&](const std::string& name, double e) {
    const auto s = sim.get(name);
    if (!s) return;
    const double d = *s - e;  // D = Sim - Exp (MS-9)
    rows.push_back({name, e, *s, d, e != 0.0 ? 100.0 * d / std::abs(e) : 0.0});
  };
  if (exp.forces)
    for (const auto& [k, v] : force_fields(*exp.forces)) add(k, v);
  for (const auto& [k, v] : exp.metrics) add(k, v);
  return rows;
}

double mean_abs_d(const std::vector<ComparisonRow>& rows, const std::vector<std::string>& names) {
  double s = 0.0;
  int n = 0;
  for (const auto& r : rows)
    for (const auto& q : names)
      if (r.quantity == q) {
        s += std::abs(r.d);
        ++n;
      }
  return n ? s / n : 0.0;
}

}  // namespace seatfe::measure
