#pragma once
// Foam curve files (data/foam/*.csv): `#` header lines with `status:` and `source:`, then
// `strain,stress_kPa` rows (data/foam/README.md).
#include <string>

#include "seatfe/mesh/curve.hpp"

namespace seatfe::io {

struct FoamCurveFile {
  Curve curve;         ///< abscissa nominal strain, ordinate nominal stress in MPa
  std::string status;  ///< "measured" or "estimated"
  std::string source;
  std::string path;
};

/// Reads a foam curve; throws InputError naming the file and line of a bad row, a missing
/// header or a strain that does not increase.
FoamCurveFile read_foam_curve(const std::string& path, Id curve_id = 1);

}  // namespace seatfe::io
