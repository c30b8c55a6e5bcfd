// The study's front-end helpers (docs/theory/study.md, ST-4, ST-5): the calibration file's keys
// and errors, cases from seat angles, the coarse body and the quasi-static load path.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "seatfe/core/error.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/seating.hpp"

namespace {
std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = std::string(SEATFE_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Calibration, AppliesFleshAndJointKeys) {
  const std::string p = write_tmp("cal_ok.toml",
                                  "[flesh]\nc10_mpa = 0.0015\npr = 0.495\n"
                                  "[joints]\nhip_k_rot_nmm = 12000\nspine_k_rot_nmm = 3e4\n");
  seatfe::study::SeatingCase c;
  seatfe::generate::BodySpec& b = c.body;
  const double knee = b.knee.k_rot;
  seatfe::study::apply_calibration(p, c);
  EXPECT_DOUBLE_EQ(b.flesh_c10, 0.0015);
  EXPECT_DOUBLE_EQ(b.flesh_pr, 0.495);
  EXPECT_DOUBLE_EQ(b.hip.k_rot, 12000.0);
  EXPECT_DOUBLE_EQ(b.spine.k_rot, 3e4);
  EXPECT_DOUBLE_EQ(b.knee.k_rot, knee);  // not in the file: the default stays
}

TEST(Calibration, RefusesUnknownKeysAndNonPositiveValues) {
  seatfe::study::SeatingCase b;
  const std::string unknown = write_tmp("cal_unknown.toml", "[joints]\nankle_k_rot_nmm = 1\n");
  try {
    seatfe::study::apply_calibration(unknown, b);
    FAIL() << "an unknown key was accepted";
  } catch (const seatfe::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cal_unknown.toml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joints.ankle_k_rot_nmm"), std::string::npos) << e.what();
  }
  const std::string negative = write_tmp("cal_negative.toml", "[joints]\n\nhip_k_rot_nmm = -5\n");
  try {
    seatfe::study::apply_calibration(negative, b);
    FAIL() << "a negative stiffness was accepted";
  } catch (const seatfe::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cal_negative.toml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a positive number"), std::string::npos);
  }
}

TEST(Calibration, RaisesTheFootSupportWithinLimits) {
  seatfe::study::SeatingCase c;
  EXPECT_DOUBLE_EQ(c.foot_support_raise_mm, 0.0);
  seatfe::study::apply_calibration(write_tmp("cal_fs.toml", "[foot_support]\nraise_mm = 12.5\n"),
                                   c);
  EXPECT_DOUBLE_EQ(c.foot_support_raise_mm, 12.5);
  try {
    seatfe::study::apply_calibration(
        write_tmp("cal_fs_bad.toml", "# too far\n[foot_support]\nraise_mm = 250\n"), c);
    FAIL() << "a 250 mm raise was accepted";
  } catch (const seatfe::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cal_fs_bad.toml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("foot_support.raise_mm"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(c.foot_support_raise_mm, 12.5);  // the refused file changed nothing
}

TEST(Calibration, SetsTheBackrestReleaseGap) {
  seatfe::study::SeatingCase c;
  EXPECT_LT(c.body.backrest_gap, 0.0);  // default: the release gap
  seatfe::study::apply_calibration(write_tmp("cal_bg.toml", "[release]\nbackrest_gap_mm = 15\n"),
                                   c);
  EXPECT_DOUBLE_EQ(c.body.backrest_gap, 15.0);
  EXPECT_THROW(seatfe::study::apply_calibration(
                   write_tmp("cal_bg_bad.toml", "[release]\nbackrest_gap_mm = -2\n"), c),
               seatfe::InputError);
}

TEST(Calibration, SetsTheKneeAngle) {
  seatfe::study::SeatingCase c;
  EXPECT_DOUBLE_EQ(c.body.knee_angle_deg, 20.0);  // body.md default
  seatfe::study::apply_calibration(write_tmp("cal_knee.toml", "[posture]\nknee_angle_deg = 12\n"),
                                   c);
  EXPECT_DOUBLE_EQ(c.body.knee_angle_deg, 12.0);
  try {
    seatfe::study::apply_calibration(
        write_tmp("cal_knee_bad.toml", "[posture]\nknee_angle_deg = 95\n"), c);
    ADD_FAILURE() << "an angle beyond 60 degrees was accepted";
  } catch (const seatfe::InputError& e) {  // names the file, line and key
    EXPECT_NE(std::string(e.what()).find("cal_knee_bad.toml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("posture.knee_angle_deg"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(c.body.knee_angle_deg, 12.0);  // the bad file changed nothing
}

TEST(Calibration, ScalesBothCushionsFoam) {
  seatfe::study::SeatingCase c;
  ASSERT_TRUE(c.seat.seat_pan && c.seat.backrest);
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->foam.stress_scale, 1.15);  // the reference study's factor
  seatfe::study::apply_calibration(write_tmp("cal_none.toml", "[flesh]\npr = 0.49\n"), c);
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->foam.stress_scale, 1.15);  // not in the file: unchanged
  seatfe::study::apply_calibration(write_tmp("cal_foam.toml", "[foam]\nstress_scale = 0.9\n"), c);
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->foam.stress_scale, 0.9);
  EXPECT_DOUBLE_EQ(c.seat.backrest->foam.stress_scale, 0.9);
  try {
    seatfe::study::apply_calibration(
        write_tmp("cal_foam_bad.toml", "# a comment\n[foam]\nstress_scale = 0\n"), c);
    ADD_FAILURE() << "a zero stress scale was accepted";
  } catch (const seatfe::InputError& e) {  // names the file, line and key
    EXPECT_NE(std::string(e.what()).find("cal_foam_bad.toml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("foam.stress_scale"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->foam.stress_scale, 0.9);
}

TEST(CaseSetup, FromAnglesLoadsTheFoamAndNamesTheCase) {
  const auto c = seatfe::study::case_from_angles(
      10.0, 95.0, 1.80, 90.0,
      std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv");
  EXPECT_EQ(c.name, "SPA10_SP2BA95");
  EXPECT_DOUBLE_EQ(c.seat.spa_deg, 10.0);
  EXPECT_DOUBLE_EQ(c.seat.sp2ba_deg, 95.0);
  ASSERT_TRUE(c.seat.seat_pan && c.seat.backrest);
  EXPECT_FALSE(c.seat.seat_pan->foam.curve.a.empty());
  EXPECT_DOUBLE_EQ(c.seat.backrest->foam.shape, 5.0);  // docs/reference/experiment.md
  EXPECT_THROW(seatfe::study::case_from_angles(0, 100, 1.74, 80, "/nonexistent/foam.csv"),
               seatfe::InputError);
  auto coarse = c;
  seatfe::study::use_coarse_body(coarse);
  EXPECT_GT(coarse.body.fine_size, c.body.fine_size);
  EXPECT_DOUBLE_EQ(coarse.seat.seat_pan->element_size, 25.4);
}

TEST(CaseSetup, QuasiStaticHasFullGravityAndRaisesTheFootSupportAfter) {
  seatfe::study::SeatingModel s;
  seatfe::Curve other, g, raise;
  other.id = 7;
  other.a = {0.0, 1.0};
  other.o = {2.0, 2.0};
  g.id = 195;
  g.a = {0.0, 1e6};
  g.o = {1.0, 1.0};
  raise.id = 12;
  raise.a = {0.0, 0.2, 1e6};
  raise.o = {0.0, 35.0, 35.0};
  s.model.curves = {g, other, raise};  // gravity's curve need not be the last one
  s.model.body_loads.push_back({2, 195, 9810.0});
  seatfe::RigidWall w;
  w.motion_curve = 12;
  s.model.rigid_walls.push_back(w);
  s.model.controls.end_time = 1.5;
  const seatfe::solve::QuasiStaticOptions o = seatfe::study::use_quasi_static(s);
  EXPECT_TRUE(s.model.controls.implicit);
  EXPECT_DOUBLE_EQ(s.model.controls.end_time, 1.0);
  EXPECT_EQ(s.model.curves[0].o, (std::vector<double>{1.0, 1.0}));  // full weight throughout
  EXPECT_EQ(s.model.curves[1].o, (std::vector<double>{2.0, 2.0}));  // untouched
  EXPECT_EQ(s.model.curves[2].a, (std::vector<double>{0.0, 0.25, 1.0}));
  EXPECT_EQ(s.model.curves[2].o, (std::vector<double>{0.0, 0.0, 35.0}));
  EXPECT_TRUE(o.pseudo_transient);
  EXPECT_EQ(o.initial_steps, 4);  // the settling step, then the raise
}

TEST(Calibration, SetsFrictionBackProfileAndAbdominalCavity) {
  seatfe::study::SeatingCase c;
  ASSERT_TRUE(c.seat.seat_pan && c.seat.backrest);
  EXPECT_DOUBLE_EQ(c.seat.backrest->friction, 0.1);  // the reference model's coefficients
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->friction, 0.1);
  ASSERT_TRUE(c.seat.foot_support);
  EXPECT_DOUBLE_EQ(c.seat.foot_support->friction, 0.4);
  EXPECT_FALSE(c.body.abdominal_cavity);
  seatfe::study::apply_calibration(
      write_tmp("cal_back.toml",
                "[friction]\nbackrest = 0.25\nfoot_support = 0.15\n[body]\nlumbar_setback_mm = 20\n"
                "abdominal_cavity = true\ncavity_bulk_mpa = 5\n"),
      c);
  EXPECT_DOUBLE_EQ(c.seat.backrest->friction, 0.25);
  EXPECT_DOUBLE_EQ(c.seat.foot_support->friction, 0.15);
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->friction, 0.1);  // not in the file: unchanged
  EXPECT_DOUBLE_EQ(c.body.lumbar_setback, 20.0);
  EXPECT_TRUE(c.body.abdominal_cavity);
  EXPECT_DOUBLE_EQ(c.body.cavity_bulk, 5.0);
  const struct {
    const char *text, *key, *expected;
  } bad[] = {{"[friction]\nseat_pan = 1.5\n", "friction.seat_pan", "0 to 1"},
             {"[friction]\nfoot_support = -0.1\n", "friction.foot_support", "0 to 1"},
             {"[body]\nlumbar_setback_mm = -3\n", "body.lumbar_setback_mm", "0 to 60 mm"},
             {"[body]\ncavity_bulk_mpa = 0\n", "body.cavity_bulk_mpa", "a positive number"}};
  for (const auto& b : bad) {
    try {
      seatfe::study::apply_calibration(write_tmp("cal_back_bad.toml", b.text), c);
      ADD_FAILURE() << b.key << ": accepted";
    } catch (const seatfe::InputError& e) {  // the file, its line, the key and the range
      const std::string w = e.what();
      EXPECT_NE(w.find("cal_back_bad.toml:2"), std::string::npos) << w;
      EXPECT_NE(w.find(b.key), std::string::npos) << w;
      EXPECT_NE(w.find(b.expected), std::string::npos) << w;
    }
  }
  EXPECT_DOUBLE_EQ(c.seat.seat_pan->friction, 0.1);  // the refused values were not taken
  EXPECT_DOUBLE_EQ(c.seat.foot_support->friction, 0.15);
}
