// The seated body (body.md, BD-3..8) on a coarse mesh: segment masses, IT geometry, tissue
// under the ITs, clearance from the seat, the fitted seat, joints the solvers accept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "seatfe/core/error.hpp"
#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/generate/body.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "seatfe/measure/tissue_roi.hpp"
#include "seatfe/mesh/exterior_faces.hpp"
#include "seatfe/solve/explicit_solver.hpp"

using namespace seatfe;

namespace {

generate::BodySpec coarse_spec() {
  generate::BodySpec s;
  s.fine_size = 16.0;
  s.coarse_size = 36.0;
  s.limb_size = 48.0;
  s.facet_distance = 2.5;
  return s;
}

struct Built {
  Model model;
  generate::Body body;
};

const Built& spa10() {
  static const Built b = [] {
    Built o;
    generate::BodyPosture p;
    p.spa_deg = 10.0;
    o.body = generate::add_body(o.model, coarse_spec(), p);
    return o;
  }();
  return b;
}

/// Mass of every element of the parts, from density and volume (independent of the builder).
std::map<Id, double> part_masses(const Model& m) {
  std::map<Id, double> out;
  for (std::size_t k = 0; k < m.blocks.size(); ++k) {
    const auto& eb = m.blocks[k];
    const double rho = m.find_material(m.find_part(eb.part_id)->material_id)->density;
    for (std::size_t e = 0; e < eb.size(); ++e) out[eb.part_id] += rho * reference_volume(m, k, e);
  }
  for (const auto& sh : m.shells) {  // membranes: rho t A (EL-M6)
    const Part* p = m.find_part(sh.part_id);
    const Vec3 a = m.coords[std::size_t(sh.nodes[0])], b = m.coords[std::size_t(sh.nodes[1])],
               c = m.coords[std::size_t(sh.nodes[2])];
    out[sh.part_id] += m.find_material(p->material_id)->density *
                       m.find_section(p->section_id)->thickness * 0.5 * (b - a).cross(c - a).norm();
  }
  return out;
}

}  // namespace

TEST(Body, TotalMassExactAndGroupSharesAsHuang) {
  const auto& b = spa10();
  const auto pm = part_masses(b.model);
  std::map<std::string, double> group;
  double total = 0.0;
  for (const auto& s : b.body.segments) {
    double kg = 0.0;
    for (Id p : {s.bone_part, s.flesh_part, s.skin_part})
      if (pm.count(p)) kg += pm.at(p) * 1e3;
    EXPECT_NEAR(kg, s.mass_kg, 1e-9 * 80.0) << generate::to_string(s.segment);
    group[s.group] += kg;
    total += kg;
  }
  EXPECT_NEAR(total, 80.0, 1e-9);
  // docs/reference/experiment.md: head 7.4, each upper limb 4.4, trunk 51.5, each lower limb 16.2 %
  const std::map<std::string, double> share{{"head", 7.4},
                                            {"trunk", 51.5},
                                            {"left upper limb", 4.4},
                                            {"right upper limb", 4.4},
                                            {"left lower limb", 16.2},
                                            {"right lower limb", 16.2}};
  for (const auto& [g, pct] : share)
    EXPECT_NEAR(100.0 * group.at(g) / total, pct, 0.5 * pct / 100.0) << g;
}

TEST(Body, IschialTuberositiesAndTissueBelowThem) {
  const auto& b = spa10();
  EXPECT_NEAR((b.body.it_apex[0] - b.body.it_apex[1]).norm(), 112.0, 1e-6);
  // the tissue straight below an IT, measured on the mesh (MS-7 with a thin ROI): 40 mm, within
  // the facet approximation (2.5 mm here) of the skin and of the bone
  const Id pelvis = b.body.segments[0].bone_part;
  const auto flesh = measure::boundary_triangles(b.model, b.body.flesh_parts);
  const auto bone = measure::boundary_triangles(b.model, {pelvis});
  for (const Vec3& a : b.body.it_apex) {
    const auto t = measure::measure_tissue(flesh, bone, {a.x(), a.y(), 4.0}, 3);
    EXPECT_NEAR(t.mean_thickness_mm, 40.0 / std::cos(10.0 * std::acos(-1.0) / 180.0), 3.0);
  }
}

