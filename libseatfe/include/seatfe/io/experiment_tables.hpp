#pragma once
// The measured tables (data/experiments/experiment_forces.csv and experiment_pressure.csv) as
// experiment Frames, one per configuration, with the recorded numbers kept as recorded.
#include <string>
#include <vector>

#include "seatfe/measure/frame.hpp"

namespace seatfe::io {

/// Reads both tables; a configuration must appear in both. Forces: the global columns with the
/// supports' tilts from SPA and SP2BA; the local columns and the sums are the table's own (the
/// paper rounds each column, so they may differ from the transforms by 0.1-0.2 N). Metrics:
/// every pressure column by name. Throws InputError naming the file, line and column.
std::vector<measure::Frame> read_experiment_frames(const std::string& forces_csv,
                                                   const std::string& pressure_csv,
                                                   double body_weight_n = 784.8);

}  // namespace seatfe::io
