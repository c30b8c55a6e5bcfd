#pragma once
// What the keyword writer's families share: numbers and ids as fields, the cards written as
// they are (titles, headings). The families compose cards as comma-separated fields;
// keyword_writer.cpp lays them out in the long format.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>
#include <string>

#include "seatfe/core/types.hpp"

namespace seatfe::io::keywords {

// The shortest text that reads back to the same double within a 20-column field of the long
// format; the closest one that fits when none does (14 significant digits at least).
inline std::string num(double v) {
  char buf[40], fit[40] = "0";
  for (int p = 1; p <= 17; ++p) {
    const int n = std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (n > 20) break;
    std::memcpy(fit, buf, static_cast<std::size_t>(n) + 1);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return fit;
}
// Marks a card whose text is written as it is (titles, headings), not laid out in fields.
constexpr char kRaw = '\x01';
inline std::string id(Id v) { return std::to_string(v); }
// A title card, written as it is.
inline void title_line(std::ostream& out, const std::string& t) { out << kRaw << t << "\n"; }
// An ID card: the id in field 1, the heading in the rest of the card.
inline void id_card(std::ostream& out, Id v, const std::string& heading) {
  const std::string f = std::to_string(v);
  out << kRaw << std::string(20 - std::min<std::size_t>(f.size(), 20), ' ') << f << heading << "\n";
}

}  // namespace seatfe::io::keywords
