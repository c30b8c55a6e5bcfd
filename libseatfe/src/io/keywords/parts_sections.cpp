// Parts and sections: *PART, *PART_INERTIA, *PART_CONTACT, *HOURGLASS, the solid, shell and
// beam sections.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

/// A part's PID SECID MID card under its heading.
Part Reader::part_card(const Line& card, const Line& heading, const char* keyword) {
  Card c(card, keyword, k8x10, {"PID", "SECID", "MID", "EOSID", "HGID", "GRAV", "ADPOPT", "TMID"});
  Part p{c.integer_required(0), trimmed(heading.text), c.integer_required(1), c.integer_required(2),
         std::nullopt};
  if (c.integer(3) != 0) c.fail(3, "equations of state are not supported");
  p.hourglass_id = c.integer(4);
  if (c.integer(5) != 0) c.fail(5, "part-only gravity (GRAV 1) is not supported; use *LOAD_BODY");
  if (c.integer(6) != 0) c.fail(6, "adaptive remeshing (ADPOPT) is not supported");
  if (c.integer(7) != 0) c.fail(7, "thermal materials (TMID) are not supported");
  return p;
}

/// Adds a part, refusing a second one with its id.
void Reader::add_part(const Part& p, const Line* where) {
  if (part_where.count(p.id))
    fail(where, "*PART: duplicate part id " + id_str(p.id) + " (first at " +
                    part_where[p.id]->where() + ")");
  part_where[p.id] = where;
  model.parts.push_back(p);
}

// *PART_CONTACT: heading; PID SECID MID ...; FS FD DC VC OPTT SFT SSF CPARM8. The part's own
// contact parameters are not used by the interfaces, so only a blank contact card is read.
void Reader::part_contact(Block& b) {
  const auto& cards = b.all_cards;
  // the last part's contact card may be blank, and blank cards at a keyword's end are cut
  if (cards.empty() || cards.size() % 3 == 1)
    fail(cards.empty() ? b.head : cards.back(),
         "*PART_CONTACT: expected a heading, PID SECID MID and FS FD DC ... (truncated keyword)");
  for (std::size_t k = 0; k < cards.size(); k += 3) {
    if (k + 2 < cards.size()) {
      Card cc(*cards[k + 2], "PART_CONTACT", k8x10,
              {"FS", "FD", "DC", "VC", "OPTT", "SFT", "SSF", "CPARM8"});
      for (int q = 0; q < 8; ++q)
        if (cc.real(q) != 0.0)
          cc.fail(q,
                  "part contact parameters are not honoured (interfaces take FS, FD, DC "
                  "from their *CONTACT card): leave the card blank");
    }
    add_part(part_card(*cards[k + 1], *cards[k], "PART_CONTACT"), cards[k + 1]);
  }
}

// *HOURGLASS: HGID IHQ QM IBQ Q1 Q2 QB VDC QW; the stiffness forms take QM (elements.md,
// EL-8); the viscous forms and the bulk viscosity coefficients are not available.
void Reader::hourglass(Block& b) {
  take_title(b);
  need_cards(b, 1, "a card with HGID IHQ QM");
  Card c(*b.cards[0], b.name, k8x10, {"HGID", "IHQ", "QM", "IBQ", "Q1", "Q2", "QB/VDC", "QW"});
  Hourglass h{c.integer_required(0), static_cast<int>(c.integer(1)), c.real(2, 0.1)};
  if (h.qm == 0.0) h.qm = 0.1;
  if (h.ihq != 0 && (h.ihq < 4 || h.ihq > 6))
    c.fail(1, "IHQ " + std::to_string(h.ihq) +
                  " is not available: seatfe's one-point hexahedra have the stiffness form "
                  "(IHQ 4, 5, 6; elements.md EL-8)");
  if (!(h.qm > 0.0 && h.qm <= 1.0)) c.fail(2, "QM must be in (0, 1]");
  const double q1 = c.real(4, 1.5), q2 = c.real(5, 0.06);
  if ((q1 != 1.5 && q1 != 0.0) || (q2 != 0.06 && q2 != 0.0))
    c.fail(q1 != 1.5 && q1 != 0.0 ? 4 : 5, "bulk viscosity coefficients are not used (blank)");
  for (const auto& o : model.hourglasses)
    if (o.id == h.id) fail(b.cards[0], "duplicate hourglass id " + id_str(h.id));
  model.hourglasses.push_back(h);
}

