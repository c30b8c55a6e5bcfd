#pragma once
// A simulated pressure map against a recorded one of the same mat, sensor by sensor
// (docs/theory/measures.md, MS-10): differences over the sensors loaded in either map, the
// overlap of the loaded areas, and the offsets of the centres of pressure and of the peaks.
#include "seatfe/measure/pressure_map.hpp"
#include "seatfe/measure/pressure_metrics.hpp"

namespace seatfe::measure {

struct MapComparison {
  int loaded_sim = 0, loaded_rec = 0;  ///< sensors at or above the threshold in each map
  int loaded_both = 0;                 ///< in both
  double overlap = 0.0;                ///< loaded in both / loaded in either (Jaccard index)
  double rms_kpa = 0.0;                ///< RMS of sim - rec over the sensors loaded in either
  double mean_kpa = 0.0;               ///< mean of sim - rec over the same sensors
  /// Centres of pressure (rows, columns) in mm from the outer edges of row 0 and column 0,
  /// p-weighted over the loaded sensors, and the distance between them
  double cop_sim_row_mm = 0.0, cop_sim_col_mm = 0.0, cop_rec_row_mm = 0.0, cop_rec_col_mm = 0.0;
  double cop_offset_mm = 0.0;
  double peak_offset_mm = 0.0;  ///< between the centres of the two peak sensors (first if tied)
};

/// Compares two maps of the same layout (rows, columns, pitch). Sensors under the threshold
/// count as unloaded (MS-3); `rec_threshold_kpa` >= 0 applies another one to the recorded map
/// (a corrected map, MS-5: its loaded sensors are its non-zero ones). Throws InputError naming
/// both layouts when they differ.
MapComparison compare_maps(const PressureMap& sim, const PressureMap& rec,
                           double threshold_kpa = kDefaultThresholdKpa,
                           double rec_threshold_kpa = -1.0);

/// The map with its rows and/or columns in reverse order (a recording oriented the other way).
PressureMap flipped(const PressureMap& map, bool rows, bool cols);

/// Sensor-wise mean of maps of one layout (the frames of a static trial); InputError when the
/// list is empty or the layouts differ.
PressureMap mean_map(const std::vector<PressureMap>& maps);

}  // namespace seatfe::measure
