#pragma once
// Numbers in the commands' option values (options.hpp's checks, --dim, --foot): finite and the
// whole of the text.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace seatfe::cli {

/// `text` as a finite number when all of it is one.
inline std::optional<double> finite_number(const std::string& text) {
  char* end = nullptr;
  const double d = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(d)) return std::nullopt;
  return d;
}

/// `text` as a finite number, the whole of it; else std::invalid_argument "CONTEXT: expected a
/// number, got 'TEXT'".
inline double whole_number(const std::string& text, const std::string& context) {
  const auto d = finite_number(text);
  if (!d) throw std::invalid_argument(context + ": expected a number, got '" + text + "'");
  return *d;
}

}  // namespace seatfe::cli
