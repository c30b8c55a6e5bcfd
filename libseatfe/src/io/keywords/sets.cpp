// Node, part and segment sets (lists, ranges, unions and general sets; set_definitions.hpp
// resolves them at the end of the read).
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

// A set's first card (SID ...) and the definition it opens; a second set of the same kind
// and id is refused.
detail::SetDefinition& Reader::open_set(Block& b, SetOf of) {
  const std::string title = take_title(b);
  need_cards(b, 1, "a card with SID");
  Card c(*b.cards[0], b.name, k8x10, {"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER", "ITS"});
  detail::SetDefinition d{of, c.integer_required(0), title, {}, b.cards[0]};
  for (const auto& o : set_defs)
    if (o.of == of && o.id == d.id)
      fail(b.cards[0], std::string("duplicate ") + (of == SetOf::Nodes ? "node" : "part") +
                           " set id " + id_str(d.id) + " (first at " + o.where->where() + ")");
  set_defs.push_back(std::move(d));
  return set_defs.back();
}

// The eight ids of each card after the first, zeros left out.
std::vector<Id> Reader::listed(const Block& b, const char* name) {
  std::vector<Id> ids;
  for (std::size_t k = 1; k < b.cards.size(); ++k) {
    std::vector<std::string> names;
    for (int q = 1; q <= 8; ++q) names.push_back(name + std::to_string(q));
    Card n(*b.cards[k], b.name, k8x10, names);
    for (int q = 0; q < 8; ++q)
      if (Id id = n.integer(q); id != 0) ids.push_back(id);
  }
  return ids;
}

// *SET_NODE[_LIST] and *SET_PART[_LIST]: SID; eight ids a card
void Reader::set_list(Block& b, SetOf of) {
  detail::SetDefinition& d = open_set(b, of);
  d.rules.push_back(
      {RuleKind::List, false, listed(b, of == SetOf::Nodes ? "NID" : "PID"), b.cards[0]});
}

// _LIST_GENERATE: SID; B1 E1 .. B4 E4, the ids from each B to its E
void Reader::set_generate(Block& b, SetOf of) {
  detail::SetDefinition& d = open_set(b, of);
  std::vector<Id> ids = listed(b, of == SetOf::Nodes ? "NB/NE" : "PB/PE");
  if (ids.size() % 2 != 0) fail(b.cards.back(), "*" + b.name + ": a range without its end");
  d.rules.push_back({RuleKind::Range, false, std::move(ids), b.cards[0]});
}

// _ADD: SID; DSID1 .. DSID8, other sets of the kind; a negative id closes a range of sets
void Reader::set_add(Block& b, SetOf of) {
  detail::SetDefinition& d = open_set(b, of);
  std::vector<Id> ids, given = listed(b, "DSID");
  for (std::size_t k = 0; k < given.size(); ++k) {
    if (given[k] > 0) {
      ids.push_back(given[k]);
      continue;
    }
    if (ids.empty() || ids.back() > -given[k])
      fail(b.cards[0], "*" + b.name + ": a negative id closes a range after a smaller set id");
    for (Id x = ids.back() + 1; x <= -given[k]; ++x)
      if (std::any_of(set_defs.begin(), set_defs.end(),
                      [&](const auto& o) { return o.of == of && o.id == x; }))
        ids.push_back(x);
  }
  d.rules.push_back({RuleKind::Sets, false, std::move(ids), b.cards[0]});
}

// _GENERAL: SID; OPTION E1 .. E7 (user-guide.md, "Sets"): ALL, NODE, PART, SET for node
// sets, ALL and PART for part sets, each with its D... removal
void Reader::set_general(Block& b, SetOf of) {
  detail::SetDefinition& d = open_set(b, of);
  for (std::size_t k = 1; k < b.cards.size(); ++k) {
    Card c(*b.cards[k], b.name, k8x10, {"OPTION", "E1", "E2", "E3", "E4", "E5", "E6", "E7"});
    std::string option = detail::upper(c.text(0));
    const bool remove = option.size() > 1 && option[0] == 'D';
    if (remove) option.erase(0, 1);
    detail::SetRule r{RuleKind::List, remove, {}, b.cards[k]};
    for (int q = 1; q < 8; ++q)
      if (Id id = c.integer(q); id != 0) r.ids.push_back(id);
    const bool nodes = of == SetOf::Nodes;
    if (option == "ALL" && !remove)
      r.kind = RuleKind::All;
    else if (option == "PART")
      r.kind = RuleKind::Parts;
    else if (option == "NODE" && nodes)
      r.kind = RuleKind::List;
    else if (option == "SET" && nodes)
      r.kind = RuleKind::Sets;
    else
      c.fail(0, "option '" + c.text(0) + "' is not supported (" +
                    (nodes ? "ALL, NODE, PART, SET, DNODE, DPART, DSET" : "ALL, PART, DPART") +
                    ")");
    d.rules.push_back(std::move(r));
  }
}

