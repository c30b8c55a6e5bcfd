// Contact interfaces and rigid walls.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE[_TIEBREAK][_ID] (contact.md)
void Reader::contact_surface_to_surface(Block& b, bool tiebreak, bool with_id) {
  ContactInterface ci;
  ci.tiebreak = tiebreak;
  std::size_t k = 0;
  if (with_id) {
    need_cards(b, 1, "the ID card (CID, HEADING)");
    Card c(*b.cards[0], b.name, {10, 70}, {"CID", "HEADING"});
    ci.id = c.integer_required(0);
    ci.title = trimmed(c.text(1));
    k = 1;
  } else {
    ci.id = static_cast<Id>(contacts.size() + 1);
  }
  need_cards(b, k + 3, "cards 1 to 3 (SSID ..., FS ..., SFS ...)");
  Card c1(*b.cards[k], b.name, k8x10,
          {"SSID", "MSID", "SSTYP", "MSTYP", "SBOXID", "MBOXID", "SPR", "MPR"});
  auto surface = [&](int f, int t) {
    const Id typ = c1.integer(t);
    if (typ != 0 && typ != 2 && typ != 3)
      c1.fail(t,
              "surface type " + id_str(typ) + " not supported (0 segment set, 2 part set, 3 part)");
    return SurfaceRef{static_cast<SurfaceRef::Kind>(typ), c1.integer_required(f)};
  };
  ci.slave = surface(0, 2);
  ci.master = surface(1, 3);
  if (c1.integer(4) || c1.integer(5)) c1.fail(c1.integer(4) ? 4 : 5, "contact boxes not supported");
  Card c2(*b.cards[k + 1], b.name, k8x10, {"FS", "FD", "DC", "VC", "VDC", "PENCHK", "BT", "DT"});
  ci.fs = c2.real(0);
  ci.fd = c2.blank(1) ? ci.fs : c2.real(1);
  ci.dc = c2.real(2);
  if (c2.real(3) != 0.0) c2.fail(3, "viscous friction limit VC not supported (must be 0)");
  if (c2.real(4) != 0.0) c2.fail(4, "contact damping VDC not supported (must be 0)");
  if (ci.fs < 0 || ci.fd < 0 || ci.dc < 0)
    c2.fail(ci.fs < 0 ? 0 : ci.fd < 0 ? 1 : 2, "must be >= 0");
  Card c3(*b.cards[k + 2], b.name, k8x10,
          {"SFS", "SFM", "SST", "MST", "SFST", "SFMT", "FSF", "VSF"});
  ci.sfs = c3.real(0, 1.0);
  ci.sfm = c3.real(1, 1.0);
  if (ci.sfs == 0.0) ci.sfs = 1.0;
  if (ci.sfm == 0.0) ci.sfm = 1.0;
  std::size_t next = k + 3;
  if (tiebreak) {
    need_cards(b, next + 1, "the tiebreak card (OPTION ...)");
    Card t(*b.cards[next], b.name, k8x10,
           {"OPTION", "NFLS", "SFLS", "PARAM", "ERATEN", "ERATES", "CT2CN", "CN"});
    if (t.integer(0) != 4)
      t.fail(0, "tiebreak OPTION " + id_str(t.integer(0)) +
                    " not supported (only 4: sliding, "
                    "no separation)");
    ++next;
  }
  if (b.cards.size() > next) {  // optional card A
    Card a(*b.cards[next], b.name, k8x10,
           {"SOFT", "SOFSCL", "LCIDAB", "MAXPAR", "SBOPT", "DEPTH", "BSORT", "FRCFRQ"});
    ci.soft = static_cast<int>(a.integer(0));
    if (ci.soft != 0 && ci.soft != 1)
      a.fail(0, "SOFT " + id_str(ci.soft) + " not supported (0 or 1)");
    ci.sofscl = a.blank(1) || a.real(1) == 0.0 ? 0.1 : a.real(1);
    ++next;
  }
  if (b.cards.size() > next) ++next;  // optional card B: thickness options, not used by solids
  if (b.cards.size() > next) {        // optional card C
    Card cc(*b.cards[next], b.name, k8x10,
            {"IGAP", "IGNORE", "DPRFAC", "DTSTIF", "EDGEK", "UNUSED", "FLANGL", "CID_RCF"});
    const Id ign = cc.integer(1);
    if (ign < 0 || ign > 2) cc.fail(1, "IGNORE must be 0, 1 or 2");
    ci.initial = ign == 0 ? InitialPenetration::PushOut : InitialPenetration::Baseline;
  }
  for (const auto& [other, l] : contacts)
    if (other.id == ci.id)
      fail(b.head, "duplicate contact id " + id_str(ci.id) + " (first at " + l->where() + ")");
  contacts.emplace_back(ci, b.head);
}

