// The reconfigurable seat (docs/theory/seat.md; geometry and parameters from
// docs/reference/experiment.md).
#include "seatfe/generate/seat.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "seatfe/core/error.hpp"
#include "seatfe/mesh/box_mesh.hpp"
#include "seatfe/mesh/exterior_faces.hpp"

namespace seatfe::generate {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void require(bool ok, const std::string& param, const std::string& what) {
  if (!ok) throw InputError("seat", param + ": " + what);
}

/// Local x and z of a support tilted by t (MS-1): x = (cos t, 0, sin t), z = (-sin t, 0, cos t).
std::pair<Vec3, Vec3> frame(double tilt_deg) {
  const double t = tilt_deg * kDeg;
  return {Vec3(std::cos(t), 0.0, std::sin(t)), Vec3(-std::sin(t), 0.0, std::cos(t))};
}

void check_cushion(const CushionSpec& c, const std::string& name) {
  require(c.length > 0 && c.width > 0 && c.thickness > 0, name,
          "length, width and thickness must be > 0 mm");
  require(c.element_size > 0 && c.element_size <= std::min(c.length, c.width), name,
          "element_size must be > 0 and no larger than the cushion");
  require(c.thickness_divisions >= 1, name, "thickness_divisions must be >= 1");
  require(c.elform == 1 || c.elform == 2, name, "elform must be 1 or 2");
  require(c.friction >= 0.0, name, "friction must be >= 0");
  require(c.foam.curve.a.size() >= 2 && c.foam.curve.a.size() == c.foam.curve.o.size(),
          name + ".foam", "a curve of at least two points is required (data/foam)");
  require(c.foam.stress_scale > 0, name + ".foam", "stress_scale must be > 0");
  require(c.foam.hu > 0 && c.foam.hu <= 1, name + ".foam", "HU must be in (0, 1]");
  require(c.foam.shape > 0, name + ".foam", "SHAPE must be > 0");
  require(c.foam.density > 0, name + ".foam", "density must be > 0");
}

struct Ids {
  Id next;
  Id take() { return next++; }
};

Cushion add_cushion(Model& m, const CushionSpec& c, measure::Support which, double tilt, Ids& ids,
                    Id& node_id, Id& elem_id) {
  Cushion out;
  out.support = which;
  out.tilt_deg = tilt;
  out.friction = c.friction;
  const auto [ex, ez] = frame(tilt);
  out.ex = ex;
  out.ez = ez;
  const Vec3 ey = Vec3::UnitY();
  const bool pan = which == measure::Support::SeatPan;
  // material, curve (SFO = the stress scale), section, part
  const Id cid = ids.take(), mid = ids.take(), sid = ids.take(), pid = ids.take();
  Curve curve = c.foam.curve;
  curve.id = cid;
  curve.sfo = c.foam.stress_scale;
  curve.title = std::string(pan ? "seat pan" : "backrest") + " foam, stress x " +
                std::to_string(c.foam.stress_scale);
  m.curves.push_back(curve);
  LowDensityFoam f;
  f.curve_id = cid;
  f.hu = c.foam.hu;
  f.shape = c.foam.shape;
  f.damp = c.foam.damp;
  // E: the scaled curve's first slope unless given (SE-2)
  f.E = c.foam.tension_modulus > 0 ? c.foam.tension_modulus
                                   : curve.sfo * curve.o.front() / curve.a.front();
  m.materials.push_back({mid, pan ? "seat pan foam" : "backrest foam", c.foam.density, f});
  m.sections.push_back({sid, c.elform, 0.1});
  m.parts.push_back({pid, pan ? "seat pan cushion" : "backrest cushion", sid, mid});
  out.part_id = pid;
  // the block in its local frame: seat pan x in [0, L], z in [-T, 0]; backrest x in [-T, 0],
  // z in [0, L]; y in [-W/2, W/2] (SE-1)
  const int nl = std::max(1, static_cast<int>(std::lround(c.length / c.element_size)));
  const int nw = std::max(1, static_cast<int>(std::lround(c.width / c.element_size)));
  BoxSpec b;
  b.part_id = pid;
  b.first_node_id = node_id;
  b.first_element_id = elem_id;
  if (pan) {
    b.origin = Vec3(0, -0.5 * c.width, -c.thickness);
    b.size = Vec3(c.length, c.width, c.thickness);
    b.divisions = {nl, nw, c.thickness_divisions};
  } else {
    b.origin = Vec3(-c.thickness, -0.5 * c.width, 0);
    b.size = Vec3(c.thickness, c.width, c.length);
    b.divisions = {c.thickness_divisions, nw, nl};
  }
  const std::size_t first = m.num_nodes();
  const BoxGrid g = add_box(m, b);
  node_id += static_cast<Id>(m.num_nodes() - first);
  elem_id += static_cast<Id>(m.blocks.back().size());
  for (std::size_t i = first; i < m.num_nodes(); ++i) {
    const Vec3 l = m.coords[i];
    m.coords[i] = l.x() * ex + l.y() * ey + l.z() * ez;  // x_G = R(t) x_L about O (MS-1)
  }
  const auto top = g.face(pan ? 2 : 0, 1);
  out.bottom_nodes = g.face(pan ? 2 : 0, 0);
  out.normal = pan ? ez : ex;
  // bottom on its fixed rigid plate: every degree of freedom held (SE-1)
  const Id bottom_set = ids.take();
  m.node_sets.push_back(
      {bottom_set, std::string(pan ? "seat pan" : "backrest") + " bottom", out.bottom_nodes});
  m.spcs.push_back({bottom_set, out.bottom_nodes, {true, true, true}});
  // top faces as a segment set (outward)
  const std::set<int> top_set(top.begin(), top.end());
  SegmentSet ss;
  ss.id = ids.take();
  ss.title = std::string(pan ? "seat pan" : "backrest") + " top";
  for (const auto& face : exterior_faces(m, {pid})) {
    bool on_top = true;
    for (int a = 0; a < face.num_nodes; ++a) on_top = on_top && top_set.count(face.nodes[a]);
    if (on_top) ss.segments.push_back(face.nodes);
  }
  out.top_segment_set = ss.id;
  m.segment_sets.push_back(std::move(ss));
  // the 48 x 48 mat, centred laterally, from the rear (seat pan) or bottom (backrest) edge;
  // rows along u, u x v the outward normal (MS-2)
  measure::MatPlacement mat;
  const double half = 0.5 * mat.cols * mat.pitch;
  if (pan) {
    mat.origin = -half * ey;
    mat.u = ex;
    mat.v = ey;
  } else {
    mat.origin = half * ey;
    mat.u = ez;
    mat.v = -ey;
  }
  out.mat = mat;
  return out;
}

}  // namespace

