// The seated body as a model: mesh, parts, segment masses, joints, skin and soles
// (docs/theory/body.md, BD-4..8).
#include "seatfe/generate/body.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

#include "body_shape.hpp"
#include "it_sliding.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/element/cavity_load.hpp"
#include "seatfe/generate/tet_mesher.hpp"
#include "seatfe/mesh/exterior_faces.hpp"

namespace seatfe::generate {

namespace {

void require(bool ok, const std::string& param, const std::string& what) {
  if (!ok) throw InputError("body", param + ": " + what);
}

/// Segment -> its mass-share group and its share of the group (de Leva 1996 male segment
/// masses within each of Huang's groups; BD-3).
struct Share {
  const char* group;
  double of_group;
};
Share share(Segment s) {
  // de Leva (1996), male, % body mass: upper trunk 15.96, middle 16.33, lower 11.17; head 6.94;
  // upper arm 2.71, forearm 1.62, hand 0.61; thigh 14.16, shank 4.33, foot 1.37
  constexpr double trunk = 15.96 + 16.33 + 11.17, arm = 2.71 + 1.62 + 0.61,
                   leg = 14.16 + 4.33 + 1.37;
  switch (s) {
    case Segment::Pelvis:
      return {"trunk", 11.17 / trunk};
    case Segment::Lumbar:
      return {"trunk", 16.33 / trunk};
    case Segment::Thorax:
      return {"trunk", 15.96 / trunk};
    case Segment::HeadNeck:
      return {"head", 1.0};
    case Segment::FemurL:
      return {"left lower limb", 14.16 / leg};
    case Segment::FemurR:
      return {"right lower limb", 14.16 / leg};
    case Segment::ShankL:
      return {"left lower limb", (4.33 + 1.37) / leg};
    case Segment::ShankR:
      return {"right lower limb", (4.33 + 1.37) / leg};
    case Segment::UpperArmL:
      return {"left upper limb", 2.71 / arm};
    case Segment::UpperArmR:
      return {"right upper limb", 2.71 / arm};
    case Segment::ForearmL:
      return {"left upper limb", (1.62 + 0.61) / arm};
    default:
      return {"right upper limb", (1.62 + 0.61) / arm};
  }
}

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a) / 6.0;
}

}  // namespace

const char* to_string(Segment s) {
  static const char* names[kSegments] = {"pelvis",          "lumbar spine", "thorax",
                                         "head and neck",   "left femur",   "right femur",
                                         "left shank",      "right shank",  "left upper arm",
                                         "right upper arm", "left forearm", "right forearm"};
  return names[static_cast<int>(s)];
}

BodySpec::BodySpec() {
  // joint springs (BD-6): estimates, see docs/theory/body.md. No joint dampers: the light
  // bones (a lumbar segment is a few hundred grams) would need a step below c / I to stay
  // stable; the settling run's mass damping does their work (study.md, ST-2)
  // lateral bending and twist of the spine: the postural muscles' stiffness, which the model
  // has no muscles for (BD-6; about 1.8e6 N mm/rad from Gardner-Morse and Stokes 2001):
  // with 1e5 the seated trunk tips sideways, its weight's moment outgrowing the two joints
  spine = {5000.0, 0.0, 1.0e5, 0.0, 1.0e6};
  neck = {5000.0, 0.0, 6.0e4, 0.0};
  hip = {5000.0, 0.0, 6.0e4, 0.0};
  knee = {5000.0, 0.0, 4.0e4, 0.0};
  shoulder = {5000.0, 0.0, 1.0e5, 0.0};
  elbow = {5000.0, 0.0, 1.0e5, 0.0};
}