/// Card 3 of a finite flat wall: the L edge and the two lengths (contact.md, CT-7).
void Reader::flat_extent(Block& b, RigidWall& w) {
  Card c3(*b.cards[2], b.name, k8x10, {"XHEV", "YHEV", "ZHEV", "LENL", "LENM"});
  w.edge = Vec3(c3.real(0), c3.real(1), c3.real(2));
  w.len_l = c3.real_required(3);
  w.len_m = c3.real_required(4);
  if (w.edge.norm() == 0.0) c3.fail(0, "the edge vector must not be zero");
  if (!(w.len_l > 0.0 && w.len_m > 0.0)) c3.fail(w.len_l > 0.0 ? 4 : 3, "must be > 0");
}

void Reader::rigidwall_planar(Block& b, bool finite) {
  const Id rwid = take_id(b, false);
  need_cards(
      b, finite ? 3 : 2,
      finite ? "cards 1 to 3 (NSID ..., XT ..., XHEV ...)" : "cards 1 and 2 (NSID ..., XT ...)");
  Card c1(*b.cards[0], b.name, k8x10,
          {"NSID", "NSIDEX", "BOXID", "OFFSET", "BIRTH", "DEATH", "RWKSF"});
  RigidWall w;
  w.id = rwid ? rwid : static_cast<Id>(walls.size() + 1);
  w.node_set = c1.integer(0);
  if (c1.integer(1) || c1.integer(2)) c1.fail(c1.integer(1) ? 1 : 2, "not supported (must be 0)");
  w.stiffness_scale = c1.real(6, 1.0) == 0.0 ? 1.0 : c1.real(6, 1.0);
  Card c2(*b.cards[1], b.name, k8x10, {"XT", "YT", "ZT", "XH", "YH", "ZH", "FRIC", "WVEL"});
  w.tail = Vec3(c2.real(0), c2.real(1), c2.real(2));
  w.head = Vec3(c2.real(3), c2.real(4), c2.real(5));
  const double fr = c2.real(6);
  if (fr < 0.0) c2.fail(6, "must be >= 0");
  w.friction = fr >= 1.0 ? 1e6 : fr;  // FRIC = 1: no sliding
  if (finite) {  // _FINITE: the plane from the tail along L and M = n x L (contact.md, CT-7)
    w.shape = RigidWall::Shape::FlatFinite;
    flat_extent(b, w);
  }
  walls.push_back({w, b.head});
}

