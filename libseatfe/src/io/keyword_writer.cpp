#include "seatfe/io/keyword_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>

#include "io/keywords/card_writer.hpp"
#include "io/keywords/registry.hpp"
#include "seatfe/core/error.hpp"

namespace seatfe::io {

using keywords::kRaw;

namespace {
// Lays out the cards composed as comma-separated fields in the manual's long format: every
// field 20 columns, right-justified (user-guide.md, "Card formats").
void layout_long(const std::string& composed, std::ostream& out) {
  std::istringstream in(composed);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == kRaw) {
      out << line.substr(1) << "\n";
      continue;
    }
    if (line.empty() || line[0] == '*' || line[0] == '$') {
      out << line << "\n";
      continue;
    }
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) {
      if (f.size() > 20) throw InputError("", "a field of '" + line + "' is wider than 20 columns");
      out << std::string(20 - f.size(), ' ') << f;
    }
    out << "\n";
  }
}

// Every family's cards (keywords/) in one fixed order, so that the same model always gives the
// same deck (the reader takes the keywords in any order).
void compose(const Model& m, std::ostream& out) {
  keywords::write_deck_head(m, out);
  keywords::write_controls(m, out);
  keywords::write_curves(m, out);
  keywords::write_materials(m, out);
  keywords::write_sections(m, out);
  keywords::write_parts(m, out);
  keywords::write_nodes(m, out);
  keywords::write_solids(m, out);
  keywords::write_node_sets(m, out);
  keywords::write_boundaries_and_loads(m, out);
  keywords::write_shells(m, out);
  keywords::write_beams(m, out);
  keywords::write_rigid_motions(m, out);
  keywords::write_cavities(m, out);
  keywords::write_rigid_constraints(m, out);
  keywords::write_initial_velocities(m, out);
  keywords::write_control_contact(m, out);
  keywords::write_segment_sets(m, out);
  keywords::write_part_sets(m, out);
  keywords::write_contacts(m, out);
  keywords::write_walls(m, out);
  keywords::write_deck_end(m, out);
}
}  // namespace

void write_keyword(const Model& m, std::ostream& out) {
  std::ostringstream composed;
  compose(m, composed);
  layout_long(composed.str(), out);
}

std::string write_keyword_string(const Model& model) {
  std::ostringstream s;
  write_keyword(model, s);
  return s.str();
}

void write_keyword_file(const Model& model, const std::string& path) {
  const std::string text = write_keyword_string(model);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "cannot open the file for writing");
  out << text;
  if (!out) throw InputError(path, "write failed");
}

}  // namespace seatfe::io
