// PNG images of pressure maps, written by libpng (its simplified write API: 8-bit RGB, deflate).
#include "seatfe/io/png_writer.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {

/// Blue-green-yellow-red ramp over [0, 1] (piecewise linear).
std::array<std::uint8_t, 3> ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::clamp(2.0 * t - 0.5, 0.0, 1.0) * (t < 0.75 ? 1.0 : 1.0);
  const double g = t < 0.75 ? std::clamp(2.0 * t, 0.0, 1.0) : std::clamp(4.0 * (1.0 - t), 0.0, 1.0);
  const double b = std::clamp(1.0 - 2.0 * t, 0.0, 1.0);
  return {static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * g),
          static_cast<std::uint8_t>(255 * b)};
}

}  // namespace

void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * height * 3)
    throw InputError(path, "PNG: the image size does not match its pixels");
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  // written to a temporary name and renamed: a failed write leaves the earlier file whole
  const std::string tmp = path + ".part";
  if (!png_image_write_to_file(&image, tmp.c_str(), 0, rgb.data(), 3 * width, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    std::remove(tmp.c_str());
    throw InputError(path, "cannot write the PNG file (" + why + ")");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path, "cannot write the PNG file (" + ec.message() + ")");
  }
}

namespace {
double peak_of(const measure::PressureMap& m) {
  double p = 0.0;
  for (double v : m.kpa) p = std::max(p, v);
  return p;
}

/// Paints `map` into the w-pixel-wide image from pixel column x0 (`scale` pixels per sensor).
void paint(std::vector<std::uint8_t>& rgb, int w, int x0, const measure::PressureMap& map,
           int scale, double peak, double threshold_kpa) {
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c) {
      const double v = map.at(r, c);
      if (v <= 0.0 || v < threshold_kpa) continue;
      const auto col = ramp(v / peak);
      for (int y = r * scale; y < (r + 1) * scale; ++y)
        for (int x = x0 + c * scale; x < x0 + (c + 1) * scale; ++x)
          for (int k = 0; k < 3; ++k) rgb[(std::size_t(y) * w + x) * 3 + k] = col[k];
    }
}
}  // namespace

void write_pressure_png(const std::string& path, const measure::PressureMap& map, int scale,
                        double max_kpa, double threshold_kpa) {
  if (map.rows <= 0 || map.cols <= 0) throw InputError(path, "PNG: empty pressure map");
  double peak = max_kpa > 0.0 ? max_kpa : peak_of(map);
  if (peak <= 0.0) peak = 1.0;
  const int w = map.cols * scale, h = map.rows * scale;
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3, 255);
  paint(rgb, w, 0, map, scale, peak, threshold_kpa);
  write_png(path, w, h, rgb);
}

void write_pressure_pair_png(const std::string& path, const measure::PressureMap& left,
                             const measure::PressureMap& right, int scale, double threshold_kpa) {
  if (left.rows <= 0 || left.cols <= 0 || right.rows <= 0 || right.cols <= 0)
    throw InputError(path, "PNG: empty pressure map");
  if (left.rows != right.rows)
    throw InputError(path, "PNG: the maps side by side differ in rows (" +
                               std::to_string(left.rows) + " and " + std::to_string(right.rows) +
                               ")");
  double peak = std::max(peak_of(left), peak_of(right));  // one colour scale for both
  if (peak <= 0.0) peak = 1.0;
  const int gap = 2 * scale;  // two sensors of white between them
  const int w = (left.cols + right.cols) * scale + gap, h = left.rows * scale;
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3, 255);
  paint(rgb, w, 0, left, scale, peak, threshold_kpa);
  paint(rgb, w, left.cols * scale + gap, right, scale, peak, threshold_kpa);
  write_png(path, w, h, rgb);
}

}  // namespace seatfe::io