measure::SupportTilts Seat::tilts() const {
  measure::SupportTilts t;
  t.sp = measure::seat_pan_tilt(spec.spa_deg);
  t.sb = measure::backrest_tilt(spec.spa_deg, spec.sp2ba_deg);
  t.fs = foot_tilt_deg;
  return t;
}

const Cushion* Seat::find(measure::Support s) const {
  for (const auto& c : cushions)
    if (c.support == s) return &c;
  return nullptr;
}

Seat add_seat(Model& model, const SeatSpec& spec) {
  require(spec.spa_deg > -45 && spec.spa_deg < 60, "SPA", "expected -45 < SPA < 60 degrees");
  require(spec.sp2ba_deg > 45 && spec.sp2ba_deg < 180, "SP2BA",
          "expected 45 < SP2BA < 180 degrees");
  if (spec.seat_pan) check_cushion(*spec.seat_pan, "seat_pan");
  if (spec.backrest) check_cushion(*spec.backrest, "backrest");
  if (spec.foot_support) {
    const auto& f = *spec.foot_support;
    require(f.length > 0 && f.width > 0, "foot_support", "length and width must be > 0 mm");
    require(std::abs(f.angle_deg) < 80, "foot_support", "expected |angle| < 80 degrees");
    require(f.friction >= 0, "foot_support", "friction must be >= 0");
  }
  // ids must not collide with the model's
  for (const auto& p : model.parts)
    require(p.id < spec.first_id || p.id >= spec.first_id + 100, "first_id",
            "part " + std::to_string(p.id) + " of the model is in the seat's id range");
  for (Id n : model.node_ids)
    require(n < spec.first_node_id, "first_node_id",
            "node " + std::to_string(n) + " of the model is at or above the seat's first node id");

  Seat seat;
  seat.spec = spec;
  Ids ids{spec.first_id};
  Id node_id = spec.first_node_id, elem_id = spec.first_element_id;
  if (spec.seat_pan)
    seat.cushions.push_back(add_cushion(model, *spec.seat_pan, measure::Support::SeatPan,
                                        measure::seat_pan_tilt(spec.spa_deg), ids, node_id,
                                        elem_id));
  if (spec.backrest)
    seat.cushions.push_back(add_cushion(model, *spec.backrest, measure::Support::SeatBack,
                                        measure::backrest_tilt(spec.spa_deg, spec.sp2ba_deg), ids,
                                        node_id, elem_id));
  if (spec.foot_support) {
    const auto& f = *spec.foot_support;
    const auto [ex, ez] = frame(f.angle_deg);
    RigidWall w;
    w.id = static_cast<Id>(model.rigid_walls.size() + 1);
    w.shape = RigidWall::Shape::FlatFinite;
    const Vec3 centre(f.x, 0.0, f.z);
    // tail at the rear-right corner; L along the support's local x, M = n x L lateral (CT-7)
    w.tail = centre - 0.5 * f.length * ex - 0.5 * f.width * Vec3::UnitY();
    w.head = w.tail + ez;
    w.edge = ex;
    w.len_l = f.length;
    w.len_m = f.width;
    w.friction = f.friction;
    // no slave nodes until a body is attached: an empty set of its own
    w.node_set = ids.take();
    model.node_sets.push_back({w.node_set, "foot support slave nodes", {}});
    seat.foot_wall = w.id;
    seat.foot_tilt_deg = f.angle_deg;
    model.rigid_walls.push_back(w);
  }
  return seat;
}

