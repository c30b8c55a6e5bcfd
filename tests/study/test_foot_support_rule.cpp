// The foot support's height by a rule (docs/theory/study.md, ST-10): the servo that moves a
// rigid wall until it carries a target force (explicit.md EX-13), against the closed form of a
// block in uniaxial compression; the lower legs' loads of a built body against the moment
// balance about the knee; the calibration keys.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "seatfe/core/error.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/foot_support_rule.hpp"
#include "seatfe/study/seating_run.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

namespace {

std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// A 10 mm cube, its top face held in z and two sides on symmetry planes, its bottom on a
// frictionless rigid wall z = 0 that the servo
// pushes up until the wall carries F: uniaxial stress, so the wall rises by the compression
// F L / (E A) (small strain: 0.2 %), E = 9 K mu / (3 K + mu).
TEST(FootSupportServo, RaisesAWallUntilItCarriesTheTarget) {
  const double mu = 0.1, K = 0.2, L = 10.0, A = 100.0;
  const double E = 9.0 * K * mu / (3.0 * K + mu);
  const double F = 0.002 * E * A;  // 0.2 % strain
  BoxSpec b;
  b.size = Vec3(L, L, L);
  b.divisions = {2, 2, 2};
  BoxGrid g;
  Model m = test::box_model(b, NeoHookean::from_moduli(mu, K), 1e-9, 1, &g);
  m.spcs.push_back({0, g.face(2, 2), {false, false, true}});  // the top face
  m.spcs.push_back({0, g.face(0, 0), {true, false, false}});  // symmetry planes x = 0, y = 0
  m.spcs.push_back({0, g.face(1, 0), {false, true, false}});
  test::add_constant_curve(m, 7, 0.0);
  RigidWall w;
  w.id = 1;
  w.tail = Vec3::Zero();
  w.head = Vec3::UnitZ();
  w.motion_curve = 7;
  w.motion_kind = 1;
  w.motion_dir = Vec3::UnitZ();
  m.rigid_walls.push_back(w);
  m.controls.end_time = 0.5;  // about twelve of the servo's time constants, 1 / (gain E A / L)
  m.controls.damping = 200.0;
  solve::ExplicitSolver ex(m);
  study::FootSupportServo servo(1, Vec3::UnitZ(), F);
  servo.gain_mm_per_ns = 10.0;
  long calls = 0;
  ex.add_curve_feedback(7, [&](double t, const solve::ExplicitSolver& s) {
    ++calls;
    return servo.update(t, s);
  });
  const auto r = ex.run();
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(calls, r.cycles);  // called once per cycle
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_NEAR(-r.contacts[0].force_on_master.z(), F, 0.01 * F);
  EXPECT_NEAR(servo.raise_mm(), F * L / (E * A), 0.02 * F * L / (E * A));
  EXPECT_NEAR(servo.load_n(), F, 0.02 * F);
  // the wall moved: the bottom nodes are where the servo put it
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i)
      EXPECT_NEAR(ex.displacement()[3 * g.node(i, j, 0) + 2], servo.raise_mm(), 1e-3);
}

TEST(FootSupportServo, RefusesACurveTheModelLacks) {
  BoxSpec b;
  Model m = test::box_model(b, NeoHookean::from_moduli(0.1, 0.2), 1e-9);
  m.controls.end_time = 1e-3;
  solve::ExplicitSolver ex(m);
  EXPECT_THROW(ex.add_curve_feedback(42, [](double, const solve::ExplicitSolver&) { return 0.0; }),
               std::invalid_argument);
}

// The built coarse body's lower legs: the weight is the shank segments' mass times g, and the
// load balances each leg's weight about its knee (moments along y of the support's normal
// force at the sole and of the weight at the centre of mass, by cross products).
TEST(RelaxedLegs, BalanceEachLowerLegAboutItsKnee) {
  for (const double spa : {0.0, 10.0}) {
    study::SeatingCase c = study::case_from_angles(
        spa, 100.0, 1.74, 80.0, SEATFE_SOURCE_DIR "/data/foam/seat_foam_estimated.csv");
    study::use_coarse_body(c);
    const study::SeatingModel s = study::build_seating_model(c);
    const auto legs = study::relaxed_legs(s);
    const Vec3 n = study::foot_support_normal(s);
    double total = 0.0;
    for (int k = 0; k < 2; ++k) {
      const auto seg = k == 0 ? generate::Segment::ShankL : generate::Segment::ShankR;
      const double m = s.body.segments[static_cast<int>(seg)].mass_kg;
      EXPECT_NEAR(legs[k].weight_n, m * 9.81, 1e-9 * m);
      const Vec3 M = (legs[k].sole - legs[k].knee).cross(legs[k].load_n * n) +
                     (legs[k].centre - legs[k].knee).cross(Vec3(0, 0, -legs[k].weight_n));
      EXPECT_NEAR(M.y(), 0.0, 1e-9 * legs[k].weight_n * 500.0);
      // the centre lies between the knee and the sole, so the sole carries part of the weight
      EXPECT_GT(legs[k].load_n, 0.1 * legs[k].weight_n);
      EXPECT_LT(legs[k].load_n, legs[k].weight_n);
      EXPECT_LT(legs[k].centre.z(), legs[k].knee.z());
      EXPECT_GT(legs[k].sole.x(), legs[k].centre.x());
      total += legs[k].weight_n;
    }
    // the lower legs (shanks with feet) are a share of the body near the usual 11 % or less
    EXPECT_GT(total, 0.05 * s.weight_n);
    EXPECT_LT(total, 0.13 * s.weight_n);
  }
}

TEST(Calibration, ChoosesTheFootSupportRule) {
  study::SeatingCase c;
  EXPECT_EQ(c.foot_support_rule, study::FootSupportRule::Raise);
  study::apply_calibration(
      write_tmp("cal_rule.toml", "[foot_support]\nrule = \"lower-leg-weight\"\n"), c);
  EXPECT_EQ(c.foot_support_rule, study::FootSupportRule::LowerLegWeight);
  study::apply_calibration(
      write_tmp("cal_rule_m.toml", "[foot_support]\nrule = \"lower-leg-moment\"\n"), c);
  EXPECT_EQ(c.foot_support_rule, study::FootSupportRule::LowerLegMoment);
  for (const char* bad : {"[foot_support]\n\nrule = \"knee\"\n",
                          "[foot_support]\n\nrule = \"lower-leg-weight\"\nraise_mm = 10\n"}) {
    try {
      study::apply_calibration(write_tmp("cal_rule_bad.toml", bad), c);
      FAIL() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cal_rule_bad.toml:3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("foot_support.rule"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(c.foot_support_rule, study::FootSupportRule::LowerLegMoment);  // unchanged
  study::apply_calibration(write_tmp("cal_raise.toml", "[foot_support]\nraise_mm = 10\n"), c);
  EXPECT_EQ(c.foot_support_rule, study::FootSupportRule::Raise);
}