TEST(Body, ReleasedTheGapAboveTheSeatAndFittedSeat) {
  const auto& b = spa10();
  const double a = 10.0 * std::acos(-1.0) / 180.0;
  const Vec3 ez(-std::sin(a), 0, std::cos(a)), ex(std::cos(a), 0, std::sin(a));
  double zmin = 1e300;
  for (std::size_t i = 0; i < b.body.nodes; ++i)
    if (b.model.coords[i].dot(ex) < b.body.pan_length_mm)
      zmin = std::min(zmin, b.model.coords[i].dot(ez));
  EXPECT_NEAR(zmin, 3.0, 1e-2);
  // the foot support the gap under the lowest sole node, its plane at the scenario's angle (0)
  double sole = 1e300;
  for (int n : b.model.find_node_set(b.body.foot_node_set)->nodes)
    sole = std::min(sole, b.model.coords[n].z());
  EXPECT_NEAR(sole - b.body.foot_support.z, 3.0, 1e-6);
  EXPECT_GT(b.model.find_node_set(b.body.foot_node_set)->nodes.size(), 20u);
  // front edge 40 mm behind the knee hollow: the pan is shorter than buttock-popliteal length
  EXPECT_GT(b.body.pan_length_mm, 497.0 - 40.0 - 60.0);
  EXPECT_LT(b.body.pan_length_mm, 497.0 - 40.0);
  generate::SeatSpec seat = generate::seat_for_body(generate::SeatSpec{}, b.body);
  EXPECT_DOUBLE_EQ(seat.seat_pan->length, b.body.pan_length_mm);
  EXPECT_DOUBLE_EQ(seat.foot_support->z, b.body.foot_support.z);
}

TEST(Body, JointsAndBonesAreAcceptedByTheSolverAndTheDeckRoundTrips) {
  const auto& b = spa10();
  EXPECT_EQ(b.body.joints.size(), 11u);
  for (const auto& s : b.body.segments)
    EXPECT_GT(s.bone_elements, 0u) << generate::to_string(s.segment);
  Model m = b.model;
  m.controls.end_time = 1e-3;
  solve::ExplicitSolver ex(m);  // validates bodies, extra nodes and beams
  EXPECT_EQ(ex.rigid_bodies().size(), 12u);
  EXPECT_GT(ex.stable_dt(), 0.0);
  const std::string path = ::testing::TempDir() + "/body.k";
  io::write_keyword_file(m, path);
  const Model r = io::read_keyword_file(path);
  EXPECT_EQ(r.num_nodes(), m.num_nodes());
  EXPECT_EQ(r.num_elements(), m.num_elements());
  EXPECT_EQ(r.beams.size(), m.beams.size());
  EXPECT_EQ(r.extra_nodes.size(), m.extra_nodes.size());
  const auto pm0 = part_masses(m), pm1 = part_masses(r);
  for (const auto& [pid, kg] : pm0) EXPECT_NEAR(pm1.at(pid), kg, 1e-6 * kg) << pid;
  EXPECT_EQ(r.contacts, m.contacts);  // the sliding interface at the ITs
  EXPECT_EQ(r.segment_sets.size(), m.segment_sets.size());
}

