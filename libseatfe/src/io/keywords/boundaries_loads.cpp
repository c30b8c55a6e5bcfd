// Boundary conditions and loads: SPCs, prescribed motions of sets and rigid bodies, body
// loads, nodal and segment loads, initial velocities.
// Each keyword: its reading (Reader::...), its writing (write_...), the cards it reads and what
// it refuses (the user guide's table), its options. Registered by name in registry.cpp.
#include "io/keywords/card_writer.hpp"
#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"

namespace seatfe::io::keywords {

void Reader::initial_velocity_generation(Block& b) {
  need_cards(b, 2, "cards 1 and 2 (ID, STYP, OMEGA ...; XC ...)");
  Card c(*b.cards[0], b.name, k8x10, {"ID", "STYP", "OMEGA", "VX", "VY", "VZ", "IVATN", "ICID"});
  unused_fields(c, {6}, "IVATN is not supported");
  if (c.integer(1) != 2) c.fail(1, "STYP " + id_str(c.integer(1)) + " not supported (2: part)");
  if (c.integer(7) != 0) c.fail(7, "local coordinate systems not supported");
  InitialVelocity iv;
  iv.part_id = c.integer_required(0);
  iv.omega = c.real(2);
  iv.v = Vec3(c.real(3), c.real(4), c.real(5));
  Card c2(*b.cards[1], b.name, k8x10, {"XC", "YC", "ZC", "NX", "NY", "NZ", "PHASE", "IRIGID"});
  unused_fields(c2, {6, 7}, "PHASE and IRIGID are not supported");
  iv.centre = Vec3(c2.real(0), c2.real(1), c2.real(2));
  iv.axis = Vec3(c2.real(3), c2.real(4), c2.real(5));
  if (iv.omega != 0.0 && iv.axis.norm() == 0.0)
    c2.fail(3, "the axis (NX, NY, NZ) must not be zero");
  if (iv.axis.norm() == 0.0) iv.axis = Vec3::UnitZ();
  initial_velocities.emplace_back(iv, b.cards[0]);
}

void Reader::prescribed_motion_rigid(Block& b) {
  take_id(b, true);
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10, {"PID", "DOF", "VAD", "LCID", "SF", "VID", "DEATH", "BIRTH"});
    RigidMotion rm;
    rm.part_id = c.integer_required(0);
    rm.dof = static_cast<int>(c.integer_required(1));
    rm.vad = static_cast<int>(c.integer(2));
    rm.curve_id = c.integer_required(3);
    rm.sf = c.blank(4) || c.real(4) == 0.0 ? 1.0 : c.real(4);
    if (rm.dof < 1 || rm.dof > 7 || rm.dof == 4)
      c.fail(1, "DOF " + id_str(rm.dof) + " not supported (1-3 translations, 5-7 rotations)");
    if (rm.vad != 0 && rm.vad != 2) c.fail(2, "VAD must be 0 (velocity) or 2 (displacement)");
    if (c.integer(5) != 0) c.fail(5, "direction vectors (VID) are not supported");
    if (!c.blank(6) && c.real(6) < 1e27) c.fail(6, "DEATH is not supported for rigid motions");
    if (c.real(7) != 0.0) c.fail(7, "BIRTH is not supported for rigid motions");
    raw_rigid_motions.emplace_back(rm, l);
  }
}

std::array<bool, 3> Reader::dofs(const Card& c, int first) {
  std::array<bool, 3> d{};
  for (int k = 0; k < 3; ++k) {
    const Id v = c.integer(first + k);
    if (v != 0 && v != 1) c.fail(first + k, "must be 0 or 1");
    d[k] = v == 1;
  }
  return d;
}

void Reader::spc(Block& b, bool by_set) {
  take_id(b, true);
  need_cards(b, 1, "a card with the node or set and its DOF flags");
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10,
           {by_set ? "NSID" : "NID", "CID", "DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"});
    const Id id = c.integer_required(0);
    if (c.integer(1) != 0) c.fail(1, "local coordinate systems are not supported (CID = 0)");
    spcs.push_back({by_set ? id : 0, by_set ? 0 : id, dofs(c, 2), l});
  }
}

