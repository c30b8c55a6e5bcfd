// The deck's own keywords: *KEYWORD, *TITLE and the parameters (*INCLUDE and *END are
// the include loader's, deck_loader.cpp; listed here for the catalogue).
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

// *PARAMETER: PRMR1 VAL1 ... PRMR4 VAL4; PRMR is the type (R, I or C) and the name
// (user-guide.md, "Parameters").
void Reader::parameter(Block& b) {
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10, {"PRMR1", "VAL1", "PRMR2", "VAL2", "PRMR3", "VAL3", "PRMR4", "VAL4"});
    for (int k = 0; k + 1 < 8; k += 2) {
      if (c.blank(k)) continue;
      const std::string f = c.text(k);
      const char type = static_cast<char>(std::toupper(static_cast<unsigned char>(f[0])));
      const std::string name = detail::upper(detail::trim(f.substr(1)));
      if (type == 'R')
        define_parameter(name, number_text(c.real_required(k + 1)), l);
      else if (type == 'I')
        define_parameter(name, std::to_string(c.integer_required(k + 1)), l);
      else if (type == 'C')
        define_parameter(name, c.text(k + 1), l);
      else
        c.fail(k, "'" + f + "': the first character is the type, R, I or C");
    }
  }
}

// *PARAMETER_EXPRESSION: PRMR (A10) and EXPRESSION (A70), one per card.
void Reader::parameter_expression(Block& b) {
  for (const Line* l : b.cards) {
    const std::string& s = l->text;
    const std::size_t w = static_cast<std::size_t>(detail::field_width(10, l->format));
    const std::size_t comma = s.find(',');
    const bool free = comma != std::string::npos && comma < w;
    const std::string f = detail::trim(s.substr(0, free ? comma : w));
    const std::string expr =
        s.size() > (free ? comma + 1 : w) ? s.substr(free ? comma + 1 : w) : "";
    if (f.empty()) fail(l, "*PARAMETER_EXPRESSION field 1 (PRMR): missing");
    const char type = static_cast<char>(std::toupper(static_cast<unsigned char>(f[0])));
    if (type != 'R' && type != 'I')
      fail(l, "*PARAMETER_EXPRESSION field 1 (PRMR): '" + f + "': the type must be R or I");
    double v = 0.0;
    try {
      v = detail::evaluate_expression(expr, params);
    } catch (const std::invalid_argument& e) {
      fail(l, std::string("*PARAMETER_EXPRESSION field 2 (EXPRESSION): ") + e.what());
    }
    const std::string name = detail::upper(detail::trim(f.substr(1)));
    if (type == 'I' && !(std::abs(v) < 9e18))
      fail(l, "*PARAMETER_EXPRESSION: integer " + name + " out of range");
    define_parameter(
        name, type == 'I' ? std::to_string(static_cast<Id>(std::llround(v))) : number_text(v), l);
  }
}

void write_deck_head(const Model& m, std::ostream& out) {
  out << "*KEYWORD LONG=Y\n";
  out << "$ written by seatfe in the long format (fields of 20 columns)\n";
  if (!m.title.empty()) out << "*TITLE\n" << kRaw << m.title << "\n";
}

void write_deck_end(const Model&, std::ostream& out) { out << "*END\n"; }

std::vector<Keyword> deck_keywords() {
  return {
      {"KEYWORD", "LONG=Y (long layout), I10=Y; a memory size is ignored", false, false,
       [](Reader&, Block&) {}},
      {"TITLE", "the title card", false, false,
       [](Reader& rd, Block& b) {
         if (!b.all_cards.empty()) rd.model.title = trimmed(b.all_cards[0]->text);
       }},
      {"INCLUDE", "FILENAME, one a card (continued with ' +'); suffix + % - sets the layout", false,
       false, nullptr},  // read by the include loader
      {"INCLUDE_PATH", "one folder per card, searched after the including file's folder", false,
       false, nullptr},  // read by the include loader
      {"INCLUDE_PATH_RELATIVE", "folders relative to the master deck's folder", false, false,
       nullptr},                                                 // read by the include loader
      {"END", "ends the file it is in", false, false, nullptr},  // read by the include loader
      {"PARAMETER", "PRMR1 VAL1 .. PRMR4 VAL4, types R, I, C; `&name` and `-&name` in any field",
       false, false, [](Reader& rd, Block& b) { rd.parameter(b); }},
      {"PARAMETER_EXPRESSION", "PRMR EXPRESSION (+ - * / ** ( ), sin .. max, earlier names)", false,
       false, [](Reader& rd, Block& b) { rd.parameter_expression(b); }},
  };
}

}  // namespace seatfe::io::keywords
