// PNG writer (W3C PNG specification, 2nd ed.: signature, IHDR, IDAT with a zlib stream of
// stored deflate blocks (RFC 1950, 1951), IEND; CRC-32 per chunk).
#include "seatfe/io/png_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {

void put32(std::vector<std::uint8_t>& o, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) o.push_back(static_cast<std::uint8_t>(v >> s));
}

void chunk(std::ofstream& f, const char* type, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> c(type, type + 4);
  c.insert(c.end(), data.begin(), data.end());
  std::vector<std::uint8_t> head;
  put32(head, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> tail;
  put32(tail, crc32(c.data(), c.size()));
  f.write(reinterpret_cast<const char*>(head.data()), 4);
  f.write(reinterpret_cast<const char*>(c.data()), static_cast<std::streamsize>(c.size()));
  f.write(reinterpret_cast<const char*>(tail.data()), 4);
}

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

std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * height * 3)
    throw InputError(path, "PNG: the image size does not match its pixels");
  // raw scanlines, filter type 0 each
  std::vector<std::uint8_t> raw;
  raw.reserve(std::size_t(height) * (1 + 3 * width));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + std::ptrdiff_t(y) * 3 * width,
               rgb.begin() + std::ptrdiff_t(y + 1) * 3 * width);
  }
  // zlib: CMF 0x78, FLG 0x01 (no dictionary, check bits), stored blocks of <= 65535 bytes
  std::vector<std::uint8_t> z{0x78, 0x01};
  for (std::size_t p = 0; p < raw.size() || p == 0;) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - p);
    const bool last = p + n == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(static_cast<std::uint8_t>(n & 0xff));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n & 0xff));
    z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(p), raw.begin() + std::ptrdiff_t(p + n));
    p += n;
    if (last) break;
  }
  std::uint32_t a = 1, b = 0;  // Adler-32 (RFC 1950)
  for (std::uint8_t c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  put32(z, (b << 16) | a);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open the PNG file for writing");
  const std::uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  f.write(reinterpret_cast<const char*>(sig), 8);
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit, RGB, deflate, filter 0, no interlace
  chunk(f, "IHDR", ihdr);
  chunk(f, "IDAT", z);
  chunk(f, "IEND", {});
  if (!f) throw InputError(path, "write failed");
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
