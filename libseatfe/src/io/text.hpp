#pragma once
// Small text helpers shared by the io readers (internal).
#include <string>

namespace seatfe::io::detail {

/// s without leading and trailing characters from `chars`.
inline std::string trim(const std::string& s, const char* chars = " \t\r") {
  const auto a = s.find_first_not_of(chars);
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(chars) - a + 1);
}

}  // namespace seatfe::io::detail
