#pragma once
// A measure::Frame as JSON, with the field names of experiment_forces.csv and
// experiment_pressure.csv (docs/user-guide.md "Frame files").
#include <ostream>
#include <string>

#include "seatfe/io/json_reader.hpp"
#include "seatfe/measure/frame.hpp"

namespace seatfe::io {

void write_frame_json(const measure::Frame& frame, std::ostream& out);
/// Writes to `path` through a temporary file renamed at the end (nothing half-written).
void write_frame_json_file(const measure::Frame& frame, const std::string& path);

/// Reads a frame; throws InputError naming the file, line and field when one is missing or
/// has the wrong type.
measure::Frame frame_from_json(const JsonValue& doc);
measure::Frame read_frame_json_file(const std::string& path);

}  // namespace seatfe::io