void Reader::prescribed_motion_set(Block& b) {
  take_id(b, true);
  need_cards(b, 1, "a card with NSID DOF VAD LCID");
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10, {"NSID", "DOF", "VAD", "LCID", "SF", "VID", "DEATH", "BIRTH"});
    PrescribedMotion m;
    m.set_id = c.integer_required(0);
    m.dof = static_cast<int>(c.integer_required(1));
    if (m.dof < 1 || m.dof > 3) c.fail(1, "only translations x, y, z (DOF 1, 2, 3) are supported");
    const Id vad = c.integer(2);
    if (vad < 0 || vad > 2)
      c.fail(2, "VAD must be 0 (velocity), 1 (acceleration) or 2 (displacement)");
    m.kind = static_cast<PrescribedMotion::Kind>(vad);
    m.curve_id = c.integer_required(3);
    m.sf = c.blank(4) || c.real(4) == 0.0 ? 1.0 : c.real(4);
    if (c.integer(5) != 0) c.fail(5, "VID is not supported");
    m.death = c.blank(6) || c.real(6) == 0.0 ? 1e28 : c.real(6);
    m.birth = c.real(7);
    motions.push_back({m, l});
  }
}

void Reader::load_body(Block& b, int dir) {
  need_cards(b, 1, "a card with LCID SF");
  Card c(*b.cards[0], b.name, k8x10, {"LCID", "SF", "LCIDDR", "XC", "YC", "ZC", "CID"});
  BodyLoad l{dir, c.integer_required(0), c.blank(1) ? 1.0 : c.real(1)};
  if (c.integer(2) != 0) c.fail(2, "LCIDDR is not supported; use SIDR on the curve");
  if (c.integer(6) != 0) c.fail(6, "local coordinate systems are not supported (CID = 0)");
  body_loads.push_back({l, b.cards[0]});
}

void Reader::load_node(Block& b, bool by_set) {
  need_cards(b, 1, "a card with the node or set, DOF, LCID, SF");
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10,
           {by_set ? "NSID" : "NID", "DOF", "LCID", "SF", "CID", "M1", "M2", "M3"});
    unused_fields(c, {5, 6, 7}, "follower forces (M1, M2, M3) are not supported");
    NodalLoad nl;
    const Id id = c.integer_required(0);
    nl.set_id = by_set ? id : 0;
    nl.dof = static_cast<int>(c.integer_required(1));
    if (nl.dof < 1 || nl.dof > 3)
      c.fail(1, "only forces along x, y, z (DOF 1, 2, 3) are supported");
    nl.curve_id = c.integer_required(2);
    nl.sf = c.blank(3) ? 1.0 : c.real(3);
    if (c.integer(4) != 0) c.fail(4, "local coordinate systems are not supported (CID = 0)");
    nodal_loads.push_back({nl, by_set ? 0 : id, l});
  }
}

// *LOAD_SEGMENT_SET: SSID LCID SF AT (a follower pressure, loads.md LD-1)
void Reader::load_segment_set(Block& b) {
  need_cards(b, 1, "a card with SSID, LCID, SF");
  for (const Line* l : b.cards) {
    Card c(*l, b.name, k8x10, {"SSID", "LCID", "SF", "AT", "DT"});
    PressureLoad pl;
    pl.segment_set = c.integer_required(0);
    pl.curve_id = c.integer_required(1);
    pl.sf = c.blank(2) ? 1.0 : c.real(2);
    if (c.real(3) != 0.0) c.fail(3, "arrival times are not supported (AT = 0)");
    pressure_loads.push_back({pl, l});
  }
}

void write_boundaries_and_loads(const Model& m, std::ostream& out) {
  for (const auto& s : m.spcs) {
    auto flags = [&] {
      return std::to_string(s.dof[0]) + "," + std::to_string(s.dof[1]) + "," +
             std::to_string(s.dof[2]);
    };
    if (s.set_id) {
      out << "*BOUNDARY_SPC_SET\n" << id(s.set_id) << ",0," << flags() << "\n";
    } else {
      out << "*BOUNDARY_SPC_NODE\n";
      for (int n : s.nodes) out << id(m.node_ids[n]) << ",0," << flags() << "\n";
    }
  }
  for (const auto& pm : m.motions)
    out << "*BOUNDARY_PRESCRIBED_MOTION_SET\n"
        << id(pm.set_id) << "," << pm.dof << "," << static_cast<int>(pm.kind) << ","
        << id(pm.curve_id) << "," << num(pm.sf) << ",0," << num(pm.death) << "," << num(pm.birth)
        << "\n";
  static const char* dirs[3] = {"X", "Y", "Z"};
  for (const auto& l : m.body_loads)
    out << "*LOAD_BODY_" << dirs[l.direction] << "\n" << id(l.curve_id) << "," << num(l.sf) << "\n";
  for (const auto& l : m.pressure_loads)
    out << "*LOAD_SEGMENT_SET\n"
        << id(l.segment_set) << "," << id(l.curve_id) << "," << num(l.sf) << "\n";
  for (const auto& l : m.nodal_loads) {
    if (l.set_id) {
      out << "*LOAD_NODE_SET\n"
          << id(l.set_id) << "," << l.dof << "," << id(l.curve_id) << "," << num(l.sf) << "\n";
    } else {
      out << "*LOAD_NODE_POINT\n";
      for (int n : l.nodes)
        out << id(m.node_ids[n]) << "," << l.dof << "," << id(l.curve_id) << "," << num(l.sf)
            << "\n";
    }
  }
}

