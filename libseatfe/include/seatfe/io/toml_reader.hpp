#pragma once
// TOML v1.0.0 files (scenarios, sweep plans, the calibration; docs/user-guide.md "Scenario
// files") as the values seatfe uses, by dotted key: strings, finite numbers, booleans and arrays
// of numbers. Every value remembers its line for messages.
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace seatfe::io {

struct TomlValue {
  std::variant<std::string, double, bool, std::vector<double>> v;
  int line = 0;
};

/// Values by dotted key ("seat.spa_deg"), in a sorted map.
struct TomlDocument {
  std::string source;
  std::map<std::string, TomlValue> values;

  bool has(const std::string& key) const { return values.count(key) != 0; }
  /// "source:line" of the key, or the source alone when the key is absent (for messages).
  std::string where(const std::string& key) const;
  /// Typed access; InputError naming source:line, the key and what was expected.
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  /// Throws InputError naming the first key (with its line) that is not in `known`.
  void only(const std::vector<std::string>& known) const;
};

TomlDocument parse_toml(const std::string& text, const std::string& source);
TomlDocument read_toml_file(const std::string& path);

}  // namespace seatfe::io