void Reader::part(Block& b) {
  const auto& cards = b.all_cards;
  if (cards.empty() || cards.size() % 2 != 0)
    fail(cards.empty() ? b.head : cards.back(),
         "*PART: expected a heading card and a card with PID SECID MID (truncated keyword)");
  for (std::size_t k = 0; k < cards.size(); k += 2)
    add_part(part_card(*cards[k + 1], *cards[k], "PART"), cards[k + 1]);
}

// *PART_INERTIA: heading; PID SECID MID ...; XC YC ZC TM IRCS NODEID; IXX IXY IXZ IYY IYZ
// IZZ; VTX VTY VTZ VRX VRY VRZ (rigid.md, RB-9)
void Reader::part_inertia(Block& b) {
  const auto& cards = b.all_cards;
  if (cards.empty() || cards.size() % 5 != 0)
    fail(cards.empty() ? b.head : cards.back(),
         "*PART_INERTIA: expected a heading and four cards (PID ...; XC YC ZC TM ...; IXX ... "
         "IZZ; VTX ... VRZ) per part (truncated keyword)");
  for (std::size_t k = 0; k < cards.size(); k += 5) {
    Part p = part_card(*cards[k + 1], *cards[k], "PART_INERTIA");
    Card c3(*cards[k + 2], "PART_INERTIA", k8x10, {"XC", "YC", "ZC", "TM", "IRCS", "NODEID"});
    GivenInertia gi;
    gi.xc = Vec3(c3.real(0), c3.real(1), c3.real(2));
    gi.mass = c3.real(3);
    if (!(gi.mass > 0.0)) c3.fail(3, "the mass TM must be > 0");
    if (c3.integer(4) != 0) c3.fail(4, "IRCS 1 (inertia in local axes) is not supported");
    if (c3.integer(5) != 0) c3.fail(5, "NODEID (centre at a node) is not supported: give XC YC ZC");
    Card c4(*cards[k + 3], "PART_INERTIA", k8x10, {"IXX", "IXY", "IXZ", "IYY", "IYZ", "IZZ"});
    gi.inertia << c4.real(0), c4.real(1), c4.real(2), c4.real(1), c4.real(3), c4.real(4),
        c4.real(2), c4.real(4), c4.real(5);
    if (Eigen::SelfAdjointEigenSolver<Mat3>(gi.inertia).eigenvalues().minCoeff() <= 0.0)
      c4.fail(0, "the inertia tensor must be positive definite");
    Card c5(*cards[k + 4], "PART_INERTIA", k8x10, {"VTX", "VTY", "VTZ", "VRX", "VRY", "VRZ"});
    for (int q = 0; q < 6; ++q)
      if (c5.real(q) != 0.0)
        c5.fail(q, "initial velocities here are not supported (use *INITIAL_VELOCITY_GENERATION)");
    p.inertia = gi;
    add_part(p, cards[k + 1]);
  }
}