TEST(Body, FleshAroundTheItsSlidesOnThePelvis) {
  // BD-9: the default body splits the flesh from the pelvis within 40 mm of the IT apexes
  const auto& b = spa10();
  ASSERT_NE(b.body.it_sliding_contact, 0);
  EXPECT_GT(b.body.it_sliding_nodes, 10u);
  const Model& m = b.model;
  const ContactInterface* ci = nullptr;
  for (const auto& c : m.contacts)
    if (c.id == b.body.it_sliding_contact) ci = &c;
  ASSERT_NE(ci, nullptr);
  EXPECT_TRUE(ci->tiebreak);
  EXPECT_EQ(ci->fs, 0.0);
  const SegmentSet* flesh = m.find_segment_set(ci->slave.id);
  const SegmentSet* bone = m.find_segment_set(ci->master.id);
  ASSERT_TRUE(flesh && bone);
  ASSERT_EQ(flesh->segments.size(), b.body.it_sliding_faces);
  ASSERT_EQ(bone->segments.size(), flesh->segments.size());
  // the two sides: the same triangles in space, near an IT apex; the flesh side on nodes no
  // bone element uses, the bone side on pelvis bone faces
  std::set<int> bone_nodes;
  for (const auto& eb : m.blocks)
    if (eb.part_id == b.body.segments[0].bone_part)
      bone_nodes.insert(eb.connectivity.begin(), eb.connectivity.end());
  for (std::size_t k = 0; k < flesh->segments.size(); ++k) {
    Vec3 cf = Vec3::Zero(), cb = Vec3::Zero();
    for (int q = 0; q < 3; ++q) {
      cf += m.coords[flesh->segments[k][q]] / 3.0;
      cb += m.coords[bone->segments[k][q]] / 3.0;
      EXPECT_TRUE(bone_nodes.count(bone->segments[k][q]));
    }
    EXPECT_LT((cf - cb).norm(), 1e-9);
    const double d = std::min((cf - b.body.it_apex[0]).norm(), (cf - b.body.it_apex[1]).norm());
    EXPECT_LE(d, 40.0 + 1e-9);
    int split = 0;
    for (int q = 0; q < 3; ++q) split += !bone_nodes.count(flesh->segments[k][q]);
    EXPECT_GT(split, 0);
  }
  // every split node is on the interface: the slave side's nodes off the bone are the copies
  // (a body without the interface: NoRegionNoSplit of test_it_sliding.cpp)
  std::set<int> copies;
  for (const auto& seg : flesh->segments)
    for (int q = 0; q < 3; ++q)
      if (!bone_nodes.count(seg[q])) copies.insert(seg[q]);
  EXPECT_EQ(copies.size(), b.body.it_sliding_nodes);
}

TEST(Body, RefusesImpossibleSpecs) {
  Model m;
  generate::BodySpec s = coarse_spec();
  s.fine_size = -1.0;
  EXPECT_THROW(generate::add_body(m, s, {}), InputError);
  s = coarse_spec();
  generate::BodyPosture p;
  p.sp2ba_deg = 60.0;
  EXPECT_THROW(generate::add_body(m, s, p), InputError);
}

