// Sweep plans (io/sweep_plan.hpp): the cross product of people and seats, defaults, and bad
// plans stopped with the file, line and what was expected.
#include <gtest/gtest.h>

#include "seatfe/core/error.hpp"
#include "seatfe/io/sweep_plan.hpp"

using namespace seatfe;

TEST(SweepPlan, CasesAreTheCrossProductOfPeopleAndSeats) {
  const auto p = io::parse_sweep_plan(
      "name = \"demo\"\n[people.p50]\nlabel = \"50th male\"\nstature_m = 1.76\nmass_kg = 85\n"
      "[people.p05]\nstature_m = 1.52\nmass_kg = 52\n[seats]\nspa_deg = [0, 5, 10]\n"
      "sp2ba_deg = [95, 105]\n[body]\ncoarse = true\n[solver]\nmethod = \"explicit\"\n"
      "settle_s = 0.5\n",
      "demo.toml");
  EXPECT_EQ(p.name, "demo");
  ASSERT_EQ(p.people.size(), 2u);
  EXPECT_TRUE(p.coarse);
  EXPECT_EQ(p.method, "explicit");
  EXPECT_DOUBLE_EQ(p.settle_s, 0.5);
  const auto c = io::sweep_cases(p);
  ASSERT_EQ(c.size(), 12u);  // 2 people x 3 SPA x 2 SP2BA
  EXPECT_EQ(c.front().name, "p05_SPA0_SP2BA95");
  EXPECT_EQ(c.back().name, "p50_SPA10_SP2BA105");
  EXPECT_EQ(c.back().person.label, "50th male");
  EXPECT_DOUBLE_EQ(c.back().person.stature_m, 1.76);
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j) EXPECT_NE(c[i].name, c[j].name);
}

TEST(SweepPlan, DefaultsOneSeatAtSp2ba100) {
  const auto p = io::parse_sweep_plan(
      "[people.a]\nstature_m = 1.7\nmass_kg = 70\n[seats]\nspa_deg = 5\n", "d");
  EXPECT_EQ(p.name, "sweep");
  EXPECT_EQ(p.method, "quasi-static");
  EXPECT_FALSE(p.coarse);
  ASSERT_EQ(io::sweep_cases(p).size(), 1u);
  EXPECT_DOUBLE_EQ(io::sweep_cases(p)[0].sp2ba_deg, 100.0);
}

TEST(SweepPlan, BadPlansNameTheLineAndWhatWasExpected) {
  const std::pair<const char*, const char*> bad[] = {
      {"[people.a]\nstature_m = 1.7\n", "bad.toml:2"},  // no mass
      {"[people.a]\nstature_m = 2.7\nmass_kg = 70\n", "expected 1.3 to 2.2 m"},
      {"[people.a]\nstature_m = 1.7\nmass_kg = 70\n[seats]\n\nspa_deg = [0, 45]\n", "bad.toml:6"},
      {"[people.a]\nstature_m = 1.7\nmass_kg = 70\n[seats]\nspa_deg = []\n", "at least one"},
      {"[people.a]\nstature_m = 1.7\nmass_kg = 70\n[solver]\nmethod = \"implicit\"\n",
       "expected \"quasi-static\" or \"explicit\""},
      {"[people.a]\nstature_m = 1.7\nmass_kg = 70\nheight = 3\n", "people.a.height"},
      {"name = \"x\"\n", "at least one person"},
      {"[seats]\nspa = [0]\n", "seats.spa"},
  };
  for (const auto& [text, what] : bad) {
    try {
      io::parse_sweep_plan(text, "bad.toml");
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(io::read_sweep_plan("/nonexistent/plan.toml"), InputError);
}
