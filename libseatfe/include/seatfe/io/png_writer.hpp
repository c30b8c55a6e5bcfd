#pragma once
// PNG images of pressure maps (8-bit RGB, by libpng). docs/user-guide.md "Outputs".
#include <cstdint>
#include <string>
#include <vector>

#include "seatfe/measure/pressure_map.hpp"

namespace seatfe::io {

/// Writes an 8-bit RGB image (rgb: 3 bytes per pixel, rows top to bottom). Throws InputError
/// naming the file when it cannot be written.
void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb);

/// A pressure map as an image: `scale` pixels per sensor, row 0 at the top, columns left to
/// right as the map stores them; colour from 0 (white) through blue, green, yellow to red at
/// `max_kpa` (0: the map's peak); cells below `threshold_kpa` white.
void write_pressure_png(const std::string& path, const measure::PressureMap& map, int scale = 8,
                        double max_kpa = 0.0, double threshold_kpa = 0.0);

/// Two maps of the same number of rows side by side (a simulated and a recorded one), two
/// sensors of white between them, one colour scale up to the larger of the two peaks.
void write_pressure_pair_png(const std::string& path, const measure::PressureMap& left,
                             const measure::PressureMap& right, int scale = 8,
                             double threshold_kpa = 0.0);

}  // namespace seatfe::io