namespace {
/// The abdominal cavity (BD-12): the mesh's faces on the hole the cavity's ellipsoid left in the
/// abdomen (within half a fine element of its surface; the body's exterior is 25 mm or more
/// away), turned to face out of the cavity (the faces' outward normals point into the hole), as
/// a segment set under an *AIRBAG_LINEAR_FLUID (cavity.md), among the body's exterior faces.
/// Returns the flag of each model node on that wall.
std::vector<char> add_cavity(Model& m, const BodySpec& spec,
                             const std::vector<ElementFace>& exterior,
                             const detail::Ellipsoid& cavity, const Vec3& shift, Body& body) {
  std::vector<char> on_wall(m.num_nodes(), 0);
  SegmentSet wall{spec.first_id + 94, "abdominal cavity wall", {}};
  for (const auto& f : exterior) {
    const Vec3 c = (m.coords[f.nodes[0]] + m.coords[f.nodes[1]] + m.coords[f.nodes[2]]) / 3.0;
    if (std::abs(cavity.eval(c - shift)) > 0.5 * spec.fine_size) continue;
    wall.segments.push_back({f.nodes[0], f.nodes[2], f.nodes[1], f.nodes[1]});
    for (int k = 0; k < 3; ++k) on_wall[f.nodes[k]] = 1;
  }
  if (wall.segments.empty())
    throw std::runtime_error("body: the abdominal cavity got no wall (mesh sizes too coarse)");
  body.cavity = spec.first_id + 94;
  body.cavity_faces = wall.segments.size();
  m.segment_sets.push_back(std::move(wall));
  m.cavities.push_back({body.cavity, spec.first_id + 94, spec.cavity_bulk});
  // the volume it encloses (CV-1), as the solvers take it
  body.cavity_volume_mm3 = element::CavityLoad(m, m.cavities.back()).reference_volume();
  return on_wall;
}

/// Membrane skin on the body's exterior (BD-10): one triangle per exterior flesh face (bone
/// faces and the sliding interface's flesh side, on nodes from `first_split_node` on, are
/// inside the body), one part per segment; each segment's bone and flesh density gives up the
/// skin's mass so the segment keeps its mass. `exterior`: the body's exterior faces.
void add_skin(Model& m, const BodySpec& spec, const std::vector<ElementFace>& exterior,
              std::size_t first_split_node, const std::vector<char>& cavity_node,
              const std::array<double, kSegments>& volume, Id first_element, Body& body) {
  const Id sec = spec.first_id + 97, mat = spec.first_id + 59;
  Section sc;
  sc.id = sec;
  sc.elform = 9;  // membrane (EL-M1): no bending
  sc.shell = true;
  sc.thickness = spec.skin_thickness;
  m.sections.push_back(sc);
  m.materials.push_back({mat, "skin", spec.skin_density,
                         NeoHookean{spec.skin_c10, spec.flesh_pr, NeoHookean::Form::Decoupled}});
  Id eid = first_element;
  for (auto& bs : body.segments) {
    bs.skin_part = spec.first_id + 60 + static_cast<Id>(bs.segment);
    m.parts.push_back({bs.skin_part, std::string(to_string(bs.segment)) + " skin", sec, mat});
  }
  for (const auto& f : exterior) {
    const Id pid = m.blocks[f.block].part_id;
    const auto it = std::find_if(body.segments.begin(), body.segments.end(),
                                 [&](const BodySegment& b) { return b.flesh_part == pid; });
    if (it == body.segments.end()) continue;  // a bone's face: no skin on a rigid body
    if (std::any_of(f.nodes.begin(), f.nodes.begin() + 3,
                    [&](int q) { return static_cast<std::size_t>(q) >= first_split_node; }))
      continue;  // the sliding interface's flesh side, inside the body
    if (!cavity_node.empty() && std::all_of(f.nodes.begin(), f.nodes.begin() + 3,
                                            [&](int q) { return cavity_node[q] != 0; }))
      continue;  // the abdominal cavity's wall (BD-12), inside the body
    const Vec3 a = m.coords[f.nodes[0]], b = m.coords[f.nodes[1]], c = m.coords[f.nodes[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    m.shells.push_back({eid++, it->skin_part, {f.nodes[0], f.nodes[1], f.nodes[2], f.nodes[2]}, 3});
    it->skin_area += area;
    it->skin_kg += spec.skin_density * spec.skin_thickness * area * 1e3;  // rho t A (EL-M6)
    ++it->skin_elements;
  }
  for (auto& bs : body.segments) {
    if (bs.skin_kg >= bs.mass_kg)
      throw std::runtime_error(std::string("body: the ") + to_string(bs.segment) +
                               " skin weighs more than the segment (skin_thickness too large)");
    bs.density = (bs.mass_kg - bs.skin_kg) * 1e-3 /
                 volume[static_cast<int>(bs.segment)];  // t/mm^3 (BD-3, BD-10)
    for (auto& mt : m.materials)
      if (mt.id == bs.bone_part || mt.id == bs.flesh_part) mt.density = bs.density;
  }
}
/// Refuses impossible specs and ids already in the model (InputError, naming the parameter).
void check_spec(const Model& m, const BodySpec& spec, const BodyPosture& posture) {
  require(
      spec.fine_size > 0 && spec.coarse_size >= spec.fine_size && spec.limb_size >= spec.fine_size,
      "mesh sizes", "need 0 < fine_size <= coarse_size, limb_size");
  require(spec.flesh_c10 > 0, "flesh_c10", "must be > 0 MPa");
  require(spec.flesh_pr > 0 && spec.flesh_pr < 0.5, "flesh_pr", "must be in (0, 0.5)");
  require(spec.release_gap >= 0, "release_gap", "must be >= 0 mm");
  require(spec.skin_thickness >= 0 && spec.skin_thickness <= 5, "skin_thickness",
          "expected 0 (no skin) to 5 mm");
  require(spec.skin_c10 > 0, "skin_c10", "must be > 0 MPa");
  require(spec.cavity_bulk > 0, "cavity_bulk", "must be > 0 MPa");
  require(spec.skin_density > 0, "skin_density", "must be > 0 t/mm^3");
  require(spec.thigh_girth_scale >= 0.7 && spec.thigh_girth_scale <= 1.5, "thigh_girth_scale",
          "expected 0.7 to 1.5");
  require(spec.lumbar_setback >= 0 && spec.lumbar_setback <= 60, "lumbar_setback",
          "expected 0 to 60 mm");
  require(spec.cleft_blend < 0 || (spec.cleft_blend >= 1 && spec.cleft_blend <= 50), "cleft_blend",
          "expected 1 to 50 mm (or < 0: the flesh's blend)");
  require(posture.spa_deg >= -5 && posture.spa_deg <= 30, "spa_deg", "expected -5 to 30 degrees");
  require(posture.sp2ba_deg >= 90 && posture.sp2ba_deg <= 130, "sp2ba_deg",
          "expected 90 to 130 degrees");
  require(std::abs(posture.foot_angle_deg) <= 45, "foot_angle_deg", "expected -45 to 45 degrees");
  for (const auto& p : m.parts)
    require(p.id < spec.first_id || p.id >= spec.first_id + 100, "first_id",
            "part " + std::to_string(p.id) + " is already in the model");
}

/// The labelled domain of the body's shape meshed by CGAL (BD-5).
TetMesh mesh_body(const detail::BodyShape& shape, const BodySpec& spec) {
  LabelledDomain dom;
  dom.label = [&shape](const Vec3& p) { return shape.label(p); };
  dom.size = [&shape](const Vec3& p) { return shape.size(p); };
  dom.lo = shape.lo;
  dom.hi = shape.hi;
  dom.facet_distance = spec.facet_distance;
  dom.seed = spec.seed;
  for (int s = 0; s < kSegments; ++s) dom.free_labels.push_back(2 + s);
  for (const auto* group : {&shape.bones, &shape.flesh})
    for (const auto& solid : *group) dom.seeds.push_back(solid.inside_point());
  if (shape.has_cavity()) dom.seeds.push_back(shape.cavity.centre);  // its wall found from inside
  return mesh_labelled_domain(dom);
}

/// The smooth blends bulge the skin past the solids it was placed with: moves the body (in the
/// sagittal plane) until its lowest point is the release gap above the seat pan and its rearmost
/// the backrest gap (the release gap unless set) in front of the backrest (BD-8); returns the
/// shift.
Vec3 place_body(TetMesh& mesh, const detail::BodyShape& shape, const BodySpec& spec) {
  Vec3 shift = Vec3::Zero();
  const Mat3& R = shape.pan_to_global;
  const Vec3 ez = R.col(2), nb = R * shape.n_back;
  for (int it = 0; it < 20; ++it) {
    double zmin = 1e300, tmin = 1e300;
    for (const Vec3& p : mesh.points) {
      // the part of the body over the seat pan counts for the seat (not the legs beyond it)
      if ((p + shift).dot(R.col(0)) < shape.knee_hollow_x - 40.0)
        zmin = std::min(zmin, (p + shift).dot(ez));
      // only the part of the body at the backrest's height counts for the back
      if ((p + shift).dot(R * shape.u_back) > 60.0) tmin = std::min(tmin, (p + shift).dot(nb));
    }
    const double back = spec.backrest_gap >= 0.0 ? spec.backrest_gap : spec.release_gap;
    const double dz = spec.release_gap - zmin, dt = back - tmin;
    if (std::abs(dz) < 1e-3 && std::abs(dt) < 1e-3) break;
    shift += dz * ez + dt * nb;
  }
  for (Vec3& p : mesh.points) p += shift;
  return shift;
}

/// Each tetrahedron's segment: its bone's, or the flesh solid it lies deepest in; flesh cells
/// whose four nodes all lie on one bone join that bone. With the segments' volumes.
struct CellSegments {
  std::vector<Segment> seg;
  std::vector<bool> bone;
  std::array<double, kSegments> volume{};
};

CellSegments assign_segments(const TetMesh& mesh, const detail::BodyShape& shape) {
  CellSegments cells;
  std::vector<Segment>& seg = cells.seg;
  std::vector<bool>& bone = cells.bone;
  std::array<double, kSegments>& volume = cells.volume;
  seg.resize(mesh.tets.size());
  bone.resize(mesh.tets.size());
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    const auto& t = mesh.tets[e];
    const Vec3 c =
        0.25 * (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]] + mesh.points[t[3]]);
    bone[e] = mesh.labels[e] >= 2;
    seg[e] = bone[e] ? static_cast<Segment>(mesh.labels[e] - 2) : shape.flesh_segment(c);
    volume[static_cast<int>(seg[e])] +=
        tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
  }
  // flesh cells whose four nodes all lie on one bone move with it: they join the bone
  std::vector<int> bone_of(mesh.points.size(), -1);
  for (std::size_t e = 0; e < mesh.tets.size(); ++e)
    if (bone[e])
      for (int q : mesh.tets[e]) bone_of[q] = static_cast<int>(seg[e]);
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    if (bone[e]) continue;
    const auto& t = mesh.tets[e];
    const int b0 = bone_of[t[0]];
    if (b0 >= 0 && bone_of[t[1]] == b0 && bone_of[t[2]] == b0 && bone_of[t[3]] == b0) {
      const double v =
          tet_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
      volume[static_cast<int>(seg[e])] -= v;
      seg[e] = static_cast<Segment>(b0);
      volume[b0] += v;
      bone[e] = true;
    }
  }
  return cells;
}

