// The TOML subset behind scenario files and sweep plans: values, tables, comments, and the
// numbers TOML v1.0.0 forbids, named with their line.
#include <gtest/gtest.h>

#include <fstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/toml_reader.hpp"

using namespace seatfe;

namespace {

TEST(Toml, SubsetValuesTablesAndComments) {
  const auto d = io::parse_toml(
      "# c\nname = \"a # not a comment\"  # a comment\n[seat]\nspa_deg = 1_0.5\n"
      "[seat.foot_support]\nangle = -3e1\nflag = true\nv = [1, 2.5, 3]\n",
      "t.toml");
  EXPECT_EQ(d.string("name", ""), "a # not a comment");
  EXPECT_DOUBLE_EQ(d.number("seat.spa_deg"), 10.5);
  EXPECT_DOUBLE_EQ(d.number("seat.foot_support.angle"), -30.0);
  EXPECT_TRUE(d.boolean("seat.foot_support.flag", false));
  EXPECT_EQ(std::get<std::vector<double>>(d.values.at("seat.foot_support.v").v),
            (std::vector<double>{1, 2.5, 3}));
  auto message = [](const std::string& text) {
    try {
      io::parse_toml(text, "t.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("a = 1\na = 2\n"), "t.toml:2: key 'a' is defined twice (first on line 1)");
  EXPECT_EQ(message("[seat\n"),
            "t.toml:1: expected a table header [name] or [name.sub], found '[seat'");
  EXPECT_EQ(message("x = abc\n"),
            "t.toml:1: x: expected a number (TOML v1.0.0), a \"string\", true/false or an array, "
            "found 'abc'");
  EXPECT_EQ(message("just words\n"), "t.toml:1: expected key = value, found 'just words'");
  // numbers TOML v1.0.0 forbids, and long lines cut in the message
  for (const char* bad : {"_1", "1__0", "1_", "0x1p3", "01", ".5", "1.", "1e", "+_1", "nan", "inf"})
    EXPECT_NE(message(std::string("x = ") + bad + "\n").find("expected a number (TOML v1.0.0)"),
              std::string::npos)
        << bad;
  EXPECT_DOUBLE_EQ(io::parse_toml("x = 0x1F\ny = 1_000.5e-1_0\nz = -0.0\n", "t.toml").number("x"),
                   31.0);
  EXPECT_LT(message("x = " + std::string(200000, '9') + "z\n").size(), 200u);
}

}  // namespace
