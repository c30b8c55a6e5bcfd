// Simulated against recorded pressure maps (docs/theory/measures.md, MS-10).
#include "seatfe/measure/map_comparison.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "seatfe/core/error.hpp"

namespace seatfe::measure {

namespace {

std::string layout(const PressureMap& m) {
  char b[64];
  std::snprintf(b, sizeof b, "%d x %d sensors of %g mm", m.rows, m.cols, m.pitch);
  return b;
}

void require_same_layout(const PressureMap& a, const PressureMap& b, const char* what) {
  if (a.rows != b.rows || a.cols != b.cols || std::abs(a.pitch - b.pitch) > 1e-9 * a.pitch)
    throw InputError("", std::string(what) + ": the maps differ in layout (" + layout(a) +
                             " against " + layout(b) + ")");
}

/// p-weighted centre of the loaded sensors, mm from the outer edges (MS-10); false if none
bool centre(const PressureMap& m, double th, double& r_mm, double& c_mm) {
  double w = 0.0, r = 0.0, c = 0.0;
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j)
      if (const double p = m.at(i, j); p >= th) {
        w += p;
        r += p * (i + 0.5);
        c += p * (j + 0.5);
      }
  if (w <= 0.0) return false;
  r_mm = r / w * m.pitch;
  c_mm = c / w * m.pitch;
  return true;
}

int peak_index(const PressureMap& m) {
  int best = 0;
  for (int k = 1; k < m.rows * m.cols; ++k)
    if (m.kpa[std::size_t(k)] > m.kpa[std::size_t(best)]) best = k;
  return best;
}

}  // namespace

MapComparison compare_maps(const PressureMap& sim, const PressureMap& rec, double th,
                           double th_rec) {
  require_same_layout(sim, rec, "compare_maps");
  if (th_rec < 0.0) th_rec = th;
  MapComparison c;
  double sq = 0.0, sum = 0.0;
  int either = 0;
  for (std::size_t k = 0; k < sim.kpa.size(); ++k) {
    const bool s = sim.kpa[k] >= th, r = rec.kpa[k] >= th_rec;
    c.loaded_sim += s;
    c.loaded_rec += r;
    c.loaded_both += s && r;
    if (!s && !r) continue;
    // unloaded sensors read zero, as the mat reports them (MS-3)
    const double d = (s ? sim.kpa[k] : 0.0) - (r ? rec.kpa[k] : 0.0);
    ++either;
    sq += d * d;
    sum += d;
  }
  if (either > 0) {
    c.overlap = double(c.loaded_both) / either;  // Jaccard (1901): |A n B| / |A u B|
    c.rms_kpa = std::sqrt(sq / either);
    c.mean_kpa = sum / either;
  }
  const bool cs = centre(sim, th, c.cop_sim_row_mm, c.cop_sim_col_mm);
  const bool cr = centre(rec, th_rec, c.cop_rec_row_mm, c.cop_rec_col_mm);
  if (cs && cr)
    c.cop_offset_mm =
        std::hypot(c.cop_sim_row_mm - c.cop_rec_row_mm, c.cop_sim_col_mm - c.cop_rec_col_mm);
  const int ps = peak_index(sim), pr = peak_index(rec);
  c.peak_offset_mm =
      sim.pitch * std::hypot(ps / sim.cols - pr / rec.cols, ps % sim.cols - pr % rec.cols);
  return c;
}

PressureMap flipped(const PressureMap& m, bool rows, bool cols) {
  PressureMap f(m.rows, m.cols, m.pitch);
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j)
      f.at(rows ? m.rows - 1 - i : i, cols ? m.cols - 1 - j : j) = m.at(i, j);
  return f;
}

PressureMap mean_map(const std::vector<PressureMap>& maps) {
  if (maps.empty()) throw InputError("", "mean_map: no map");
  PressureMap m(maps.front().rows, maps.front().cols, maps.front().pitch);
  for (const PressureMap& x : maps) {
    require_same_layout(m, x, "mean_map");
    for (std::size_t k = 0; k < m.kpa.size(); ++k) m.kpa[k] += x.kpa[k] / double(maps.size());
  }
  return m;
}

}  // namespace seatfe::measure