/// The flesh around the ITs slides on the pelvis (BD-9): its side of the interface gets its own
/// nodes, joined to the bone by a frictionless tiebreak contact (add_sliding_contact).
detail::SlidingSplit split_at_its(TetMesh& mesh, const CellSegments& cells,
                                  const detail::BodyShape& shape, const Vec3& shift,
                                  const BodySpec& spec) {
  detail::SlidingSplit sliding;
  if (spec.it_sliding_radius <= 0.0) return sliding;
  std::vector<int> label(cells.seg.size());
  for (std::size_t e = 0; e < cells.seg.size(); ++e) label[e] = static_cast<int>(cells.seg[e]);
  return detail::split_flesh_from_bone(mesh, cells.bone, label, static_cast<int>(Segment::Pelvis),
                                       {shape.it_apex[0] + shift, shape.it_apex[1] + shift},
                                       spec.it_sliding_radius);
}

/// The sections, and each segment's bone and flesh part, material and element block; segment
/// masses are Huang's group shares normalised to the body mass (BD-3), split within a group after
/// de Leva, one density per segment giving each exactly. Returns the block of each segment's bone
/// (2 s) and flesh (2 s + 1).
std::array<std::size_t, 2 * kSegments> add_segments(Model& m, const BodySpec& spec,
                                                    const CellSegments& cells, Body& body) {
  std::map<std::string, double> group_kg;
  for (const auto& sm : segment_masses(spec.dims.mass_kg)) {
    std::string g = sm.segment;
    group_kg[g] = sm.mass_kg;
  }
  const Id sec_tet = spec.first_id + 98, sec_beam = spec.first_id + 99;
  m.sections.push_back({sec_tet, spec.flesh_elform, 0.1});
  {
    Section s;
    s.id = sec_beam;
    s.elform = 6;
    s.beam = true;
    m.sections.push_back(s);
  }
  std::array<std::size_t, 2 * kSegments> block_of{};
  for (int s = 0; s < kSegments; ++s) {
    const Segment sg = static_cast<Segment>(s);
    const Share sh = share(sg);
    const auto it = group_kg.find(sh.group);
    if (it == group_kg.end())
      throw std::logic_error("body: no mass group " + std::string(sh.group));
    BodySegment bs;
    bs.segment = sg;
    bs.group = sh.group;
    bs.mass_kg = it->second * sh.of_group;
    if (cells.volume[s] <= 0.0)
      throw std::runtime_error(std::string("body: segment ") + to_string(sg) +
                               " got no elements (mesh sizes too coarse)");
    bs.density = bs.mass_kg * 1e-3 / cells.volume[s];  // t/mm^3
    bs.bone_part = spec.first_id + 2 * s;
    bs.flesh_part = spec.first_id + 2 * s + 1;
    m.materials.push_back({bs.bone_part, std::string(to_string(sg)) + " bone", bs.density,
                           RigidMaterial{1.0, 0.3, 0, 0, 0}});
    const bool limb = sg == Segment::HeadNeck || sg == Segment::UpperArmL ||
                      sg == Segment::UpperArmR || sg == Segment::ForearmL ||
                      sg == Segment::ForearmR;
    NeoHookean nh{spec.flesh_c10 * (limb ? spec.limb_flesh_scale : 1.0), spec.flesh_pr,
                  spec.flesh_form};
    m.materials.push_back({bs.flesh_part, std::string(to_string(sg)) + " flesh", bs.density, nh});
    m.parts.push_back({bs.bone_part, std::string(to_string(sg)) + " bone", sec_tet, bs.bone_part});
    m.parts.push_back(
        {bs.flesh_part, std::string(to_string(sg)) + " flesh", sec_tet, bs.flesh_part});
    for (int k = 0; k < 2; ++k) {
      ElementBlock eb;
      eb.type = ElementType::Tet4;
      eb.part_id = k == 0 ? bs.bone_part : bs.flesh_part;
      block_of[2 * s + k] = m.blocks.size();
      m.blocks.push_back(eb);
    }
    body.bone_parts.push_back(bs.bone_part);
    body.flesh_parts.push_back(bs.flesh_part);
    body.mass_kg += bs.mass_kg;
    body.segments.push_back(bs);
  }
  return block_of;
}

