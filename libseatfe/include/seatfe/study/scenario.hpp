#pragma once
// Scenario files (data/scenarios/*.toml, docs/user-guide.md "Scenario files"): the seat, the
// subject, the solver and where results go, for one seating configuration.
#include <string>
#include <utility>
#include <vector>

#include "seatfe/generate/seat.hpp"

namespace seatfe::study {

struct Scenario {
  std::string name;  ///< the configuration name, e.g. "SPA10" (compared with that measurement)
  std::string path;
  generate::SeatSpec seat;  ///< with both cushions' foam curves loaded
  std::string foam_path, foam_status;
  double stature_m = 1.74, mass_kg = 80.0;
  /// [subject.dimensions] NAME_mm = value: measured dimensions replacing the scaled ones
  /// (generate::set_dimension; names from generate::body_dimensions()), in file order of keys
  std::vector<std::pair<std::string, double>> dimensions;
  /// No seat.foot_support.x_mm / z_mm: placed under the body's soles; no seat.pan_length_mm:
  /// the front edge 40 mm behind the knee hollow (generate::seat_for_body).
  bool foot_support_from_body = true, pan_length_from_body = true;
  /// "quasi-static": the static equilibrium, an explicit settle then Newton's method from it;
  /// "explicit": the settle only; "implicit-only": the quasi-static load path from the
  /// release (study.md ST-2)
  std::string method = "quasi-static";
  std::string out_dir;  ///< default out/NAME
};

/// Reads a scenario; the foam path is relative to the scenario file's folder. Throws
/// InputError naming the file, line and key: unknown keys, wrong types, an unknown solver
/// method, an unknown or impossible body dimension, a foam file that cannot be read, seat
/// parameters the builder refuses.
Scenario read_scenario(const std::string& path);

}  // namespace seatfe::study
