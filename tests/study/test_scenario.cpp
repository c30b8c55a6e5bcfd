// Scenario files: the four shipped configurations read, and bad files are named with their
// line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/toml_reader.hpp"
#include "seatfe/study/scenario.hpp"

using namespace seatfe;

namespace {

TEST(Scenario, TheFourShippedConfigurations) {
  for (int spa : {0, 5, 10, 15}) {
    const std::string name = "SPA" + std::to_string(spa);
    const auto s =
        study::read_scenario(std::string(SEATFE_SOURCE_DIR) + "/data/scenarios/" + name + ".toml");
    EXPECT_EQ(s.name, name);
    EXPECT_DOUBLE_EQ(s.seat.spa_deg, spa);
    EXPECT_DOUBLE_EQ(s.seat.sp2ba_deg, 100.0);
    EXPECT_EQ(s.foam_status, "estimated");
    EXPECT_EQ(s.seat.seat_pan->foam.curve.a.size(), 12u);
    EXPECT_DOUBLE_EQ(s.seat.backrest->foam.shape, 5.0);
    EXPECT_DOUBLE_EQ(s.stature_m, 1.74);
    EXPECT_DOUBLE_EQ(s.mass_kg, 80.0);
    EXPECT_EQ(s.method, "quasi-static");
    EXPECT_EQ(s.out_dir, "out/" + name);
    // no foot support position and no pan length: both from the body (BD-8)
    EXPECT_TRUE(s.foot_support_from_body);
    EXPECT_TRUE(s.pan_length_from_body);
  }
}

TEST(Scenario, BadScenariosAreNamed) {
  const std::string dir = std::string(SEATFE_TEST_TMP);
  const std::string foam = std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv";
  auto message = [&](const std::string& text) {
    std::ofstream(dir + "/bad.toml") << text;
    try {
      study::read_scenario(dir + "/bad.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string p = dir + "/bad.toml";
  EXPECT_EQ(
      message("[seat]\nspa_deg = 10\nfoam = \"" + foam + "\"\nspa = 3\n").substr(0, p.size() + 22),
      p + ":4: unknown key 'seat.");
  EXPECT_EQ(
      message("[seat]\nspa_deg = 10\nfoam = \"" + foam + "\"\n[solver]\nmethod = \"implicit\"\n"),
      p + ":5: solver.method: expected \"quasi-static\", \"explicit\" or \"implicit-only\", "
          "found \"implicit\"");
  EXPECT_EQ(message("[seat]\nspa_deg = \"ten\"\n"), p + ":2: seat.spa_deg: expected a number");
  EXPECT_EQ(message("[seat]\nspa_deg = 75\nfoam = \"" + foam + "\"\n"),
            p + ": seat: SPA: expected -45 < SPA < 60 degrees");
  const std::string seat = "[seat]\nspa_deg = 0\nfoam = \"" + foam + "\"\n";
  const std::string unknown = message(seat + "[subject.dimensions]\nthigh_girth_mm = 600\n");
  EXPECT_EQ(unknown.substr(0, p.size() + 59),
            p + ":5: unknown key 'subject.dimensions.thigh_girth_mm' (known:");
  EXPECT_NE(unknown.find("subject.dimensions.thigh_circumference_mm"), std::string::npos);
  EXPECT_EQ(message(seat + "[subject.dimensions]\nthigh_circumference_mm = -600\n"),
            p + ":5: subject.dimensions.thigh_circumference_mm: thigh_circumference: expected a "
                "length in mm (0 to 3000), found -600.000000");
  // the subject's range, named at the key's line
  EXPECT_EQ(message(seat + "[subject]\nstature_m = 2.5\n"),
            p + ":5: stature: expected 1.40 to 2.10 m, found 2.500000");
  EXPECT_EQ(message(seat + "[subject]\nstature_m = 1.7\nmass_kg = 10\n"),
            p + ":6: mass: expected 40 to 150 kg, found 10.000000");
}

TEST(Scenario, MeasuredBodyDimensionsReplaceTheScaledOnes) {
  const std::string dir = std::string(SEATFE_TEST_TMP);
  const std::string foam = std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv";
  std::ofstream(dir + "/dims.toml")
      << "[seat]\nspa_deg = 0\nfoam = \"" << foam
      << "\"\n[subject]\nmass_kg = 90\n[subject.dimensions]\nthigh_circumference_mm = 650\n"
         "it_distance_mm = 120\n";
  const auto s = study::read_scenario(dir + "/dims.toml");
  ASSERT_EQ(s.dimensions.size(), 2u);
  EXPECT_EQ(s.dimensions[0].first, "it_distance");  // sorted by key
  EXPECT_DOUBLE_EQ(s.dimensions[0].second, 120.0);
  EXPECT_EQ(s.dimensions[1].first, "thigh_circumference");
  EXPECT_DOUBLE_EQ(s.dimensions[1].second, 650.0);
}

}  // namespace