/// The tetrahedra into their blocks in Morton order of their centroids (5 mm cells): neighbours
/// in the mesh are neighbours in memory, which the solvers' chunk colouring and caches need.
void add_elements(Model& m, const BodySpec& spec, const TetMesh& mesh, const CellSegments& cells,
                  const std::array<std::size_t, 2 * kSegments>& block_of, std::size_t n0,
                  const detail::BodyShape& shape, Body& body) {
  std::vector<std::pair<std::uint64_t, std::size_t>> order(mesh.tets.size());
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    const auto& t = mesh.tets[e];
    const Vec3 c =
        0.25 * (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]] + mesh.points[t[3]]);
    std::uint64_t key = 0;
    std::array<std::uint64_t, 3> q{};
    for (int k = 0; k < 3; ++k)
      q[k] = static_cast<std::uint64_t>(std::max(0.0, (c[k] - shape.lo[k]) / 5.0)) & 0x1fffff;
    for (int bit = 20; bit >= 0; --bit)
      for (int k = 0; k < 3; ++k) key = (key << 1) | ((q[k] >> bit) & 1u);
    order[e] = {key, e};
  }
  std::sort(order.begin(), order.end());
  Id eid = spec.first_element_id;
  body.min_quality = 1.0;
  for (const auto& [key, e] : order) {
    const int s = static_cast<int>(cells.seg[e]);
    ElementBlock& eb = m.blocks[block_of[2 * s + (cells.bone[e] ? 0 : 1)]];
    eb.element_ids.push_back(eid++);
    const auto& t = mesh.tets[e];
    for (int q = 0; q < 4; ++q) eb.connectivity.push_back(static_cast<int>(n0) + t[q]);
    (cells.bone[e] ? body.segments[s].bone_elements : body.segments[s].flesh_elements)++;
    if (!cells.bone[e])
      body.min_quality = std::min(
          body.min_quality,
          tet_quality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]));
  }
  for (const auto& bs : body.segments)
    if (bs.bone_elements == 0)
      throw std::runtime_error(std::string("body: the ") + to_string(bs.segment) +
                               " bone got no elements (fine_size too coarse for it)");
  // drop empty blocks (a segment without flesh elements)
  std::erase_if(m.blocks, [](const ElementBlock& eb) { return eb.element_ids.empty(); });
}

