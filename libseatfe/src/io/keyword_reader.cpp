// The keyword reader: a deck's lines (deck_loader.cpp) cut into keyword blocks, each read by its
// keyword's reader from the registry (keywords/), then the raw records resolved into the Model:
// ids to indices, sets, references checked, geometry checked.
#include "seatfe/io/keyword_reader.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <unordered_map>

#include "io/keywords/reader.hpp"
#include "io/keywords/registry.hpp"
#include "seatfe/element/solid_block.hpp"
#include "seatfe/io/unit_systems.hpp"

namespace seatfe::io {

namespace keywords {

// Node and part sets from their definitions, in deck order (set_definitions.hpp).
template <class NodeIndex>
void Reader::resolve_sets(const std::unordered_map<Id, int>& node_index, NodeIndex nidx) {
  std::map<Id, std::vector<Id>> part_nodes;
  for (const auto& e : elements)
    part_nodes[e.pid].insert(part_nodes[e.pid].end(), e.n.begin(), e.n.begin() + e.nn);
  for (const auto& r : raw_shells)
    part_nodes[r.pid].insert(part_nodes[r.pid].end(), r.n.begin(), r.n.end());
  for (const auto& r : raw_beams) part_nodes[r.pid].insert(part_nodes[r.pid].end(), {r.n1, r.n2});
  detail::SetUniverse u;
  u.nodes = node_ids;
  for (const auto& p : model.parts) u.parts.push_back(p.id);
  u.has_node = [&](Id x) { return node_index.count(x) > 0; };
  u.has_part = [&](Id x) { return part_where.count(x) > 0; };
  u.part_nodes = [&](Id pid) {
    std::vector<Id> out;
    for (Id n : part_nodes[pid])
      if (n != 0) out.push_back(n);
    return out;
  };
  const auto nodes = detail::resolve_sets(set_defs, SetOf::Nodes, u);
  const auto parts = detail::resolve_sets(set_defs, SetOf::Parts, u);
  for (const auto& d : set_defs) {
    if (d.of == SetOf::Parts) {
      model.part_sets.push_back({d.id, d.title, parts.at(d.id)});
      continue;
    }
    NodeSet ns{d.id, d.title, {}};
    for (Id id : nodes.at(d.id)) ns.nodes.push_back(nidx(id, d.where, "node set " + id_str(d.id)));
    model.node_sets.push_back(std::move(ns));
  }
}
int Reader::node_of(Id id, const Line* l, const std::string& who) const {
  auto it = node_index_.find(id);
  if (it == node_index_.end())
    fail(l, who + " refers to node " + id_str(id) + ", which is not defined");
  return it->second;
}

std::vector<int> Reader::set_nodes_of(Id sid, const Line* l, const std::string& who) const {
  const NodeSet* s = model.find_node_set(sid);
  if (!s) fail(l, who + " refers to node set " + id_str(sid) + ", which is not defined");
  return s->nodes;
}

// Node ids to indices, each id once.
void Reader::index_nodes() {
  node_index_.reserve(node_ids.size());
  for (std::size_t i = 0; i < node_ids.size(); ++i) {
    auto [it, ok] = node_index_.emplace(node_ids[i], static_cast<int>(i));
    if (!ok)
      fail(node_where[i], "*NODE: duplicate node id " + id_str(node_ids[i]) + " (first at " +
                              node_where[static_cast<std::size_t>(it->second)]->where() + ")");
  }
  model.node_ids = node_ids;
}

// Elements into blocks by (part, type), in order of first appearance.
void Reader::resolve_elements() {
  std::map<std::pair<Id, int>, std::size_t> block_of;
  for (const auto& e : elements) {
    auto [it, ok] = elem_where_.emplace(e.id, e.where);
    if (!ok)
      fail(e.where, "*ELEMENT_SOLID: duplicate element id " + id_str(e.id) + " (first at " +
                        it->second->where() + ")");
    if (!part_where.count(e.pid))
      fail(e.where, "element " + id_str(e.id) + " refers to part " + id_str(e.pid) +
                        ", which is not defined");
    const ElementType t = e.nn == 4 ? ElementType::Tet4 : ElementType::Hex8;
    auto key = std::make_pair(e.pid, static_cast<int>(t));
    auto bit = block_of.find(key);
    if (bit == block_of.end()) {
      bit = block_of.emplace(key, model.blocks.size()).first;
      model.blocks.push_back(ElementBlock{t, e.pid, {}, {}});
    }
    ElementBlock& blk = model.blocks[bit->second];
    blk.element_ids.push_back(e.id);
    for (int q = 0; q < e.nn; ++q)
      blk.connectivity.push_back(node_of(e.n[q], e.where, "element " + id_str(e.id)));
  }
}

// Each part's section, hourglass and material, each material's curves, defined.
void Reader::check_parts_and_materials() {
  for (const auto& p : model.parts) {
    if (!section_where.count(p.section_id))
      fail(part_where[p.id], "part " + id_str(p.id) + " refers to section " + id_str(p.section_id) +
                                 ", which is not defined");
    if (p.hourglass_id != 0 && !model.find_hourglass(p.hourglass_id))
      fail(part_where[p.id], "part " + id_str(p.id) + " refers to hourglass " +
                                 id_str(p.hourglass_id) + ", which is not defined");
    if (!material_where.count(p.material_id))
      fail(part_where[p.id], "part " + id_str(p.id) + " refers to material " +
                                 id_str(p.material_id) + ", which is not defined");
  }
  for (const auto& m : model.materials)
    if (const auto* db = std::get_if<LinearDiscreteBeam>(&m.law))
      for (Id cid : db->curve)
        if (cid != 0 && !curve_where.count(cid))
          fail(material_where[m.id], "material " + id_str(m.id) + " refers to curve " +
                                         id_str(cid) + ", which is not defined");
  for (const auto& m : model.materials)
    if (const auto* f = std::get_if<LowDensityFoam>(&m.law))
      if (!curve_where.count(f->curve_id))
        fail(material_where[m.id], "material " + id_str(m.id) + " refers to curve " +
                                       id_str(f->curve_id) + ", which is not defined");
}

// SPCs, prescribed motions, body, nodal and segment loads, the damping curve: their nodes and
// curves.
void Reader::resolve_boundaries_and_loads() {
  for (const auto& s : spcs) {
    Spc out{s.set_id, {}, s.dof};
    if (s.set_id)
      out.nodes = set_nodes_of(s.set_id, s.where, "*BOUNDARY_SPC_SET");
    else
      out.nodes = {node_of(s.node_id, s.where, "*BOUNDARY_SPC_NODE")};
    model.spcs.push_back(std::move(out));
  }
  for (auto& [m, l] : motions) {
    m.nodes = set_nodes_of(m.set_id, l, "*BOUNDARY_PRESCRIBED_MOTION_SET");
    if (!curve_where.count(m.curve_id))
      fail(l, "*BOUNDARY_PRESCRIBED_MOTION_SET refers to curve " + id_str(m.curve_id) +
                  ", which is not defined");
    model.motions.push_back(m);
  }
  for (auto& [bl, l] : body_loads) {
    if (bl.curve_id && !curve_where.count(bl.curve_id))
      fail(l, "*LOAD_BODY refers to curve " + id_str(bl.curve_id) + ", which is not defined");
    model.body_loads.push_back(bl);
  }
  for (auto& [nl, nid, l] : nodal_loads) {
    if (nl.set_id)
      nl.nodes = set_nodes_of(nl.set_id, l, "*LOAD_NODE_SET");
    else
      nl.nodes = {node_of(nid, l, "*LOAD_NODE_POINT")};
    if (!curve_where.count(nl.curve_id))
      fail(l, "*LOAD_NODE refers to curve " + id_str(nl.curve_id) + ", which is not defined");
    model.nodal_loads.push_back(nl);
  }
  for (const auto& [pl, l] : pressure_loads) {
    if (!curve_where.count(pl.curve_id))
      fail(l,
           "*LOAD_SEGMENT_SET refers to curve " + id_str(pl.curve_id) + ", which is not defined");
    bool found = false;
    for (const auto& ss : segment_sets) found = found || ss.id == pl.segment_set;
    if (!found)
      fail(l, "*LOAD_SEGMENT_SET refers to segment set " + id_str(pl.segment_set) +
                  ", which is not defined");
    model.pressure_loads.push_back(pl);
  }
  if (model.controls.damping_curve && !curve_where.count(model.controls.damping_curve))
    fail(damping_where, "*DAMPING_GLOBAL refers to curve " + id_str(model.controls.damping_curve) +
                            ", which is not defined");
}

// Segment sets, contact interfaces and rigid walls: their nodes and sets.
void Reader::resolve_contacts_and_walls() {
  for (const auto& rs : segment_sets) {
    SegmentSet ss{rs.id, rs.title, {}};
    for (std::size_t k = 0; k < rs.segments.size(); ++k) {
      std::array<int, 4> seg{};
      for (int a = 0; a < 4; ++a)
        seg[a] = node_of(rs.segments[k][a], rs.where[k], "segment set " + id_str(rs.id));
      ss.segments.push_back(seg);
    }
    model.segment_sets.push_back(std::move(ss));
  }
  for (auto& [ci, l] : contacts) {
    for (const SurfaceRef* r : {&ci.slave, &ci.master}) {
      const char* side = r == &ci.slave ? "slave" : "master";
      const bool ok = r->kind == SurfaceRef::Kind::SegmentSet
                          ? model.find_segment_set(r->id) != nullptr
                      : r->kind == SurfaceRef::Kind::PartSet ? model.find_part_set(r->id) != nullptr
                                                             : model.find_part(r->id) != nullptr;
      if (!ok)
        fail(l, "contact " + id_str(ci.id) + ": " + side + " surface refers to " +
                    (r->kind == SurfaceRef::Kind::SegmentSet ? "segment set "
                     : r->kind == SurfaceRef::Kind::PartSet  ? "part set "
                                                             : "part ") +
                    id_str(r->id) + ", which is not defined");
    }
    model.contacts.push_back(ci);
  }
  for (auto& [w, l] : walls) {
    if (w.node_set && !model.find_node_set(w.node_set))
      fail(l, "rigid wall " + id_str(w.id) + " refers to node set " + id_str(w.node_set) +
                  ", which is not defined");
    if (w.motion_curve && !curve_where.count(w.motion_curve))
      fail(l, "rigid wall " + id_str(w.id) + " refers to curve " + id_str(w.motion_curve) +
                  ", which is not defined");
    if (w.shape != RigidWall::Shape::Sphere && (w.head - w.tail).norm() == 0.0)
      fail(l, "rigid wall " + id_str(w.id) + ": tail and head coincide, the normal is undefined");
    model.rigid_walls.push_back(w);
  }
}

// Beams, shells, rigid-body motions and merges, extra nodes, cavities, initial velocities.
void Reader::resolve_bodies_and_constraints() {
  for (const auto& rb : raw_beams) {
    if (!part_where.count(rb.pid))
      fail(rb.where, "beam " + id_str(rb.id) + " refers to part " + id_str(rb.pid) +
                         ", which is not defined");
    model.beams.push_back({rb.id, rb.pid, node_of(rb.n1, rb.where, "beam " + id_str(rb.id)),
                           node_of(rb.n2, rb.where, "beam " + id_str(rb.id))});
  }
  for (const auto& rs : raw_shells) {
    if (!part_where.count(rs.pid))
      fail(rs.where, "shell " + id_str(rs.id) + " refers to part " + id_str(rs.pid) +
                         ", which is not defined");
    ShellElement se;
    se.id = rs.id;
    se.part_id = rs.pid;
    se.nn = (rs.n[3] == 0 || rs.n[3] == rs.n[2]) ? 3 : 4;
    for (int q = 0; q < se.nn; ++q)
      se.nodes[q] = node_of(rs.n[q], rs.where, "shell " + id_str(rs.id));
    model.shells.push_back(se);
  }
  for (const auto& [rm, l] : raw_rigid_motions) {
    if (!part_where.count(rm.part_id))
      fail(l, "*BOUNDARY_PRESCRIBED_MOTION_RIGID refers to part " + id_str(rm.part_id) +
                  ", which is not defined");
    if (!model.is_rigid_part(rm.part_id))
      fail(l, "*BOUNDARY_PRESCRIBED_MOTION_RIGID: part " + id_str(rm.part_id) +
                  " is not rigid (*MAT_RIGID)");
    if (!curve_where.count(rm.curve_id))
      fail(l, "*BOUNDARY_PRESCRIBED_MOTION_RIGID refers to curve " + id_str(rm.curve_id) +
                  ", which is not defined");
    model.rigid_motions.push_back(rm);
  }
  for (const auto& [cv, l] : cavities) {
    if (!model.find_segment_set(cv.segment_set))
      fail(l, "cavity " + id_str(cv.id) + " refers to segment set " + id_str(cv.segment_set) +
                  ", which is not defined");
    model.cavities.push_back(cv);
  }
  for (const auto& [mr, l] : raw_merges) {
    for (Id p : {mr.master, mr.slave}) {
      if (!part_where.count(p))
        fail(l, "*CONSTRAINED_RIGID_BODIES refers to part " + id_str(p) + ", which is not defined");
      if (!model.is_rigid_part(p))
        fail(l, "*CONSTRAINED_RIGID_BODIES: part " + id_str(p) + " is not rigid (*MAT_RIGID)");
    }
    model.merged_rigid_bodies.push_back(mr);
  }
  for (const auto& re : raw_extra) {
    if (!part_where.count(re.pid))
      fail(re.where, "extra nodes refer to part " + id_str(re.pid) + ", which is not defined");
    if (!model.is_rigid_part(re.pid))
      fail(re.where, "extra nodes: part " + id_str(re.pid) + " is not rigid (*MAT_RIGID)");
    ExtraNodes en{re.pid, re.by_set ? re.id : 0, {}};
    if (re.by_set)
      en.nodes = set_nodes_of(re.id, re.where, "*CONSTRAINED_EXTRA_NODES_SET");
    else
      en.nodes = {node_of(re.id, re.where, "*CONSTRAINED_EXTRA_NODES_NODE")};
    model.extra_nodes.push_back(std::move(en));
  }
  for (auto& [iv, l] : initial_velocities) {
    if (!part_where.count(iv.part_id))
      fail(l, "*INITIAL_VELOCITY_GENERATION refers to part " + id_str(iv.part_id) +
                  ", which is not defined");
    model.initial_velocities.push_back(iv);
  }
}

void Reader::resolve() {
  index_nodes();
  resolve_elements();
  check_parts_and_materials();
  resolve_sets(node_index_, [this](Id id, const Line* l, const std::string& who) {
    return node_of(id, l, who);
  });
  resolve_boundaries_and_loads();
  resolve_contacts_and_walls();
  resolve_bodies_and_constraints();
  for (const auto& c : model.curves)
    if (c.sidr >= 1) model.controls.dynamic_relaxation = true;
  check_geometry(elem_where_);
}
// An element inverted or degenerate in the input is reported at its card.
void Reader::check_geometry(const std::unordered_map<Id, const Line*>& where) {
  for (const auto& b : model.blocks) {
    const int npe = nodes_per_element(b.type);
    for (std::size_t e = 0; e < b.size(); ++e) {
      const int* c = &b.connectivity[e * npe];
      double worst = 1e300;
      if (b.type == ElementType::Tet4) {
        const Vec3 &p0 = model.coords[c[0]], &p1 = model.coords[c[1]], &p2 = model.coords[c[2]],
                   &p3 = model.coords[c[3]];
        worst = (p1 - p0).cross(p2 - p0).dot(p3 - p0);  // 6 V
      } else {
        const double g = 1.0 / std::sqrt(3.0);
        for (int q = 0; q < 8; ++q) {
          double dN[8][3];
          element::hex8_dshape((q & 1 ? g : -g), (q & 2 ? g : -g), (q & 4 ? g : -g), dN);
          Mat3 J = Mat3::Zero();
          for (int a = 0; a < 8; ++a)
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) J(i, j) += model.coords[c[a]][i] * dN[a][j];
          worst = std::min(worst, J.determinant());
        }
      }
      if (!(worst > 0.0)) {
        std::ostringstream m;
        m << "element " << b.element_ids[e] << " (part " << b.part_id
          << ") is inverted or degenerate in the input (Jacobian " << worst
          << " <= 0); check its node order";
        fail(where.at(b.element_ids[e]), m.str());
      }
    }
  }
}
}  // namespace keywords

