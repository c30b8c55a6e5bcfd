// The seat builder (seat.md, SE-1..3): geometry and frames of the supports, the mat placement,
// the keyword deck round trip and the errors for impossible parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/contact/surface.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "support/seat_model.hpp"

using namespace seatfe;

namespace {

generate::SeatSpec default_spec(double spa) {
  generate::SeatSpec s;
  s.spa_deg = spa;
  s.seat_pan->foam.curve = test::shipped_foam_curve();
  s.backrest->foam.curve = test::shipped_foam_curve();
  s.backrest->foam.shape = 5.0;  // docs/reference/experiment.md: backrest SHAPE 5
  return s;
}

TEST(Seat, DefaultSeatHasTheExperimentsCushions) {
  generate::Seat seat;
  const Model m = generate::build_seat_model(default_spec(10.0), &seat);
  ASSERT_EQ(seat.cushions.size(), 2u);
  EXPECT_EQ(m.num_elements(), 2u * 48 * 48 * 4);  // 12.7 x 12.7 x 12.5 mm hexahedra
  EXPECT_EQ(m.num_nodes(), 2u * 49 * 49 * 5);
  const auto t = seat.tilts();
  EXPECT_DOUBLE_EQ(t.sp, 10.0);
  EXPECT_DOUBLE_EQ(t.sb, 20.0);  // SPA + SP2BA - 90
  const generate::Cushion& sp = *seat.find(measure::Support::SeatPan);
  const generate::Cushion& sb = *seat.find(measure::Support::SeatBack);
  // frames: seat pan x forward and up by SPA, backrest normal forward-up by 20 degrees
  EXPECT_NEAR(sp.ex.z(), std::sin(10 * M_PI / 180), 1e-12);
  EXPECT_NEAR(sb.normal.dot(Vec3(std::cos(20 * M_PI / 180), 0, std::sin(20 * M_PI / 180))), 1.0,
              1e-12);
  // every seat pan node lies in its block: 0 <= x_L <= 609.6, -50 <= z_L <= 0; the backrest's
  // behind its front plane and above the hinge; the two blocks do not overlap
  const auto* sp_mat = m.find_material(m.find_part(sp.part_id)->material_id);
  ASSERT_NE(sp_mat, nullptr);
  for (const auto& eb : m.blocks)
    for (int n : eb.connectivity) {
      const Vec3 x = m.coords[std::size_t(n)];
      const generate::Cushion& c = eb.part_id == sp.part_id ? sp : sb;
      if (&c == &sp) {
        EXPECT_GE(x.dot(sp.ex), -1e-9);
        EXPECT_LE(x.dot(sp.ex), 609.6 + 1e-9);
        EXPECT_GE(x.dot(sp.ez), -50 - 1e-9);
        EXPECT_LE(x.dot(sp.ez), 1e-9);
      } else {
        EXPECT_GE(x.dot(sb.ex), -50 - 1e-9);
        EXPECT_LE(x.dot(sb.ex), 1e-9);
        EXPECT_GE(x.dot(sb.ez), -1e-9);
        EXPECT_LE(x.dot(sb.ez), 609.6 + 1e-9);
        EXPECT_LT(x.dot(sp.ex), 1e-9);  // behind the seat pan's rear edge
      }
    }
  // foam per docs/reference/experiment.md with the stress scale on the curve
  const auto& foam = std::get<LowDensityFoam>(sp_mat->law);
  EXPECT_DOUBLE_EQ(foam.hu, 0.65);
  EXPECT_DOUBLE_EQ(foam.shape, 8.0);
  EXPECT_DOUBLE_EQ(m.find_curve(foam.curve_id)->sfo, 1.15);
  EXPECT_DOUBLE_EQ(
      std::get<LowDensityFoam>(m.find_material(m.find_part(sb.part_id)->material_id)->law).shape,
      5.0);
  // bottoms fixed in every direction
  EXPECT_EQ(sp.bottom_nodes.size(), 49u * 49u);
  // the foot support: a finite rigid wall with friction 0.4
  ASSERT_TRUE(seat.foot_wall);
  EXPECT_DOUBLE_EQ(m.rigid_walls.at(0).friction, 0.4);
}

TEST(Seat, TopSegmentsAreTheMatCells) {
  // every top segment of the seat pan covers exactly one sensor: its centroid in the mat's
  // frame falls at the centre of a distinct cell, and its outward normal is the mat's
  generate::Seat seat;
  Model m = generate::build_seat_model(default_spec(15.0), &seat);
  for (const auto& c : seat.cushions) {
    const SegmentSet* ss = m.find_segment_set(c.top_segment_set);
    ASSERT_NE(ss, nullptr);
    ASSERT_EQ(ss->segments.size(), 48u * 48u);
    std::vector<int> hits(48 * 48, 0);
    const Vec3 n = c.mat.normal();
    EXPECT_NEAR(n.dot(c.normal), 1.0, 1e-12);
    for (const auto& s : ss->segments) {
      Vec3 ctr = Vec3::Zero();
      for (int a = 0; a < 4; ++a) ctr += 0.25 * m.coords[std::size_t(s[a])];
      const Vec3 d = ctr - c.mat.origin;
      const double r = d.dot(c.mat.u) / 12.7, q = d.dot(c.mat.v) / 12.7;
      EXPECT_NEAR(r - std::floor(r), 0.5, 1e-9);
      EXPECT_NEAR(q - std::floor(q), 0.5, 1e-9);
      EXPECT_NEAR(d.dot(n), 0.0, 1e-9);
      const Vec3 e1 = m.coords[std::size_t(s[1])] - m.coords[std::size_t(s[0])];
      const Vec3 e2 = m.coords[std::size_t(s[3])] - m.coords[std::size_t(s[0])];
      EXPECT_GT(e1.cross(e2).dot(n), 0.0);  // outward
      ++hits[std::size_t(int(r) * 48 + int(q))];
    }
    for (int h : hits) EXPECT_EQ(h, 1);
  }
}

TEST(Seat, KeywordDeckRoundTrip) {
  const Model m = generate::build_seat_model(default_spec(5.0));
  const Model back = io::read_keyword_string(io::write_keyword_string(m), "seat.k");
  EXPECT_EQ(back.num_nodes(), m.num_nodes());
  EXPECT_EQ(back.num_elements(), m.num_elements());
  EXPECT_EQ(back.materials, m.materials);
  // a 20-column field holds 14 significant digits at least (the long format)
  ASSERT_EQ(back.curves.size(), m.curves.size());
  for (std::size_t k = 0; k < m.curves.size(); ++k) {
    ASSERT_EQ(back.curves[k].a.size(), m.curves[k].a.size());
    for (std::size_t q = 0; q < m.curves[k].a.size(); ++q) {
      EXPECT_NEAR(back.curves[k].a[q], m.curves[k].a[q], 1e-13 * std::abs(m.curves[k].a[q]));
      EXPECT_NEAR(back.curves[k].o[q], m.curves[k].o[q], 1e-13 * std::abs(m.curves[k].o[q]));
    }
  }
  EXPECT_EQ(back.spcs.size(), m.spcs.size());
  EXPECT_EQ(back.segment_sets, m.segment_sets);
  EXPECT_EQ(back.rigid_walls, m.rigid_walls);
  for (std::size_t i = 0; i < m.num_nodes(); ++i)
    EXPECT_LT((back.coords[i] - m.coords[i]).norm(), 1e-6);
}

TEST(Seat, AttachBodyAddsOneContactPerCushion) {
  generate::Seat seat;
  Model m = generate::build_seat_model(default_spec(0.0), &seat);
  m.node_sets.push_back({77, "feet", {0, 1}});
  const auto links = generate::attach_body(m, seat, {{SurfaceRef::Kind::Part, 1}, 77, 1.0});
  ASSERT_EQ(m.contacts.size(), 2u);
  EXPECT_DOUBLE_EQ(m.contacts[0].fs, 0.1);
  EXPECT_EQ(m.contacts[0].master.kind, SurfaceRef::Kind::SegmentSet);
  EXPECT_EQ(m.rigid_walls[0].node_set, 77);
  ASSERT_EQ(links.size(), 3u);
  EXPECT_EQ(links[2].support, measure::Support::FootSupport);
  EXPECT_EQ(links[2].kind, "rigid_wall");
}

TEST(Seat, ImpossibleParametersAreNamed) {
  auto message = [](generate::SeatSpec s) {
    try {
      generate::build_seat_model(s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  generate::SeatSpec s = default_spec(0);
  s.spa_deg = 70;
  EXPECT_EQ(message(s), "seat: SPA: expected -45 < SPA < 60 degrees");
  s = default_spec(0);
  s.backrest->foam.curve = Curve{};
  EXPECT_EQ(message(s),
            "seat: backrest.foam: a curve of at least two points is required (data/foam)");
  s = default_spec(0);
  s.seat_pan->thickness = 0;
  EXPECT_EQ(message(s), "seat: seat_pan: length, width and thickness must be > 0 mm");
  s = default_spec(0);
  s.foot_support->friction = -1;
  EXPECT_EQ(message(s), "seat: foot_support: friction must be >= 0");
}

}  // namespace