/// The joints: two coincident nodes, each carried by one bone, joined by a discrete beam (BD-6).
/// Returns the next free element id.
Id add_joints(Model& m, const BodySpec& spec, const TetMesh& mesh, const detail::BodyShape& shape,
              const Vec3& shift, Body& body) {
  Id nid = spec.first_node_id + static_cast<Id>(mesh.points.size());
  Id beam_id = spec.first_element_id + static_cast<Id>(mesh.tets.size());
  std::map<const JointSpec*, Id> beam_part;
  for (const auto& jp : shape.joints) {
    auto [it, fresh] =
        beam_part.try_emplace(jp.spec, spec.first_id + 40 + static_cast<Id>(beam_part.size()));
    if (fresh) {
      const JointSpec& js = *jp.spec;
      LinearDiscreteBeam law;
      law.tk = Vec3::Constant(js.k_trans);
      law.td = Vec3::Constant(js.c_trans);
      const double off = js.k_rot_off > 0.0 ? js.k_rot_off : js.k_rot;
      law.rk = Vec3(off, js.k_rot, off);  // frame global at t = 0 (RB-5): y is the lateral axis
      law.rd = Vec3::Constant(js.c_rot);
      m.materials.push_back({it->second, "joint " + jp.name, 0.0, law});
      m.parts.push_back({it->second, "joints like " + jp.name, spec.first_id + 99, it->second});
    }
    const int na = static_cast<int>(m.num_nodes());
    for (int k = 0; k < 2; ++k) {
      m.node_ids.push_back(nid++);
      m.coords.push_back(jp.position + shift);
    }
    m.extra_nodes.push_back({body.segments[static_cast<int>(jp.a)].bone_part, 0, {na}});
    m.extra_nodes.push_back({body.segments[static_cast<int>(jp.b)].bone_part, 0, {na + 1}});
    m.beams.push_back({beam_id, it->second, na, na + 1});
    body.joints.push_back({jp.name, jp.a, jp.b, jp.position + shift, beam_id, it->second});
    ++beam_id;
  }
  return beam_id;
}