void Reader::section_solid(Block& b) {
  const std::string title = take_title(b);
  const std::size_t s = 0;
  need_cards(b, s + 1, "a card with SECID ELFORM");
  for (std::size_t k = s; k < b.cards.size(); ++k) {
    Card c(*b.cards[k], b.name, k8x10,
           {"SECID", "ELFORM", "AET", "UNUSED", "UNUSED", "UNUSED", "COHOFF", "GASKETT"});
    unused_fields(c, {2, 6, 7}, "ALE, cohesive and gasket options are not supported");
    Section sec{c.integer_required(0), static_cast<int>(c.integer(1, 1)), 0.1};
    if (sec.elform == 0) sec.elform = 1;
    if (sec.elform != 1 && sec.elform != 2 && sec.elform != 10 && sec.elform != 13)
      c.fail(1, "ELFORM " + std::to_string(sec.elform) +
                    " is not supported (1: one-point with hourglass control, 2: fully "
                    "integrated hex8, 10: one-point tet4, 13: nodal-pressure tet4)");
    if (section_where.count(sec.id))
      fail(b.cards[k], "duplicate section id " + id_str(sec.id) + " (first at " +
                           section_where[sec.id]->where() + ")");
    section_where[sec.id] = b.cards[k];
    model.sections.push_back(sec);
  }
}

void Reader::section_beam(Block& b) {
  const std::string title = take_title(b);
  need_cards(b, 1, "a card with SECID ELFORM");
  Card c(*b.cards[0], b.name, k8x10,
         {"SECID", "ELFORM", "SHRF", "QR/IRID", "CST", "SCOOR", "NSM", "NAUPD"});
  Section sec;
  sec.id = c.integer_required(0);
  sec.elform = static_cast<int>(c.integer(1, 1));
  sec.beam = true;
  if (sec.elform != 6)
    c.fail(1, "beam ELFORM " + std::to_string(sec.elform) +
                  " is not supported (6: discrete beam, a 6-DOF joint between rigid bodies)");
  if (b.cards.size() > 1) {
    Card c2(*b.cards[1], b.name, k8x10,
            {"VOL", "INER", "CID", "CA", "OFFSET", "RRCON", "SRCON", "TRCON"});
    if (c2.integer(2) != 0)
      c2.fail(2,
              "local coordinate systems are not supported (the joint frame is the global "
              "one at t = 0, turning with the first body)");
  }
  if (section_where.count(sec.id))
    fail(b.cards[0], "duplicate section id " + id_str(sec.id) + " (first at " +
                         section_where[sec.id]->where() + ")");
  section_where[sec.id] = b.cards[0];
  model.sections.push_back(sec);
}

// *SECTION_SHELL: card 1 SECID ELFORM ...; card 2 T1 T2 T3 T4 ... (membranes, EL-M1)
void Reader::section_shell(Block& b) {
  const std::string title = take_title(b);
  need_cards(b, 2, "card 1 (SECID ELFORM ...) and card 2 (T1 T2 T3 T4 ...)");
  for (std::size_t k = 0; k + 1 < b.cards.size(); k += 2) {
    Card c(*b.cards[k], b.name, k8x10,
           {"SECID", "ELFORM", "SHRF", "NIP", "PROPT", "QR/IRID", "ICOMP", "SETYP"});
    Section sec;
    sec.id = c.integer_required(0);
    sec.elform = static_cast<int>(c.integer(1, 9));
    sec.shell = true;
    if (sec.elform != 5 && sec.elform != 9)
      c.fail(1, "shell ELFORM " + std::to_string(sec.elform) +
                    " is not supported (5 or 9: membrane, no bending stiffness)");
    if (c.integer(6) != 0) c.fail(6, "composite layers (ICOMP 1) are not supported");
    Card c2(*b.cards[k + 1], b.name, k8x10,
            {"T1", "T2", "T3", "T4", "NLOC", "MAREA", "IDOF", "EDGSET"});
    unused_fields(c2, {4, 5, 6, 7}, "offsets, non-structural mass and edge sets are not supported");
    sec.thickness = c2.real(0);
    if (!(sec.thickness > 0.0)) c2.fail(0, "thickness T1 must be > 0 mm");
    for (int q = 1; q < 4; ++q)
      if (c2.real(q) != 0.0 && c2.real(q) != sec.thickness)
        c2.fail(q, "nodal thicknesses must equal T1 (or be 0): one thickness per element");
    if (section_where.count(sec.id))
      fail(b.cards[k], "duplicate section id " + id_str(sec.id) + " (first at " +
                           section_where[sec.id]->where() + ")");
    section_where[sec.id] = b.cards[k];
    model.sections.push_back(sec);
  }
  if (b.cards.size() % 2 != 0)
    fail(b.cards.back(), "*SECTION_SHELL: card 2 (T1 T2 T3 T4) missing (truncated keyword)");
}