using detail::Line;
using keywords::Block;
using keywords::Reader;

namespace {

// With the _TITLE or _ID option stripped: the keyword's base name when it takes the option.
bool takes_title(const std::string& base) {
  const keywords::Keyword* k = keywords::find(base);
  return k && k->title;
}
bool takes_id(const std::string& base) {
  const keywords::Keyword* k = keywords::find(base);
  return k && k->id;
}

Model read(const std::string& name, const std::string* text, const ReadOptions& opt) {
  detail::LoadResult loaded = detail::load_lines(name, text);
  Reader rd;
  rd.opt = opt;
  std::vector<Block> blocks;
  for (Line& l : loaded.lines) {
    l.params = &rd.params;
    std::size_t b = l.text.find_first_not_of(' ');
    if (b != std::string::npos && l.text[b] == '*') {
      const std::string kw = detail::parse_keyword_line(detail::trim(l.text)).name;
      Block blk{kw, false, false, &l, {}, {}};
      if (kw.size() > 6 && kw.compare(kw.size() - 6, 6, "_TITLE") == 0 &&
          takes_title(kw.substr(0, kw.size() - 6))) {
        blk.name = kw.substr(0, kw.size() - 6);
        blk.has_title = true;
      } else if (kw.size() > 3 && kw.compare(kw.size() - 3, 3, "_ID") == 0 &&
                 takes_id(kw.substr(0, kw.size() - 3))) {
        blk.name = kw.substr(0, kw.size() - 3);
        blk.has_id = true;
      }
      blocks.push_back(std::move(blk));
    } else {
      const bool is_blank = b == std::string::npos;
      if (blocks.empty()) {
        if (is_blank) continue;
        throw InputError(l.where(), "data card before the first keyword (expected *KEYWORD)");
      }
      blocks.back().all_cards.push_back(&l);
      if (!is_blank) blocks.back().cards.push_back(&l);
    }
  }
  if (blocks.empty())
    throw InputError(name, "no keyword found: the deck is empty or not an LS-DYNA keyword deck");
  for (Block& b : blocks) {
    while (!b.all_cards.empty() && detail::trim(b.all_cards.back()->text).empty())
      b.all_cards.pop_back();
    const keywords::Keyword* k = keywords::find(b.name);
    if (!k || !k->read) {
      if (!opt.skip_unsupported) {
        const std::string why = refusal_reason(b.name);
        throw InputError(b.head->where(), "keyword *" + b.name + " is not supported" +
                                              (why.empty() ? "" : ": " + why) +
                                              " (run with --skip-unsupported to skip it)");
      }
      rd.model.skipped.push_back({b.name, b.head->where()});
      if (opt.skipped) opt.skipped->push_back(rd.model.skipped.back());
      continue;
    }
    k->read(rd, b);
  }
  rd.resolve();
  if (!opt.units.empty()) {
    try {
      convert_to_native(rd.model, unit_system(opt.units));
    } catch (const InputError& e) {
      throw InputError(name, e.what());
    }
  }
  return std::move(rd.model);
}

}  // namespace

Model read_keyword_file(const std::string& path, const ReadOptions& options) {
  return read(path, nullptr, options);
}

Model read_keyword_string(const std::string& text, const std::string& name,
                          const ReadOptions& options) {
  return read(name, &text, options);
}

const char* const* supported_keywords() {
  static std::vector<const char*> names;
  static std::vector<std::string> store;
  if (names.empty()) {
    for (const auto& k : keywords::registry()) store.push_back("*" + k.name);
    for (const auto& s : store) names.push_back(s.c_str());
    names.push_back(nullptr);
  }
  return names.data();
}

}  // namespace seatfe::io