/// The sliding interface's tiebreak contact (BD-9, CT-9): the flesh's faces on the pelvis
/// slide on the bone's, frictionless, the normal gap held.
void add_sliding_contact(Model& m, const BodySpec& spec, const detail::SlidingSplit& sliding,
                         std::size_t n0, Body& body) {
  if (sliding.flesh_faces.empty()) return;
  const auto n0i = static_cast<int>(n0);
  SegmentSet flesh{spec.first_id + 92, "flesh on the pelvis around the ITs", {}};
  SegmentSet pelvis{spec.first_id + 93, "pelvis under the flesh around the ITs", {}};
  for (std::size_t k = 0; k < sliding.flesh_faces.size(); ++k) {
    const auto& f = sliding.flesh_faces[k];
    const auto& b = sliding.bone_faces[k];
    flesh.segments.push_back({n0i + f[0], n0i + f[1], n0i + f[2], n0i + f[2]});
    pelvis.segments.push_back({n0i + b[0], n0i + b[1], n0i + b[2], n0i + b[2]});
  }
  m.segment_sets.push_back(std::move(flesh));
  m.segment_sets.push_back(std::move(pelvis));
  ContactInterface ci;
  ci.id = 1;
  for (const auto& c : m.contacts) ci.id = std::max(ci.id, c.id + 1);
  ci.title = "flesh sliding on the pelvis at the ITs";
  ci.slave = {SurfaceRef::Kind::SegmentSet, spec.first_id + 92};
  ci.master = {SurfaceRef::Kind::SegmentSet, spec.first_id + 93};
  ci.tiebreak = true;  // OPTION 4: the normal gap held, frictionless sliding (CT-9)
  ci.sfs = ci.sfm = spec.it_sliding_penalty_scale;
  m.contacts.push_back(ci);
  body.it_sliding_contact = ci.id;
  body.it_sliding_nodes = sliding.new_nodes;
  body.it_sliding_faces = sliding.flesh_faces.size();
}