Model build_seat_model(const SeatSpec& spec, Seat* seat) {
  Model m;
  m.title = "seatfe seat SPA " + std::to_string(spec.spa_deg) + " SP2BA " +
            std::to_string(spec.sp2ba_deg);
  Seat s = add_seat(m, spec);
  if (seat) *seat = std::move(s);
  return m;
}

std::vector<measure::SupportLink> attach_body(Model& model, const Seat& seat,
                                              const BodyContact& body) {
  std::vector<measure::SupportLink> links;
  Id next = 1;
  for (const auto& c : model.contacts) next = std::max(next, c.id + 1);
  for (const auto& c : seat.cushions) {
    ContactInterface ci;
    ci.id = next++;
    ci.title = std::string("body on ") +
               (c.support == measure::Support::SeatPan ? "seat pan" : "backrest");
    ci.slave = body.surface;
    ci.master = {SurfaceRef::Kind::SegmentSet, c.top_segment_set};
    ci.fs = ci.fd = c.friction;  // Coulomb, one coefficient (docs/reference/experiment.md)
    ci.sfs = ci.sfm = body.slsfac_scale;
    model.contacts.push_back(ci);
    links.push_back({c.support, "contact", ci.id, true});
  }
  if (seat.foot_wall && body.foot_node_set != 0) {
    for (auto& w : model.rigid_walls)
      if (w.id == *seat.foot_wall) w.node_set = body.foot_node_set;
    links.push_back({measure::Support::FootSupport, "rigid_wall", *seat.foot_wall, true});
  }
  return links;
}

}  // namespace seatfe::generate
