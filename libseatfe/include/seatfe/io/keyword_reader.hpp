#pragma once
// LS-DYNA keyword deck reader (docs/user-guide.md, "Card formats" to "Supported keywords"):
// the manual's standard, I10, long and free layouts, *PARAMETER, *INCLUDE and its search path,
// the keywords of keyword_catalogue(), unit systems. Every error names the file, the line and
// the keyword; a keyword that is not read is refused by name, or skipped and listed.
#include <string>
#include <vector>

#include "seatfe/mesh/model.hpp"

namespace seatfe::io {

struct ReadOptions {
  /// When false (default), an unsupported keyword stops the read with an InputError. When true,
  /// it is skipped and listed in Model::skipped.
  bool skip_unsupported = false;
  /// When given, each skipped keyword is also appended here as it is met, so that a caller
  /// can list them even when a later error stops the read.
  std::vector<SkippedKeyword>* skipped = nullptr;
  /// The deck's unit system (io::unit_systems(), e.g. "mm-ms-kg-kN"); the model is converted
  /// into mm, s, t, N, MPa on reading. Empty: the deck is in those already.
  std::string units;
};

/// Reads a deck from a file. Throws seatfe::InputError.
Model read_keyword_file(const std::string& path, const ReadOptions& options = {});
/// Reads a deck held in memory; `name` is used in messages and to resolve *INCLUDE paths.
Model read_keyword_string(const std::string& text, const std::string& name = "<string>",
                          const ReadOptions& options = {});
/// The keywords the reader (and its include loader) supports, in name order, for --help.
const char* const* supported_keywords();

/// One keyword of the catalogue: the cards it reads and what it refuses.
struct KeywordEntry {
  std::string keyword;   ///< without '*'
  std::string cards;     ///< the fields read, the manual's names, and what is refused
  bool title = false;    ///< takes the _TITLE option
  bool refused = false;  ///< a keyword (or family, ending in "_*") refused with its reason
};
/// Every keyword the reader and the include loader know, in name order.
std::vector<KeywordEntry> keyword_catalogue();
/// Why a keyword the reader does not read is refused, and what to use instead ("" when no
/// particular reason is recorded).
std::string refusal_reason(const std::string& keyword);

}  // namespace seatfe::io