void Reader::rigidwall_geometric(Block& b, RigidWall::Shape shape, bool motion) {
  const Id rwid = take_id(b, false);
  need_cards(b, 3 + (motion ? 1 : 0), "the cards of this rigid wall");
  Card c1(*b.cards[0], b.name, k8x10, {"NSID", "NSIDEX", "BOXID", "BIRTH", "DEATH"});
  RigidWall w;
  w.id = rwid ? rwid : static_cast<Id>(walls.size() + 1);
  w.shape = shape;
  w.node_set = c1.integer(0);
  if (c1.integer(1) || c1.integer(2)) c1.fail(c1.integer(1) ? 1 : 2, "not supported (must be 0)");
  // FRIC in field 7 of card 2, as Radioss's LS-DYNA reader takes it (contact.md, CT-7)
  Card c2(*b.cards[1], b.name, k8x10, {"XT", "YT", "ZT", "XH", "YH", "ZH", "FRIC"});
  w.tail = Vec3(c2.real(0), c2.real(1), c2.real(2));
  w.head = Vec3(c2.real(3), c2.real(4), c2.real(5));
  const double fr = c2.real(6);
  if (fr < 0.0) c2.fail(6, "must be >= 0");
  w.friction = fr >= 1.0 ? 1e6 : fr;  // FRIC = 1: no sliding, as *RIGIDWALL_PLANAR
  if (shape == RigidWall::Shape::Sphere) {
    Card c3(*b.cards[2], b.name, k8x10, {"RADSPH"});
    w.radius = c3.real_required(0);
    if (!(w.radius > 0.0)) c3.fail(0, "must be > 0");
  } else {
    flat_extent(b, w);
  }
  if (motion) {
    Card c4(*b.cards[3], b.name, k8x10, {"LCID", "OPT", "VX", "VY", "VZ"});
    w.motion_curve = c4.integer_required(0);
    w.motion_kind = static_cast<int>(c4.integer(1));
    if (w.motion_kind != 0 && w.motion_kind != 1)
      c4.fail(1, "must be 0 (velocity) or 1 (displacement)");
    w.motion_dir = Vec3(c4.real(2), c4.real(3), c4.real(4));
    if (w.motion_dir.norm() == 0.0) c4.fail(2, "the direction (VX, VY, VZ) must not be zero");
  }
  walls.push_back({w, b.head});
}

void write_contacts(const Model& m, std::ostream& out) {
  for (const auto& ci : m.contacts) {
    out << "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE" << (ci.tiebreak ? "_TIEBREAK" : "") << "_ID\n";
    id_card(out, ci.id, ci.title);
    out << id(ci.slave.id) << "," << id(ci.master.id) << "," << static_cast<int>(ci.slave.kind)
        << "," << static_cast<int>(ci.master.kind) << "\n"
        << num(ci.fs) << "," << num(ci.fd) << "," << num(ci.dc) << "\n"
        << num(ci.sfs) << "," << num(ci.sfm) << "\n";
    if (ci.tiebreak) out << "4\n";
    out << ci.soft << "," << num(ci.sofscl) << "\n"
        << "0\n"  // optional card B (thickness options, unused by solids)
        << "0," << (ci.initial == InitialPenetration::Baseline ? 1 : 0) << "\n";
  }
}