void Reader::set_segment(Block& b) {
  const std::string title = take_title(b);
  need_cards(b, 1, "a card with SID");
  Card c(*b.cards[0], b.name, k8x10, {"SID", "DA1", "DA2", "DA3", "DA4", "SOLVER"});
  RawSegmentSet set{c.integer_required(0), title, {}, {}, b.cards[0]};
  for (const auto& rs : segment_sets)
    if (rs.id == set.id)
      fail(b.cards[0],
           "duplicate segment set id " + id_str(set.id) + " (first at " + rs.head->where() + ")");
  for (std::size_t k = 1; k < b.cards.size(); ++k) {
    Card n(*b.cards[k], b.name, k8x10, {"N1", "N2", "N3", "N4", "A1", "A2", "A3", "A4"});
    std::array<Id, 4> seg{n.integer_required(0), n.integer_required(1), n.integer_required(2),
                          n.integer(3)};
    if (seg[3] == 0) seg[3] = seg[2];  // a triangle
    set.segments.push_back(seg);
    set.where.push_back(b.cards[k]);
  }
  if (set.segments.empty()) fail(b.head, "*SET_SEGMENT " + id_str(set.id) + " has no segments");
  segment_sets.push_back(std::move(set));
}

void write_node_sets(const Model& m, std::ostream& out) {
  for (const auto& s : m.node_sets) {
    out << (s.title.empty() ? "*SET_NODE_LIST\n" : "*SET_NODE_LIST_TITLE\n");
    if (!s.title.empty()) title_line(out, s.title);
    out << id(s.id) << "\n";
    for (std::size_t k = 0; k < s.nodes.size(); ++k)
      out << id(m.node_ids[s.nodes[k]]) << ((k % 8 == 7 || k + 1 == s.nodes.size()) ? "\n" : ",");
  }
}

void write_segment_sets(const Model& m, std::ostream& out) {
  for (const auto& ss : m.segment_sets) {
    out << (ss.title.empty() ? "*SET_SEGMENT\n" : "*SET_SEGMENT_TITLE\n");
    if (!ss.title.empty()) title_line(out, ss.title);
    out << id(ss.id) << "\n";
    for (const auto& seg : ss.segments)
      out << id(m.node_ids[seg[0]]) << "," << id(m.node_ids[seg[1]]) << ","
          << id(m.node_ids[seg[2]]) << "," << id(m.node_ids[seg[3]]) << "\n";
  }
}

void write_part_sets(const Model& m, std::ostream& out) {
  for (const auto& ps : m.part_sets) {
    out << (ps.title.empty() ? "*SET_PART_LIST\n" : "*SET_PART_LIST_TITLE\n");
    if (!ps.title.empty()) title_line(out, ps.title);
    out << id(ps.id) << "\n";
    for (std::size_t k = 0; k < ps.parts.size(); ++k)
      out << id(ps.parts[k]) << ((k % 8 == 7 || k + 1 == ps.parts.size()) ? "\n" : ",");
  }
}

std::vector<Keyword> sets_keywords() {
  return {
      {"SET_NODE", "as SET_NODE_LIST", true, false,
       [](Reader& rd, Block& b) { rd.set_list(b, SetOf::Nodes); }},
      {"SET_NODE_LIST", "SID; NID1..NID8", true, false,
       [](Reader& rd, Block& b) { rd.set_list(b, SetOf::Nodes); }},
      {"SET_NODE_LIST_GENERATE", "SID; B1 E1 .. B4 E4: the nodes with ids in each range", true,
       false, [](Reader& rd, Block& b) { rd.set_generate(b, SetOf::Nodes); }},
      {"SET_NODE_ADD", "SID; DSID1..DSID8 (a negative id closes a range of set ids)", true, false,
       [](Reader& rd, Block& b) { rd.set_add(b, SetOf::Nodes); }},
      {"SET_NODE_GENERAL",
       "SID; OPTION E1..E7, OPTION ALL, NODE, PART, SET, DNODE, DPART, "
       "DSET (BOX and the others refused)",
       true, false, [](Reader& rd, Block& b) { rd.set_general(b, SetOf::Nodes); }},
      {"SET_PART_LIST_GENERATE", "SID; B1 E1 .. B4 E4", true, false,
       [](Reader& rd, Block& b) { rd.set_generate(b, SetOf::Parts); }},
      {"SET_PART_ADD", "SID; DSID1..DSID8", true, false,
       [](Reader& rd, Block& b) { rd.set_add(b, SetOf::Parts); }},
      {"SET_PART_GENERAL", "SID; OPTION E1..E7, OPTION ALL, PART, DPART", true, false,
       [](Reader& rd, Block& b) { rd.set_general(b, SetOf::Parts); }},
      {"SET_SEGMENT", "SID; N1..N4 (triangles N4 = N3 or 0)", true, false,
       [](Reader& rd, Block& b) { rd.set_segment(b); }},
      {"SET_PART", "SID; PID1..PID8", true, false,
       [](Reader& rd, Block& b) { rd.set_list(b, SetOf::Parts); }},
      {"SET_PART_LIST", "as SET_PART", true, false,
       [](Reader& rd, Block& b) { rd.set_list(b, SetOf::Parts); }},
  };
}

}  // namespace seatfe::io::keywords
