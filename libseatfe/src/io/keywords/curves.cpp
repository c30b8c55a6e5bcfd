// Load curves (*DEFINE_CURVE).
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

void Reader::define_curve(Block& b) {
  const std::string title = take_title(b);
  const std::size_t s = 0;
  need_cards(b, s + 2, "a card with LCID SIDR SFA SFO OFFA OFFO and at least one point");
  Card c(*b.cards[s], b.name, k8x10, {"LCID", "SIDR", "SFA", "SFO", "OFFA", "OFFO", "DATTYP"});
  Curve cv;
  cv.id = c.integer_required(0);
  cv.sidr = static_cast<int>(c.integer(1));
  if (cv.sidr < 0 || cv.sidr > 2) c.fail(1, "SIDR must be 0, 1 or 2");
  cv.sfa = c.real(2) == 0.0 ? 1.0 : c.real(2);
  cv.sfo = c.real(3) == 0.0 ? 1.0 : c.real(3);
  cv.offa = c.real(4);
  cv.offo = c.real(5);
  if (c.integer(6) != 0) c.fail(6, "DATTYP other than 0 is not supported");
  cv.title = title;
  for (std::size_t k = s + 1; k < b.cards.size(); ++k) {
    Card p(*b.cards[k], b.name, {20, 20}, {"A", "O"});
    const double a = p.real_required(0), o = p.real_required(1);
    if (!cv.a.empty() && !(a > cv.a.back()))
      fail(b.cards[k], "*DEFINE_CURVE " + id_str(cv.id) + ": abscissa " + p.text(0) +
                           " is not greater than the previous one (points out of order)");
    cv.a.push_back(a);
    cv.o.push_back(o);
  }
  if (curve_where.count(cv.id))
    fail(b.cards[s],
         "duplicate curve id " + id_str(cv.id) + " (first at " + curve_where[cv.id]->where() + ")");
  curve_where[cv.id] = b.cards[s];
  model.curves.push_back(std::move(cv));
}

void write_curves(const Model& m, std::ostream& out) {
  for (const auto& cv : m.curves) {
    out << (cv.title.empty() ? "*DEFINE_CURVE\n" : "*DEFINE_CURVE_TITLE\n");
    if (!cv.title.empty()) title_line(out, cv.title);
    out << id(cv.id) << "," << cv.sidr << "," << num(cv.sfa) << "," << num(cv.sfo) << ","
        << num(cv.offa) << "," << num(cv.offo) << "\n";
    for (std::size_t k = 0; k < cv.a.size(); ++k)
      out << num(cv.a[k]) << "," << num(cv.o[k]) << "\n";
  }
}

std::vector<Keyword> curves_keywords() {
  return {
      {"DEFINE_CURVE", "LCID SIDR SFA SFO OFFA OFFO; A1 O1 .. (2E20); DATTYP 0", true, false,
       [](Reader& rd, Block& b) { rd.define_curve(b); }},
  };
}

}  // namespace seatfe::io::keywords