void write_rigid_motions(const Model& m, std::ostream& out) {
  if (!m.rigid_motions.empty()) out << "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n";
  for (const auto& rm : m.rigid_motions)
    out << id(rm.part_id) << "," << rm.dof << "," << rm.vad << "," << id(rm.curve_id) << ","
        << num(rm.sf) << "\n";
}

void write_initial_velocities(const Model& m, std::ostream& out) {
  for (const auto& iv : m.initial_velocities)
    out << "*INITIAL_VELOCITY_GENERATION\n"
        << id(iv.part_id) << ",2," << num(iv.omega) << "," << num(iv.v.x()) << "," << num(iv.v.y())
        << "," << num(iv.v.z()) << "\n"
        << num(iv.centre.x()) << "," << num(iv.centre.y()) << "," << num(iv.centre.z()) << ","
        << num(iv.axis.x()) << "," << num(iv.axis.y()) << "," << num(iv.axis.z()) << "\n";
}

std::vector<Keyword> boundaries_loads_keywords() {
  return {
      {"BOUNDARY_SPC_NODE",
       "NID CID DOFX DOFY DOFZ (CID 0; rotations not used); _ID: ID "
       "HEADING, then one card",
       false, true, [](Reader& rd, Block& b) { rd.spc(b, false); }},
      {"BOUNDARY_SPC_SET", "NSID CID DOFX DOFY DOFZ (CID 0); _ID as _NODE", false, true,
       [](Reader& rd, Block& b) { rd.spc(b, true); }},
      {"BOUNDARY_PRESCRIBED_MOTION_SET",
       "NSID DOF (1-3) VAD LCID SF VID (0) DEATH BIRTH; _ID: "
       "ID HEADING, then one card",
       false, true, [](Reader& rd, Block& b) { rd.prescribed_motion_set(b); }},
      {"LOAD_BODY_X", "LCID SF (LCIDDR, CID refused)", false, false,
       [](Reader& rd, Block& b) { rd.load_body(b, 0); }},
      {"LOAD_BODY_Y", "as LOAD_BODY_X", false, false,
       [](Reader& rd, Block& b) { rd.load_body(b, 1); }},
      {"LOAD_BODY_Z", "as LOAD_BODY_X", false, false,
       [](Reader& rd, Block& b) { rd.load_body(b, 2); }},
      {"LOAD_NODE_SET", "NSID DOF (1-3) LCID SF CID (0)", false, false,
       [](Reader& rd, Block& b) { rd.load_node(b, true); }},
      {"LOAD_SEGMENT_SET", "SSID LCID SF AT (0): a follower pressure", false, false,
       [](Reader& rd, Block& b) { rd.load_segment_set(b); }},
      {"LOAD_NODE_POINT", "NID DOF (1-3) LCID SF CID (0)", false, false,
       [](Reader& rd, Block& b) { rd.load_node(b, false); }},
      {"BOUNDARY_PRESCRIBED_MOTION_RIGID", "PID DOF (1-3, 5-7) VAD (0, 2) LCID SF; _ID as _SET",
       false, true, [](Reader& rd, Block& b) { rd.prescribed_motion_rigid(b); }},
      {"INITIAL_VELOCITY_GENERATION", "ID STYP (2) OMEGA VX VY VZ; XC YC ZC NX NY NZ", false, false,
       [](Reader& rd, Block& b) { rd.initial_velocity_generation(b); }},
  };
}

}  // namespace seatfe::io::keywords