// BD-10: the 1 mm membrane skin covers the exterior flesh faces (not the bones, not the
// sliding interface inside), weighs rho t A, and each segment keeps its mass (checked above
// with the skin's parts). Without it the model has no shells and the same segment masses.
TEST(Body, SkinCoversTheFleshExteriorAndKeepsTheMasses) {
  const auto& b = spa10();
  ASSERT_GT(b.body.segments[0].skin_part, 0);
  std::vector<Id> parts = b.body.flesh_parts;
  parts.insert(parts.end(), b.body.bone_parts.begin(), b.body.bone_parts.end());
  std::set<std::array<int, 3>> outside;
  double area = 0.0;
  for (const auto& f : exterior_faces(b.model, parts)) {
    std::array<int, 3> k{f.nodes[0], f.nodes[1], f.nodes[2]};
    std::sort(k.begin(), k.end());
    outside.insert(k);
  }
  std::size_t n = 0;
  for (const auto& sh : b.model.shells) {
    std::array<int, 3> k{sh.nodes[0], sh.nodes[1], sh.nodes[2]};
    std::sort(k.begin(), k.end());
    EXPECT_TRUE(outside.count(k)) << "shell " << sh.id << " is not on the body's exterior";
    const Vec3 p = b.model.coords[std::size_t(sh.nodes[0])],
               q = b.model.coords[std::size_t(sh.nodes[1])],
               r = b.model.coords[std::size_t(sh.nodes[2])];
    area += 0.5 * (q - p).cross(r - p).norm();
    ++n;
  }
  double listed = 0.0;
  std::size_t listed_n = 0;
  for (const auto& s : b.body.segments) listed += s.skin_area, listed_n += s.skin_elements;
  EXPECT_EQ(n, listed_n);
  EXPECT_NEAR(area, listed, 1e-9 * area);
  // a seated adult's skin, 1.6-2.0 m^2 (body surface area by Du Bois for 1.74 m, 80 kg: 1.94)
  EXPECT_GT(area, 1.4e6);
  EXPECT_LT(area, 2.1e6);
  const auto pm = part_masses(b.model);
  double skin_kg = 0.0;
  for (const auto& s : b.body.segments) skin_kg += pm.at(s.skin_part) * 1e3;
  EXPECT_NEAR(skin_kg, 1.03e-9 * 1.0 * area * 1e3, 1e-9);  // 1030 kg/m^3 x 1 mm x A
  generate::BodySpec none = coarse_spec();
  none.skin_thickness = 0.0;
  Model m;
  generate::BodyPosture p;
  p.spa_deg = 10.0;
  const auto body = generate::add_body(m, none, p);
  EXPECT_TRUE(m.shells.empty());
  for (std::size_t k = 0; k < body.segments.size(); ++k)
    EXPECT_NEAR(body.segments[k].mass_kg, b.body.segments[k].mass_kg, 1e-12);
}

TEST(Body, TheSmallestAndLargestPeopleGetEveryBone) {
  // BD-5: cells of at most 2.5 radii near a capsule bone; with the coarse body's 48 mm cap
  // alone the 1.45 m, 45 kg subject's upper arm bone (radius 14 x 0.70 mm) got no cell
  for (const auto& [stature, mass] : {std::pair{1.45, 45.0}, std::pair{2.0, 140.0}}) {
    generate::BodySpec s = coarse_spec();
    s.dims = generate::scaled_anthropometry(stature, mass);
    Model m;
    const auto body = generate::add_body(m, s, {});
    for (const auto& seg : body.segments) EXPECT_GT(seg.bone_elements, 0u) << stature;
    EXPECT_NEAR(body.mass_kg, mass, 1e-9);
  }
}

/// Largest lateral distance of the pelvis and femur segments' flesh nodes from the mid-plane
/// (the buttocks and thighs: a node is in the segment whose solid it lies deepest in), mm.
double thigh_half_breadth(const generate::BodySpec& spec) {
  Model m;
  const auto body = generate::add_body(m, spec, {});
  double y = 0.0;
  for (const auto& eb : m.blocks)
    for (int sg : {0, 4, 5})  // Pelvis, FemurL, FemurR
      if (eb.part_id == body.segments[static_cast<std::size_t>(sg)].flesh_part)
        for (int n : eb.connectivity) y = std::max(y, std::abs(m.coords[std::size_t(n)].y()));
  return y;
}

TEST(Body, ThighGirthScaleWidensTheThighsAtTheHip) {
  // BD-4: the thighs start 0.5 x 0.5 x 368 = 92 mm off the mid-plane with the section's
  // half-width s C / pi - clearance / 2 (C = 607, clearance 176 mm): 197.2 mm at s = 1, 226.2
  // at s = 1.15, the widest point of buttocks and thighs (the buttocks' half breadth is 184).
  // The smooth union (k = 25 mm) bulges the surface by up to k / 4 = 6.25 mm where it meets the
  // buttocks within k; the coarse facets lie within 2.5 mm of the surface
  auto analytic = [](double s) { return 92.0 + s * 607.0 / M_PI - 88.0; };
  generate::BodySpec s = coarse_spec();
  const double base = thigh_half_breadth(s);
  EXPECT_GT(base, analytic(1.0) - 2.5);
  EXPECT_LT(base, analytic(1.0) + 6.25);
  s.thigh_girth_scale = 1.15;
  EXPECT_NEAR(thigh_half_breadth(s), analytic(1.15), 2.5);
  // a measured circumference (set_dimension) acts the same way
  s = coarse_spec();
  generate::set_dimension(s.dims, "thigh_circumference", 1.15 * 607.0);
  EXPECT_NEAR(thigh_half_breadth(s), analytic(1.15), 2.5);
  s.thigh_girth_scale = 2.0;
  Model m;
  EXPECT_THROW(generate::add_body(m, s, {}), InputError);
}

