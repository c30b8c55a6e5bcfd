#pragma once
// Simulation against experiment, quantity by quantity, in the layout of the reference paper's
// tables: Exp, Sim, D = Sim - Exp, D % = 100 D / |Exp| (docs/theory/measures.md, MS-9). Works
// on two Frames and never asks where they came from.
#include <string>
#include <vector>

#include "seatfe/measure/frame.hpp"

namespace seatfe::measure {

struct ComparisonRow {
  std::string quantity;  ///< the experiment's field name (Fx_SB_G, CA_SP_mm2, ...)
  double experiment = 0.0, simulation = 0.0;
  double d = 0.0;      ///< Sim - Exp
  double d_pct = 0.0;  ///< 100 D / |Exp|; 0 when Exp is 0
};

/// Every quantity both frames carry (forces first, in experiment_forces.csv's order, then the
/// metrics in the experiment frame's order).
std::vector<ComparisonRow> compare_frames(const Frame& simulation, const Frame& experiment);

/// Mean |D| over the rows whose name matches any of `names` (e.g. the horizontal force
/// components), N or the quantity's unit; 0 when none.
double mean_abs_d(const std::vector<ComparisonRow>& rows, const std::vector<std::string>& names);

}  // namespace seatfe::measure
