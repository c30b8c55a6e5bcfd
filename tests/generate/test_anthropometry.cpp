// Body dimensions and segment masses (body.md, BD-1..3).
#include <gtest/gtest.h>

#include <cmath>

#include "seatfe/core/error.hpp"
#include "seatfe/generate/anthropometry.hpp"

using namespace seatfe;

namespace {

TEST(Anthropometry, ReferenceSubjectIsTheAnsurMean) {
  const auto a = generate::scaled_anthropometry(1.74, 80.0);
  EXPECT_DOUBLE_EQ(a.sitting_height, 909.0);  // docs/reference/physics.md, ANSUR II
  EXPECT_DOUBLE_EQ(a.buttock_popliteal_length, 497.0);
  EXPECT_DOUBLE_EQ(a.it_distance, 112.0);
  EXPECT_DOUBLE_EQ(a.thigh_length, 422.0);  // de Leva
}

TEST(Anthropometry, ScalesLengthsWithStatureAndGirthsWithMass) {
  // 10 % taller at the same BMI (mass x 1.21): lengths x 1.1, girths x 1.1 x sqrt(1.21 / 1.1)
  const double S = 1.74 * 1.1, m = 80.0 * 1.21;
  const auto a = generate::scaled_anthropometry(S, m);
  EXPECT_NEAR(a.sitting_height, 909.0 * 1.1, 1e-9);
  EXPECT_NEAR(a.thigh_circumference, 607.0 * 1.1 * std::sqrt(1.21 / 1.1), 1e-9);
  // heavier at the same stature: lengths unchanged, girths x sqrt(m / m0)
  const auto b = generate::scaled_anthropometry(1.74, 100.0);
  EXPECT_NEAR(b.buttock_knee_length, 609.0, 1e-9);
  EXPECT_NEAR(b.hip_breadth_sitting, 368.0 * std::sqrt(100.0 / 80.0), 1e-9);
}

TEST(Anthropometry, SegmentMassesAddToTheBodyMass) {
  const auto s = generate::segment_masses(80.0);
  ASSERT_EQ(s.size(), 6u);
  double total = 0.0;
  for (const auto& x : s) total += x.mass_kg;
  EXPECT_NEAR(total, 80.0, 1e-12);  // exact
  // each share within 0.5 % of the paper's (normalising 100.1 % moves them by 0.1 %)
  const double paper[6] = {7.4, 51.5, 4.4, 4.4, 16.2, 16.2};
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(s[std::size_t(k)].share_pct, paper[k], 0.005 * paper[k])
        << s[std::size_t(k)].segment;
}

TEST(Anthropometry, OutOfRangeBodiesAreRefused) {
  EXPECT_THROW(generate::scaled_anthropometry(2.5, 80), InputError);
  EXPECT_THROW(generate::scaled_anthropometry(1.74, 20), InputError);
  try {
    generate::scaled_anthropometry(1.50, 120);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("BMI of 53.3"), std::string::npos) << e.what();
  }
}

TEST(Anthropometry, AMeasuredDimensionReplacesTheScaledOne) {
  auto a = generate::scaled_anthropometry(1.74, 90.0);
  const double hip = a.hip_breadth_sitting;
  generate::set_dimension(a, "thigh_circumference", 640.0);
  EXPECT_DOUBLE_EQ(a.thigh_circumference, 640.0);
  EXPECT_DOUBLE_EQ(a.hip_breadth_sitting, hip);  // the others keep their scaled values
  // every listed name reaches its own member
  for (const auto& d : generate::body_dimensions()) {
    generate::Anthropometry b;
    generate::set_dimension(b, d.name, 1234.5);
    EXPECT_DOUBLE_EQ(b.*d.member, 1234.5) << d.name;
    int changed = 0;
    for (const auto& e : generate::body_dimensions()) changed += b.*e.member == 1234.5;
    EXPECT_EQ(changed, 1) << d.name;
  }
  try {
    generate::set_dimension(a, "thigh_girth", 600.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown body dimension \"thigh_girth\" (known: "
                                         "sitting_height,"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(generate::set_dimension(a, "it_distance", 0.0), InputError);
  EXPECT_THROW(generate::set_dimension(a, "it_distance", std::nan("")), InputError);
}

}  // namespace