TEST(Body, AbdominalCavityIsAClosedFluidWallInsideTheAbdomen) {
  // BD-12: the hole the cavity's ellipsoid leaves in the abdomen, its wall an *AIRBAG_LINEAR_FLUID
  generate::BodySpec s = coarse_spec();
  s.abdominal_cavity = true;
  Model m;
  generate::BodyPosture p;
  p.spa_deg = 10.0;
  const auto body = generate::add_body(m, s, p);
  ASSERT_NE(body.cavity, 0);
  ASSERT_EQ(m.cavities.size(), 1u);
  EXPECT_DOUBLE_EQ(m.cavities[0].bulk, 20.0);
  const SegmentSet* wall = m.find_segment_set(m.cavities[0].segment_set);
  ASSERT_NE(wall, nullptr);
  EXPECT_EQ(wall->segments.size(), body.cavity_faces);
  // closed and consistently oriented: every directed edge meets its reverse exactly once
  std::map<std::pair<int, int>, int> edges;
  std::set<int> wall_nodes;
  for (const auto& sg : wall->segments)
    for (int k = 0; k < 3; ++k) {
      ++edges[{sg[k], sg[(k + 1) % 3]}];
      wall_nodes.insert(sg[k]);
    }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1) << "edge " << e.first << "-" << e.second << " used " << n << " times";
    EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "open edge " << e.first << "-" << e.second;
  }
  // CV-1 by an independent sum, from two origins (a closed surface's volume does not depend
  // on it), normals out of the cavity (positive), near the ellipsoid's 4/3 pi 65 x 110 x 65 mm
  auto volume = [&](const Vec3& o) {
    double v = 0.0;
    for (const auto& sg : wall->segments)
      v += (m.coords[std::size_t(sg[0])] - o)
               .dot((m.coords[std::size_t(sg[1])] - o).cross(m.coords[std::size_t(sg[2])] - o)) /
           6.0;
    return v;
  };
  const double v0 = volume(Vec3::Zero());
  EXPECT_NEAR(volume(Vec3(300.0, -120.0, 450.0)), v0, 1e-9 * v0);
  EXPECT_NEAR(body.cavity_volume_mm3, v0, 1e-6 * v0);
  const double ellipsoid = 4.0 / 3.0 * std::acos(-1.0) * 65.0 * 110.0 * 65.0;
  EXPECT_NEAR(v0, ellipsoid, 0.1 * ellipsoid);
  // no skin on the wall, which is inside the body; the segment masses still exact
  for (const auto& sh : m.shells)
    EXPECT_FALSE(wall_nodes.count(sh.nodes[0]) && wall_nodes.count(sh.nodes[1]) &&
                 wall_nodes.count(sh.nodes[2]))
        << "skin shell " << sh.id << " on the cavity's wall";
  const auto pm = part_masses(m);
  double kg = 0.0;
  for (const auto& [id, t] : pm) kg += t * 1e3;
  EXPECT_NEAR(kg, 80.0, 1e-6);
  // without the cavity the same body has no hole
  const auto& solid = spa10();
  EXPECT_EQ(solid.body.cavity, 0);
  EXPECT_TRUE(solid.model.cavities.empty());
}
