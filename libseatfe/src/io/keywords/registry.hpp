#pragma once
// The keyword registry: every keyword the reader knows, by name, with its reading, the cards it
// reads and what it refuses (the user guide's table and `seatfe solve --keywords`), and whether
// it takes the _TITLE or _ID option. Each family's file lists its keywords; registry.cpp joins
// them.
#include <ostream>
#include <string>
#include <vector>

#include "seatfe/mesh/model.hpp"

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

/// The writers of the families, in the order keyword_writer.cpp writes a deck: each composes
/// its cards as comma-separated fields (card_writer.hpp).
void write_deck_head(const Model& m, std::ostream& out);
void write_controls(const Model& m, std::ostream& out);
void write_curves(const Model& m, std::ostream& out);
void write_materials(const Model& m, std::ostream& out);
void write_sections(const Model& m, std::ostream& out);
void write_parts(const Model& m, std::ostream& out);
void write_nodes(const Model& m, std::ostream& out);
void write_solids(const Model& m, std::ostream& out);
void write_node_sets(const Model& m, std::ostream& out);
void write_boundaries_and_loads(const Model& m, std::ostream& out);
void write_shells(const Model& m, std::ostream& out);
void write_beams(const Model& m, std::ostream& out);
void write_rigid_motions(const Model& m, std::ostream& out);
void write_cavities(const Model& m, std::ostream& out);
void write_rigid_constraints(const Model& m, std::ostream& out);
void write_initial_velocities(const Model& m, std::ostream& out);
void write_control_contact(const Model& m, std::ostream& out);
void write_segment_sets(const Model& m, std::ostream& out);
void write_part_sets(const Model& m, std::ostream& out);
void write_contacts(const Model& m, std::ostream& out);
void write_walls(const Model& m, std::ostream& out);
void write_deck_end(const Model& m, std::ostream& out);

/// Every keyword, in name order.
const std::vector<Keyword>& registry();
/// The keyword of that name, or nullptr.
const Keyword* find(const std::string& name);

}  // namespace seatfe::io::keywords