void write_sections(const Model& m, std::ostream& out) {
  for (const auto& s : m.sections) {
    if (s.shell) {
      out << "*SECTION_SHELL\n" << id(s.id) << "," << s.elform << "\n" << num(s.thickness) << "\n";
      continue;
    }
    out << (s.beam ? "*SECTION_BEAM\n" : "*SECTION_SOLID\n") << id(s.id) << "," << s.elform << "\n";
  }
  for (const auto& h : m.hourglasses)
    out << "*HOURGLASS\n" << id(h.id) << "," << h.ihq << "," << num(h.qm) << "\n";
}

void write_parts(const Model& m, std::ostream& out) {
  for (const auto& p : m.parts) {
    out << (p.inertia ? "*PART_INERTIA\n" : "*PART\n") << kRaw << p.title << "\n"
        << id(p.id) << "," << id(p.section_id) << "," << id(p.material_id);
    if (p.hourglass_id) out << ",0," << id(p.hourglass_id);  // EOSID, HGID
    out << "\n";
    if (p.inertia) {
      const GivenInertia& g = *p.inertia;
      const Mat3& I = g.inertia;
      out << num(g.xc.x()) << "," << num(g.xc.y()) << "," << num(g.xc.z()) << "," << num(g.mass)
          << ",0,0\n"
          << num(I(0, 0)) << "," << num(I(0, 1)) << "," << num(I(0, 2)) << "," << num(I(1, 1))
          << "," << num(I(1, 2)) << "," << num(I(2, 2)) << "\n0,0,0,0,0,0\n";
    }
  }
}

std::vector<Keyword> parts_sections_keywords() {
  return {
      {"PART", "heading; PID SECID MID EOSID (0) HGID (GRAV, ADPOPT, TMID refused)", false, false,
       [](Reader& rd, Block& b) { rd.part(b); }},
      {"PART_INERTIA",
       "heading; PID SECID MID; XC YC ZC TM; IXX .. IZZ (IRCS 1, NODEID and "
       "initial velocities refused)",
       false, false, [](Reader& rd, Block& b) { rd.part_inertia(b); }},
      {"SECTION_SOLID", "SECID ELFORM (1, 2, 10 or 13: nodal-pressure tet4)", true, false,
       [](Reader& rd, Block& b) { rd.section_solid(b); }},
      {"PART_CONTACT",
       "heading; PID SECID MID ...; FS FD DC VC OPTT SFT SSF blank (the "
       "interfaces' own parameters are used)",
       false, false, [](Reader& rd, Block& b) { rd.part_contact(b); }},
      {"HOURGLASS",
       "HGID IHQ (0, 4, 5, 6: the stiffness form) QM; IHQ 1-3 and Q1, Q2 other "
       "than their defaults refused",
       true, false, [](Reader& rd, Block& b) { rd.hourglass(b); }},
      {"SECTION_BEAM", "SECID ELFORM (6: discrete beam); card 2 CID 0", true, false,
       [](Reader& rd, Block& b) { rd.section_beam(b); }},
      {"SECTION_SHELL", "SECID ELFORM (5, 9: membranes); T1..T4 equal (ICOMP 1 refused)", true,
       false, [](Reader& rd, Block& b) { rd.section_shell(b); }},
  };
}

}  // namespace seatfe::io::keywords