void write_walls(const Model& m, std::ostream& out) {
  for (const auto& w : m.rigid_walls) {
    const bool moving = w.motion_curve != 0;
    const auto v3 = [&](const Vec3& v) { return num(v.x()) + "," + num(v.y()) + "," + num(v.z()); };
    if (w.shape == RigidWall::Shape::Plane) {
      if (moving)
        throw InputError("", "rigid wall " + id(w.id) +
                                 ": a moving infinite plane has no "
                                 "keyword; use a finite flat wall");
      out << "*RIGIDWALL_PLANAR\n"
          << id(w.node_set) << ",0,0,0,0,0," << num(w.stiffness_scale) << "\n"
          << v3(w.tail) << "," << v3(w.head) << "," << num(w.friction >= 1.0 ? 1.0 : w.friction)
          << "\n";
      continue;
    }
    if (w.shape == RigidWall::Shape::FlatFinite && !moving &&
        (w.friction != 0.0 || w.stiffness_scale != 1.0)) {  // the finite plane with friction
      out << "*RIGIDWALL_PLANAR_FINITE\n"
          << id(w.node_set) << ",0,0,0,0,0," << num(w.stiffness_scale) << "\n"
          << v3(w.tail) << "," << v3(w.head) << "," << num(w.friction >= 1.0 ? 1.0 : w.friction)
          << "\n"
          << v3(w.edge) << "," << num(w.len_l) << "," << num(w.len_m) << "\n";
      continue;
    }
    if (w.stiffness_scale != 1.0)
      throw InputError("", "rigid wall " + id(w.id) +
                               ": *RIGIDWALL_GEOMETRIC has no stiffness scale to write it in");
    const bool sphere = w.shape == RigidWall::Shape::Sphere;
    out << "*RIGIDWALL_GEOMETRIC_" << (sphere ? "SPHERE" : "FLAT") << (moving ? "_MOTION" : "")
        << "\n"
        << id(w.node_set) << "\n"
        << v3(w.tail) << "," << v3(w.head);
    if (w.friction != 0.0) out << "," << num(w.friction >= 1.0 ? 1.0 : w.friction);  // FRIC
    out << "\n";
    if (sphere)
      out << num(w.radius) << "\n";
    else
      out << v3(w.edge) << "," << num(w.len_l) << "," << num(w.len_m) << "\n";
    if (moving)
      out << id(w.motion_curve) << "," << w.motion_kind << "," << v3(w.motion_dir) << "\n";
  }
}

std::vector<Keyword> contacts_walls_keywords() {
  return {
      {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE",
       "SSID MSID SSTYP MSTYP (0, 2, 3); FS FD DC; SFS "
       "SFM; optional A (SOFT SOFSCL), B, C (IGNORE)",
       false, false, [](Reader& rd, Block& b) { rd.contact_surface_to_surface(b, false, false); }},
      {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID", "CID HEADING; then as without _ID", false, false,
       [](Reader& rd, Block& b) { rd.contact_surface_to_surface(b, false, true); }},
      {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK", "as without _TIEBREAK, and OPTION 4", false,
       false, [](Reader& rd, Block& b) { rd.contact_surface_to_surface(b, true, false); }},
      {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK_ID", "CID HEADING; then as _TIEBREAK", false,
       false, [](Reader& rd, Block& b) { rd.contact_surface_to_surface(b, true, true); }},
      {"RIGIDWALL_PLANAR",
       "NSID (NSIDEX, BOXID 0) RWKSF; XT YT ZT XH YH ZH FRIC; _ID (on every "
       "rigid wall): RWID HEADING first",
       false, true, [](Reader& rd, Block& b) { rd.rigidwall_planar(b); }},
      {"RIGIDWALL_PLANAR_FINITE", "as RIGIDWALL_PLANAR; XHEV YHEV ZHEV LENL LENM", false, true,
       [](Reader& rd, Block& b) { rd.rigidwall_planar(b, true); }},
      {"RIGIDWALL_GEOMETRIC_FLAT", "NSID; XT .. ZH FRIC; XHEV YHEV ZHEV LENL LENM", false, true,
       [](Reader& rd, Block& b) {
         rd.rigidwall_geometric(b, RigidWall::Shape::FlatFinite, false);
       }},
      {"RIGIDWALL_GEOMETRIC_FLAT_MOTION", "as _FLAT; LCID OPT VX VY VZ", false, true,
       [](Reader& rd, Block& b) { rd.rigidwall_geometric(b, RigidWall::Shape::FlatFinite, true); }},
      {"RIGIDWALL_GEOMETRIC_SPHERE", "NSID; XT .. ZH FRIC; RADSPH", false, true,
       [](Reader& rd, Block& b) { rd.rigidwall_geometric(b, RigidWall::Shape::Sphere, false); }},
      {"RIGIDWALL_GEOMETRIC_SPHERE_MOTION", "as _SPHERE; LCID OPT VX VY VZ", false, true,
       [](Reader& rd, Block& b) { rd.rigidwall_geometric(b, RigidWall::Shape::Sphere, true); }},
  };
}

}  // namespace seatfe::io::keywords
