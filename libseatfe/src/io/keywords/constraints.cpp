// Constraints between bodies: extra nodes of rigid bodies, merged rigid bodies, and the
// fluid cavities of *AIRBAG_LINEAR_FLUID.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

void Reader::extra_nodes(Block& b, bool by_set) {
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10, {"PID", by_set ? "NSID" : "NID"});
    raw_extra.push_back({c.integer_required(0), c.integer_required(1), by_set, l});
  }
}

// *AIRBAG_LINEAR_FLUID[_ID]: card 1 SID SIDTYP ...; card 2 BULK RO LCINT LCOUTT LCOUTP ...
void Reader::airbag_linear_fluid(Block& b, bool with_id) {
  std::size_t k = 0;
  Cavity cv;
  cv.id = static_cast<Id>(cavities.size() + 1);
  if (with_id) {
    need_cards(b, 1, "the ID card");
    Card c(*b.cards[0], b.name, {10, 70}, {"ID", "TITLE"});
    cv.id = c.integer_required(0);
    k = 1;
  }
  need_cards(b, k + 2, "cards 1 and 2 (SID ...; BULK ...)");
  Card c1(*b.cards[k], b.name, k8x10,
          {"SID", "SIDTYP", "RBID", "VSCA", "PSCA", "VINI", "MWD", "SPSF"});
  cv.segment_set = c1.integer_required(0);
  if (c1.integer(1) != 0)
    c1.fail(1, "SIDTYP " + id_str(c1.integer(1)) + " not supported (0: segment set)");
  if (c1.integer(2) != 0) c1.fail(2, "user-defined control (RBID) not supported");
  Card c2(*b.cards[k + 1], b.name, k8x10,
          {"BULK", "RO", "LCINT", "LCOUTT", "LCOUTP", "LCFIT", "LCBULK", "LCID"});
  cv.bulk = c2.real_required(0);
  if (!(cv.bulk > 0.0)) c2.fail(0, "must be > 0");
  for (int q = 2; q <= 6; ++q)
    if (c2.integer(q) != 0) c2.fail(q, "mass flow and bulk curves are not supported (must be 0)");
  cavities.emplace_back(cv, b.head);
}

void Reader::constrained_rigid_bodies(Block& b) {
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10, {"PIDM", "PIDS", "IFLAG"});
    if (c.integer(2) != 0) c.fail(2, "IFLAG 1 (merged inertia given) is not supported");
    raw_merges.push_back({{c.integer_required(0), c.integer_required(1)}, l});
  }
}

void write_cavities(const Model& m, std::ostream& out) {
  for (const auto& cv : m.cavities) {
    out << "*AIRBAG_LINEAR_FLUID_ID\n";
    id_card(out, cv.id, "");
    out << id(cv.segment_set) << ",0\n" << num(cv.bulk) << "\n";
  }
}

void write_rigid_constraints(const Model& m, std::ostream& out) {
  if (!m.merged_rigid_bodies.empty()) out << "*CONSTRAINED_RIGID_BODIES\n";
  for (const auto& mr : m.merged_rigid_bodies) out << id(mr.master) << "," << id(mr.slave) << "\n";
  for (const auto& en : m.extra_nodes) {
    if (en.set_id) {
      out << "*CONSTRAINED_EXTRA_NODES_SET\n" << id(en.part_id) << "," << id(en.set_id) << "\n";
    } else {
      out << "*CONSTRAINED_EXTRA_NODES_NODE\n";
      for (int n : en.nodes) out << id(en.part_id) << "," << id(m.node_ids[n]) << "\n";
    }
  }
}

std::vector<Keyword> constraints_keywords() {
  return {
      {"CONSTRAINED_EXTRA_NODES_NODE", "PID NID", false, false,
       [](Reader& rd, Block& b) { rd.extra_nodes(b, false); }},
      {"CONSTRAINED_RIGID_BODIES", "PIDL PIDC (IFLAG 1 refused)", false, false,
       [](Reader& rd, Block& b) { rd.constrained_rigid_bodies(b); }},
      {"AIRBAG_LINEAR_FLUID", "SID SIDTYP (0); BULK (mass flow curves refused)", false, false,
       [](Reader& rd, Block& b) { rd.airbag_linear_fluid(b, false); }},
      {"AIRBAG_LINEAR_FLUID_ID", "ID; then as AIRBAG_LINEAR_FLUID", false, false,
       [](Reader& rd, Block& b) { rd.airbag_linear_fluid(b, true); }},
      {"CONSTRAINED_EXTRA_NODES_SET", "PID NSID", false, false,
       [](Reader& rd, Block& b) { rd.extra_nodes(b, true); }},
  };
}

}  // namespace seatfe::io::keywords
