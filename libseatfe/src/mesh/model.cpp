#include "seatfe/mesh/model.hpp"

#include <algorithm>
#include <string>

#include "seatfe/core/error.hpp"

namespace seatfe {

std::array<bool, 3> constraint_code(int code) {
  static const std::array<std::array<bool, 3>, 8> codes{{{false, false, false},
                                                         {true, false, false},
                                                         {false, true, false},
                                                         {false, false, true},
                                                         {true, true, false},
                                                         {false, true, true},
                                                         {true, false, true},
                                                         {true, true, true}}};
  return code >= 0 && code < 8 ? codes[static_cast<std::size_t>(code)] : codes[0];
}

const char* to_string(ElementType t) { return t == ElementType::Tet4 ? "tet4" : "hex8"; }

SolidFormulation Section::formulation() const {
  if (elform == 13) return SolidFormulation::NodalPressure;
  return elform == 2 ? SolidFormulation::Full : SolidFormulation::Reduced;
}

std::size_t Model::num_elements() const {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.size();
  return n;
}

namespace {
template <class T>
const T* find_by_id(const std::vector<T>& v, Id id) {
  auto it = std::find_if(v.begin(), v.end(), [id](const T& x) { return x.id == id; });
  return it == v.end() ? nullptr : &*it;
}
}  // namespace

const Part* Model::find_part(Id id) const { return find_by_id(parts, id); }
const Section* Model::find_section(Id id) const { return find_by_id(sections, id); }
const Material* Model::find_material(Id id) const { return find_by_id(materials, id); }
const Curve* Model::find_curve(Id id) const { return find_by_id(curves, id); }
const NodeSet* Model::find_node_set(Id id) const { return find_by_id(node_sets, id); }
const SegmentSet* Model::find_segment_set(Id id) const { return find_by_id(segment_sets, id); }
const PartSet* Model::find_part_set(Id id) const { return find_by_id(part_sets, id); }
const Hourglass* Model::find_hourglass(Id id) const { return find_by_id(hourglasses, id); }
bool Model::is_rigid_part(Id id) const {
  const Part* p = find_part(id);
  const Material* m = p ? find_material(p->material_id) : nullptr;
  return m && m->rigid();
}

namespace {
[[noreturn]] void fail(const std::string& msg) { throw InputError("", msg); }
}  // namespace

void Model::check_node_list(const std::vector<int>& v, const std::string& what) const {
  const int nn = static_cast<int>(num_nodes());
  for (int i : v)
    if (i < 0 || i >= nn)
      fail(what + " refers to node index " + std::to_string(i) + " outside 0.." +
           std::to_string(nn - 1));
}

// Element blocks and parts: their parts, sections and node indices.
void Model::validate_elements() const {
  for (const auto& b : blocks) {
    const Part* p = find_part(b.part_id);
    if (!p) fail("element block refers to missing part " + std::to_string(b.part_id));
    const std::size_t npe = static_cast<std::size_t>(nodes_per_element(b.type));
    if (b.connectivity.size() != npe * b.size())
      fail("element block of part " + std::to_string(b.part_id) + ": connectivity size " +
           std::to_string(b.connectivity.size()) + ", expected " + std::to_string(npe * b.size()));
    check_node_list(b.connectivity, "element block of part " + std::to_string(b.part_id));
  }
  for (const auto& b : blocks) {
    const Part* p = find_part(b.part_id);
    const Section* s = p ? find_section(p->section_id) : nullptr;
    if (s && s->beam)
      fail("part " + std::to_string(b.part_id) + " has solid elements but a beam section " +
           std::to_string(s->id));
    if (s && s->shell)
      fail("part " + std::to_string(b.part_id) + " has solid elements but a shell section " +
           std::to_string(s->id));
  }
  for (const auto& p : parts) {
    if (p.hourglass_id != 0 && !find_hourglass(p.hourglass_id))
      fail("part " + std::to_string(p.id) + " refers to hourglass " +
           std::to_string(p.hourglass_id) + ", which is not defined");
    if (p.inertia && !is_rigid_part(p.id))
      fail("part " + std::to_string(p.id) +
           ": *PART_INERTIA gives a rigid body's mass and inertia; the part needs *MAT_RIGID");
  }
}

// Shells, beams, rigid-body motions, cavities, merged rigid bodies, extra nodes.
void Model::validate_bodies() const {
  for (const auto& se : shells) {  // membranes (elements.md, EL-M1)
    const std::string who = "shell " + std::to_string(se.id);
    const Part* p = find_part(se.part_id);
    if (!p) fail(who + " refers to missing part " + std::to_string(se.part_id));
    const Section* s = find_section(p->section_id);
    if (!s || !s->shell)
      fail(who + ": part " + std::to_string(se.part_id) + " needs a *SECTION_SHELL");
    if (!(s->thickness > 0.0))
      fail(who + ": section " + std::to_string(s->id) + " has no thickness (T1 > 0 mm)");
    const Material* m = find_material(p->material_id);
    if (!m || !(std::holds_alternative<NeoHookean>(m->law) ||
                std::holds_alternative<LinearElastic>(m->law)))
      fail(who + ": membranes take *MAT_ELASTIC or *MAT_HYPERELASTIC_RUBBER (part " +
           std::to_string(se.part_id) + ")");
    if (se.nn != 3 && se.nn != 4) fail(who + ": 3 or 4 nodes");
    check_node_list(std::vector<int>(se.nodes.begin(), se.nodes.begin() + se.nn), who);
  }
  for (const auto& be : beams) {
    const Part* p = find_part(be.part_id);
    if (!p)
      fail("beam " + std::to_string(be.id) + " refers to missing part " +
           std::to_string(be.part_id));
    const Section* s = find_section(p->section_id);
    const Material* m = find_material(p->material_id);
    if (s && (!s->beam || s->elform != 6))
      fail("beam " + std::to_string(be.id) + ": part " + std::to_string(p->id) +
           " needs a *SECTION_BEAM with ELFORM 6 (discrete beam)");
    if (m && !std::holds_alternative<LinearDiscreteBeam>(m->law))
      fail("beam " + std::to_string(be.id) + ": part " + std::to_string(p->id) +
           " needs a discrete-beam material (*MAT_LINEAR_ELASTIC_DISCRETE_BEAM)");
    check_node_list({be.n1, be.n2}, "beam " + std::to_string(be.id));
  }
  for (const auto& rm : rigid_motions) {
    const std::string who = "prescribed rigid motion of part " + std::to_string(rm.part_id);
    if (!is_rigid_part(rm.part_id)) fail(who + ": the part is not rigid (*MAT_RIGID)");
    if (rm.dof < 1 || rm.dof > 7 || rm.dof == 4)
      fail(who + ": DOF " + std::to_string(rm.dof) + " not supported (1-3, 5-7)");
    if (rm.vad != 0 && rm.vad != 2) fail(who + ": VAD must be 0 (velocity) or 2 (displacement)");
    if (!find_curve(rm.curve_id))
      fail(who + " refers to missing curve " + std::to_string(rm.curve_id));
  }
  for (const auto& cv : cavities) {
    if (!find_segment_set(cv.segment_set))
      fail("cavity " + std::to_string(cv.id) + " refers to missing segment set " +
           std::to_string(cv.segment_set));
    if (!(cv.bulk > 0.0)) fail("cavity " + std::to_string(cv.id) + ": BULK must be positive");
  }
  for (const auto& mr : merged_rigid_bodies)
    for (Id p : {mr.master, mr.slave})
      if (!is_rigid_part(p))
        fail("*CONSTRAINED_RIGID_BODIES: part " + std::to_string(p) + " is not rigid (*MAT_RIGID)");
  for (const auto& en : extra_nodes) {
    if (!is_rigid_part(en.part_id))
      fail("extra nodes: part " + std::to_string(en.part_id) + " is not rigid (*MAT_RIGID)");
    check_node_list(en.nodes, "extra nodes of part " + std::to_string(en.part_id));
  }
}

// Parts' materials, the materials' curves, the curves.
void Model::validate_materials_and_curves() const {
  for (const auto& p : parts) {
    if (!find_section(p.section_id))
      fail("part " + std::to_string(p.id) + " refers to missing section " +
           std::to_string(p.section_id));
    const Material* m = find_material(p.material_id);
    if (!m)
      fail("part " + std::to_string(p.id) + " refers to missing material " +
           std::to_string(p.material_id));
    const bool beam = std::holds_alternative<LinearDiscreteBeam>(m->law);  // massless joints
    if (beam ? m->density < 0.0 : m->density <= 0.0)
      fail("material " + std::to_string(m->id) + ": density must be positive");
  }
  for (const auto& m : materials) {
    if (const auto* f = std::get_if<LowDensityFoam>(&m.law)) {
      const Curve* c = find_curve(f->curve_id);
      if (!c)
        fail("material " + std::to_string(m.id) + " (low-density foam) refers to missing curve " +
             std::to_string(f->curve_id));
    }
  }
  for (const auto& c : curves) {
    if (c.a.size() != c.o.size() || c.a.empty())
      fail("curve " + std::to_string(c.id) + " has no points");
    for (std::size_t k = 1; k < c.a.size(); ++k)
      if (!(c.a[k] > c.a[k - 1]))
        fail("curve " + std::to_string(c.id) + ": abscissa not increasing at point " +
             std::to_string(k + 1));
  }
}

// Node sets, SPCs, prescribed motions, loads, the damping curve.
void Model::validate_loads() const {
  for (const auto& s : node_sets) check_node_list(s.nodes, "node set " + std::to_string(s.id));
  for (const auto& s : spcs) check_node_list(s.nodes, "SPC on set " + std::to_string(s.set_id));
  for (const auto& m : motions) {
    check_node_list(m.nodes, "prescribed motion on set " + std::to_string(m.set_id));
    if (!find_curve(m.curve_id))
      fail("prescribed motion on set " + std::to_string(m.set_id) + " refers to missing curve " +
           std::to_string(m.curve_id));
    if (m.dof < 1 || m.dof > 3)
      fail("prescribed motion on set " + std::to_string(m.set_id) + ": DOF " +
           std::to_string(m.dof) + " not supported (1, 2 or 3)");
  }
  for (const auto& l : body_loads)
    if (l.curve_id != 0 && !find_curve(l.curve_id))
      fail("body load refers to missing curve " + std::to_string(l.curve_id));
  for (const auto& l : nodal_loads) {
    check_node_list(l.nodes, "nodal load on set " + std::to_string(l.set_id));
    if (l.curve_id != 0 && !find_curve(l.curve_id))
      fail("nodal load refers to missing curve " + std::to_string(l.curve_id));
    if (l.dof < 1 || l.dof > 3) fail("nodal load: DOF must be 1, 2 or 3");
  }
  for (const auto& l : pressure_loads) {
    if (!find_segment_set(l.segment_set))
      fail("*LOAD_SEGMENT_SET refers to missing segment set " + std::to_string(l.segment_set));
    if (l.curve_id != 0 && !find_curve(l.curve_id))
      fail("*LOAD_SEGMENT_SET refers to missing curve " + std::to_string(l.curve_id));
  }
  if (controls.damping_curve != 0 && !find_curve(controls.damping_curve))
    fail("*DAMPING_GLOBAL refers to missing curve " + std::to_string(controls.damping_curve));
}

// Segment and part sets, contact interfaces, rigid walls.
void Model::validate_sets_and_interfaces() const {
  for (const auto& s : segment_sets)
    for (const auto& seg : s.segments)
      check_node_list(std::vector<int>(seg.begin(), seg.end()),
                      "segment set " + std::to_string(s.id));
  for (const auto& s : part_sets)
    for (Id p : s.parts)
      if (!find_part(p))
        fail("part set " + std::to_string(s.id) + " refers to missing part " + std::to_string(p));
  for (const auto& c : contacts) {
    const std::string who = "contact " + std::to_string(c.id);
    for (const SurfaceRef* r : {&c.slave, &c.master}) {
      const char* side = r == &c.slave ? "slave" : "master";
      const bool found = r->kind == SurfaceRef::Kind::SegmentSet
                             ? find_segment_set(r->id) != nullptr
                         : r->kind == SurfaceRef::Kind::PartSet ? find_part_set(r->id) != nullptr
                                                                : find_part(r->id) != nullptr;
      if (!found)
        fail(who + ": " + side + " surface refers to missing " +
             (r->kind == SurfaceRef::Kind::SegmentSet ? "segment set "
              : r->kind == SurfaceRef::Kind::PartSet  ? "part set "
                                                      : "part ") +
             std::to_string(r->id));
    }
    if (c.fs < 0.0 || c.fd < 0.0 || c.dc < 0.0)
      fail(who + ": friction coefficients FS, FD and DC must not be negative");
    if (c.soft != 0 && c.soft != 1)
      fail(who + ": SOFT " + std::to_string(c.soft) + " not supported (0 or 1)");
  }
  for (const auto& w : rigid_walls) {
    const std::string who = "rigid wall " + std::to_string(w.id);
    if (w.node_set != 0 && !find_node_set(w.node_set))
      fail(who + " refers to missing node set " + std::to_string(w.node_set));
    if (w.shape != RigidWall::Shape::Sphere && (w.head - w.tail).norm() == 0.0)
      fail(who + ": tail and head coincide, the normal is undefined");
    if (w.shape == RigidWall::Shape::Sphere && !(w.radius > 0.0))
      fail(who + ": sphere radius must be positive");
    if (w.shape == RigidWall::Shape::FlatFinite && !(w.len_l > 0.0 && w.len_m > 0.0))
      fail(who + ": LENL and LENM must be positive");
    if (w.motion_curve != 0 && !find_curve(w.motion_curve))
      fail(who + " refers to missing curve " + std::to_string(w.motion_curve));
    if (w.friction < 0.0) fail(who + ": FRIC must not be negative");
  }
}

void Model::validate() const {
  if (node_ids.size() != coords.size()) fail("model: node id and coordinate counts differ");
  validate_elements();
  validate_bodies();
  validate_materials_and_curves();
  validate_loads();
  validate_sets_and_interfaces();
}

}  // namespace seatfe
