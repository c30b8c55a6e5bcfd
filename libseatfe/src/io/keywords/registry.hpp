#pragma once
// The keyword registry: every keyword the reader knows, by name, with its reading, the cards it
// reads and what it refuses (the user guide's table and `seatfe solve --keywords`), and whether
// it takes the _TITLE or _ID option. Each family's file lists its keywords; registry.cpp joins
// them.
#include <string>
#include <vector>

namespace seatfe::io::keywords {

struct Reader;
struct Block;

struct Keyword {
  std::string name;    ///< without '*' and options
  std::string cards;   ///< the fields read (the manual's names) and what is refused
  bool title = false;  ///< takes _TITLE: a title card first
  bool id = false;     ///< takes _ID: an ID HEADING card first
  void (*read)(Reader&, Block&) = nullptr;  ///< nullptr: read by the include loader
};

std::vector<Keyword> deck_keywords();
std::vector<Keyword> controls_keywords();
std::vector<Keyword> curves_keywords();
std::vector<Keyword> materials_keywords();
std::vector<Keyword> parts_sections_keywords();
std::vector<Keyword> nodes_elements_keywords();
std::vector<Keyword> sets_keywords();
std::vector<Keyword> boundaries_loads_keywords();
std::vector<Keyword> contacts_walls_keywords();
std::vector<Keyword> constraints_keywords();

/// Every keyword, in name order.
const std::vector<Keyword>& registry();
/// The keyword of that name, or nullptr.
const Keyword* find(const std::string& name);

}  // namespace seatfe::io::keywords
