// Nodes and elements: *NODE, *ELEMENT_SOLID, *ELEMENT_SHELL, *ELEMENT_BEAM.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

void Reader::node(Block& b) {
  static const std::vector<int> w{8, 16, 16, 16, 8, 8};
  static const std::vector<std::string> n{"NID", "X", "Y", "Z", "TC", "RC"};
  for (const Line* l : b.cards) {
    Card c(*l, b.name, w, n);
    const Id id = c.integer_required(0);
    node_ids.push_back(id);
    node_where.push_back(l);
    model.coords.emplace_back(c.real(1), c.real(2), c.real(3));
    const Id tc = c.integer(4);
    if (tc < 0 || tc > 7) c.fail(4, "translational constraint code must be 0..7");
    if (tc) {
      spcs.push_back({0, id, constraint_code(static_cast<int>(tc)), l});
    }
  }
}

void Reader::element_solid(Block& b) {
  static const std::vector<std::string> names{"EID", "PID", "N1", "N2", "N3",
                                              "N4",  "N5",  "N6", "N7", "N8"};
  for (std::size_t k = 0; k < b.cards.size(); ++k) {
    const Line* l = b.cards[k];
    Card c(*l, b.name, k10x8, names);
    RawElement e{c.integer_required(0), c.integer_required(1), {}, 0, l};
    int first = 2;
    const Card* nodes = &c;
    Card c2 = c;
    if (c.size() <= 2 || (c.blank(2) && c.blank(3))) {  // two-card format: nodes next line
      if (k + 1 >= b.cards.size())
        c.fail(2, "missing nodes (the card is truncated and no node card follows)");
      c2 = Card(*b.cards[++k], b.name, k10x8,
                {"N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8", "N9", "N10"});
      nodes = &c2;
      first = 0;
    }
    for (int q = 0; q < 8; ++q) e.n[q] = nodes->integer(first + q);
    for (int q = 0; q < 4; ++q)
      if (e.n[q] == 0) nodes->fail(first + q, "missing node (a solid needs at least 4 nodes)");
    const bool tail_zero = e.n[4] == 0 && e.n[5] == 0 && e.n[6] == 0 && e.n[7] == 0;
    const bool tail_n4 =
        e.n[4] == e.n[3] && e.n[5] == e.n[3] && e.n[6] == e.n[3] && e.n[7] == e.n[3];
    if (tail_zero || tail_n4) {
      e.nn = 4;
    } else if (std::all_of(e.n.begin() + 4, e.n.end(), [](Id x) { return x != 0; })) {
      e.nn = 8;
      std::array<Id, 8> s = e.n;
      std::sort(s.begin(), s.end());
      if (std::adjacent_find(s.begin(), s.end()) != s.end())
        fail(l, "*ELEMENT_SOLID element " + id_str(e.id) +
                    ": degenerate hexahedron (wedge or pyramid) is not supported; use tet4 "
                    "(N5..N8 = N4) or hex8");
    } else {
      fail(l, "*ELEMENT_SOLID element " + id_str(e.id) +
                  ": nodes N5..N8 must all be given (hex8) or all be 0 or N4 (tet4)");
    }
    elements.push_back(e);
  }
}

// *ELEMENT_SHELL: EID PID N1 N2 N3 N4 (N4 = 0 or N3: a triangle)
void Reader::element_shell(Block& b) {
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k10x8, {"EID", "PID", "N1", "N2", "N3", "N4", "N5", "N6", "N7", "N8"});
    RawShell r{c.integer_required(0), c.integer_required(1), {}, l};
    for (int q = 0; q < 4; ++q) r.n[q] = c.integer(2 + q);
    for (int q = 0; q < 3; ++q)
      if (r.n[q] == 0) c.fail(2 + q, "missing node (a shell needs at least 3 nodes)");
    if (c.integer(6) != 0 || c.integer(7) != 0)
      c.fail(6, "higher-order shells (N5..N8) are not supported");
    raw_shells.push_back(r);
  }
}

void Reader::element_beam(Block& b) {
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k10x8,
           {"EID", "PID", "N1", "N2", "N3", "RT1", "RR1", "RT2", "RR2", "LOCAL"});
    raw_beams.push_back({c.integer_required(0), c.integer_required(1), c.integer_required(2),
                         c.integer_required(3), l});
  }
}

void write_nodes(const Model& m, std::ostream& out) {
  out << "*NODE\n";
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    out << id(m.node_ids[i]) << "," << num(m.coords[i].x()) << "," << num(m.coords[i].y()) << ","
        << num(m.coords[i].z()) << "\n";
}

void write_solids(const Model& m, std::ostream& out) {
  out << "*ELEMENT_SOLID\n";
  for (const auto& b : m.blocks) {
    const int npe = nodes_per_element(b.type);
    for (std::size_t e = 0; e < b.size(); ++e) {
      out << id(b.element_ids[e]) << "," << id(b.part_id);
      for (int q = 0; q < 8; ++q)
        out << "," << id(m.node_ids[b.connectivity[e * npe + std::min(q, npe - 1)]]);
      out << "\n";
    }
  }
}

void write_shells(const Model& m, std::ostream& out) {
  if (!m.shells.empty()) out << "*ELEMENT_SHELL\n";
  for (const auto& se : m.shells) {
    out << id(se.id) << "," << id(se.part_id);
    for (int q = 0; q < 4; ++q) out << "," << id(q < se.nn ? m.node_ids[se.nodes[q]] : 0);
    out << "\n";
  }
}

void write_beams(const Model& m, std::ostream& out) {
  if (!m.beams.empty()) out << "*ELEMENT_BEAM\n";
  for (const auto& be : m.beams)
    out << id(be.id) << "," << id(be.part_id) << "," << id(m.node_ids[be.n1]) << ","
        << id(m.node_ids[be.n2]) << "\n";
}

std::vector<Keyword> nodes_elements_keywords() {
  return {
      {"NODE", "NID X Y Z TC RC (I8 3E16 2I8); RC is not used", false, false,
       [](Reader& rd, Block& b) { rd.node(b); }},
      {"ELEMENT_SOLID",
       "EID PID N1..N8 on one card, or EID PID then N1..N10 (I8); tet4 (N5..N8 "
       "= N4 or 0) and hex8; wedges and pyramids refused",
       false, false, [](Reader& rd, Block& b) { rd.element_solid(b); }},
      {"ELEMENT_SHELL", "EID PID N1..N4 (I8); triangles (N4 = N3 or 0); N5..N8 refused", false,
       false, [](Reader& rd, Block& b) { rd.element_shell(b); }},
      {"ELEMENT_BEAM", "EID PID N1 N2 (I8): a 6-DOF joint between two rigid bodies", false, false,
       [](Reader& rd, Block& b) { rd.element_beam(b); }},
  };
}

}  // namespace seatfe::io::keywords