/// The foot support plane, the release gap below the lowest sole node, and the soles' node set
/// (the feet's exterior nodes within 12 mm of the release gap above it); returns its centre.
Vec3 add_soles(Model& m, const BodySpec& spec, const detail::BodyShape& shape, const Vec3& shift,
               Body& body) {
  Vec3 sole_centre = shape.sole_centre + shift;
  {
    double lowest = 1e300;
    for (const auto& f :
         exterior_faces(m, {body.segments[6].flesh_part, body.segments[7].flesh_part}))
      for (int q = 0; q < f.num_nodes; ++q)
        lowest = std::min(lowest, (m.coords[f.nodes[q]] - sole_centre).dot(shape.foot_normal));
    sole_centre += (lowest - spec.release_gap) * shape.foot_normal;
  }
  std::set<int> sole;
  std::vector<Id> feet{body.segments[6].flesh_part, body.segments[6].bone_part,
                       body.segments[7].flesh_part, body.segments[7].bone_part};
  for (const auto& f : exterior_faces(m, feet))
    for (int q = 0; q < f.num_nodes; ++q) {
      const int nd = f.nodes[q];
      if ((m.coords[nd] - sole_centre).dot(shape.foot_normal) < spec.release_gap + 12.0)
        sole.insert(nd);
    }
  body.foot_node_set = spec.first_id + 91;
  m.node_sets.push_back({body.foot_node_set, "soles", {sole.begin(), sole.end()}});
  return sole_centre;
}

}  // namespace

Body add_body(Model& m, const BodySpec& spec, const BodyPosture& posture) {
  check_spec(m, spec, posture);
  const auto t0 = std::chrono::steady_clock::now();
  const detail::BodyShape shape = detail::body_shape(spec, posture);
  TetMesh mesh = mesh_body(shape, spec);
  const Vec3 shift = place_body(mesh, shape, spec);
  Body body;
  body.mesh_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const CellSegments cells = assign_segments(mesh, shape);
  const detail::SlidingSplit sliding = split_at_its(mesh, cells, shape, shift, spec);
  const std::size_t n0 = m.num_nodes();
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    m.node_ids.push_back(spec.first_node_id + static_cast<Id>(i));
    m.coords.push_back(mesh.points[i]);
  }
  const auto block_of = add_segments(m, spec, cells, body);
  add_elements(m, spec, mesh, cells, block_of, n0, shape, body);
  const Id first_skin_element = add_joints(m, spec, mesh, shape, shift, body);
  // the skin: the exterior of every body part; the soles: its nodes near the foot support
  std::vector<Id> all = body.flesh_parts;
  all.insert(all.end(), body.bone_parts.begin(), body.bone_parts.end());
  // the exterior faces, once for the cavity's wall and the skin (the cavity adds no element)
  const std::vector<ElementFace> exterior = shape.has_cavity() || spec.skin_thickness > 0.0
                                                ? exterior_faces(m, all)
                                                : std::vector<ElementFace>{};
  const std::vector<char> cavity_node =
      shape.has_cavity() ? add_cavity(m, spec, exterior, shape.cavity, shift, body)
                         : std::vector<char>{};
  if (spec.skin_thickness > 0.0)
    add_skin(m, spec, exterior, n0 + mesh.points.size() - sliding.new_nodes, cavity_node,
             cells.volume, first_skin_element, body);
  body.part_set = spec.first_id + 90;
  m.part_sets.push_back({body.part_set, "body", all});
  add_sliding_contact(m, spec, sliding, n0, body);
  const Vec3 sole_centre = add_soles(m, spec, shape, shift, body);
  body.it_apex = {shape.it_apex[0] + shift, shape.it_apex[1] + shift};
  body.pan_to_global = shape.pan_to_global;
  body.placement_shift = shift;
  body.tissue_under_it_mm = shape.tissue_under_it;
  body.pan_length_mm = shape.knee_hollow_x - 40.0;
  body.foot_support.x = sole_centre.x();
  body.foot_support.z = sole_centre.z();
  body.foot_support.angle_deg = posture.foot_angle_deg;
  body.nodes = mesh.points.size();  // the sliding interface's flesh copies included
  body.elements = mesh.tets.size();
  return body;
}

SeatSpec seat_for_body(const SeatSpec& base, const Body& body) {
  SeatSpec s = base;
  if (s.seat_pan) s.seat_pan->length = body.pan_length_mm;
  if (s.foot_support) {
    s.foot_support->x = body.foot_support.x;
    s.foot_support->z = body.foot_support.z;
    s.foot_support->angle_deg = body.foot_support.angle_deg;
  }
  return s;
}

}  // namespace seatfe::generate
