#pragma once
// The one measurement record that simulations and recorded trials share (DESIGN.md): support
// forces, named scalar metrics with the experiment's field names, pressure maps and tissue
// measures. Comparison code compares two Frames and never asks where they came from.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seatfe/measure/pressure_map.hpp"
#include "seatfe/measure/pressure_metrics.hpp"
#include "seatfe/measure/support_forces.hpp"
#include "seatfe/measure/tissue_roi.hpp"

namespace seatfe::measure {

enum class Source { Simulation, Experiment };
const char* source_name(Source s);  ///< "simulation", "experiment"

struct Frame {
  std::string configuration;  ///< e.g. "SPA10"
  Source source = Source::Simulation;
  std::string trial_id;
  double time = 0.0;  ///< s
  double spa_deg = 0.0, sp2ba_deg = 0.0;
  std::optional<SeatForces> forces;
  /// Scalars by the experiment's field names (CA_SB_mm2, PP_SP_kPa, P_I_pct, fcorr_SP,
  /// ROI20_T_loaded_mm, ROI20_R_pct, ...), in insertion order.
  std::vector<std::pair<std::string, double>> metrics;
  std::map<std::string, PressureMap> maps;  ///< "SB", "SP"
  double threshold_kpa = kDefaultThresholdKpa;

  void set(const std::string& name, double value);
  std::optional<double> get(const std::string& name) const;
};

/// Adds CA_X_mm2, PP_X_kPa, MP_X_kPa (and for the seat pan P_I_pct..P_IV_pct) for support
/// code X ("SB" or "SP") (experiment_pressure.csv field names).
void add_pressure_metrics(Frame& frame, const std::string& support, const PressureMetrics& m);

/// Adds ROI<d>_T_preload_mm, ROI<d>_T_loaded_mm, ROI<d>_R_pct and ROI<d>_Rt_pct (the
/// thickness-based figure), d the diameter in mm, averaged over the given sides (ITs)
/// (reference_model_tissue.csv field names, MS-7..8).
void add_tissue_metrics(Frame& frame, double diameter_mm, const std::vector<TissueChange>& sides);

/// Every force field of experiment_forces.csv with its value: Fx_SB_G, Fz_SB_G, ..., Sum_Fz.
std::vector<std::pair<std::string, double>> force_fields(const SeatForces& f);

}  // namespace seatfe::measure
