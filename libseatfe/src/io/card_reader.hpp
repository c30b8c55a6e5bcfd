#pragma once
// Private: lines of a deck with their origin, *INCLUDE expanded; field extraction from cards.
#include <string>
#include <vector>

#include "seatfe/core/types.hpp"

namespace seatfe::io::detail {

struct Line {
  std::string text;
  std::string file;
  int number = 0;
  std::string where() const { return file + ":" + std::to_string(number); }
};

/// Reads `path` (or `text` when given) into lines, dropping comments ($) and expanding
/// *INCLUDE recursively. Stops at *END of the top-level file. Throws InputError.
std::vector<Line> load_lines(const std::string& path, const std::string* text);

/// Splits a card into fields: comma-separated when it holds a comma, else fixed widths.
class Card {
 public:
  Card(const Line& line, const std::string& keyword, std::vector<int> widths,
       std::vector<std::string> names);
  bool blank(int k) const;
  double real(int k, double def = 0.0) const;
  Id integer(int k, Id def = 0) const;
  /// A field that must be present.
  double real_required(int k) const;
  Id integer_required(int k) const;
  std::string text(int k) const;
  std::size_t size() const { return fields_.size(); }
  const Line& line() const { return *line_; }
  [[noreturn]] void fail(int k, const std::string& what) const;

 private:
  const Line* line_;
  std::string keyword_;
  std::vector<std::string> fields_;
  std::vector<std::string> names_;
};

}  // namespace seatfe::io::detail
