// The TOML reader behind scenario files and sweep plans (toml++): values, tables, comments, and
// errors named with their line.
#include <gtest/gtest.h>

#include <fstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/toml_reader.hpp"

using namespace seatfe;

namespace {

// The message of the InputError that reading `text` as t.toml throws, or "no error".
std::string message(const std::string& text) {
  try {
    io::parse_toml(text, "t.toml");
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(Toml, ValuesTablesAndCommentsWithTheirLines) {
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
  EXPECT_EQ(message("a = 1\na = 2\n"),
            "t.toml:2: Error while parsing key-value pair: cannot redefine existing integer 'a' "
            "(TOML v1.0.0)");
  EXPECT_EQ(message("[seat\n"),
            "t.toml:1: Error while parsing table header: expected ']', saw '\\n' (TOML v1.0.0)");
  EXPECT_EQ(message("x = 1\ny = abc\n"),
            "t.toml:2: Error while parsing value: could not determine value type (TOML v1.0.0)");
  EXPECT_EQ(message("just words\n"),
            "t.toml:1: Error while parsing key-value pair: expected '=', saw 'w' (TOML v1.0.0)");
  // numbers TOML v1.0.0 forbids are named with their line; nan and inf are TOML but no seatfe
  // value can be infinite
  for (const char* bad : {"_1", "1__0", "1_", "0x1p3", "01", ".5", "1.", "1e", "+_1"}) {
    const std::string m = message(std::string("a = 1\nx = ") + bad + "\n");
    EXPECT_EQ(m.rfind("t.toml:2: ", 0), 0u) << bad << ": " << m;
    EXPECT_NE(m.find("(TOML v1.0.0)"), std::string::npos) << bad << ": " << m;
  }
  for (const char* bad : {"nan", "inf", "-inf", "[1, nan]"})
    EXPECT_EQ(message(std::string("\nx = ") + bad + "\n"), "t.toml:2: x: expected a finite number")
        << bad;
  EXPECT_DOUBLE_EQ(io::parse_toml("x = 0x1F\ny = 1_000.5e-1_0\nz = -0.0\n", "t.toml").number("x"),
                   31.0);
  EXPECT_LT(message("x = " + std::string(200000, '9') + "z\n").size(), 200u);
}

// The rest of TOML v1.0.0 as the library reads it: inline tables and dotted keys are flattened
// like [table] headers, literal and multi-line strings are strings; values seatfe has no use
// for (dates, arrays of strings, arrays of tables) are refused with their key and line.
TEST(Toml, InlineTablesDottedKeysAndStringsAsTheStandardDefinesThem) {
  const auto d = io::parse_toml(
      "seat = { spa_deg = 5, foot_support = { raise_mm = 40.5 } }\n"
      "solver.method = 'quasi-static'\n"
      "note = \"\"\"\ntwo\nlines\"\"\"\n",
      "t.toml");
  EXPECT_DOUBLE_EQ(d.number("seat.spa_deg"), 5.0);
  EXPECT_DOUBLE_EQ(d.number("seat.foot_support.raise_mm"), 40.5);
  EXPECT_EQ(d.string("solver.method", ""), "quasi-static");
  EXPECT_EQ(d.string("note", ""), "two\nlines");
  EXPECT_EQ(d.where("solver.method"), "t.toml:2");
  EXPECT_EQ(message("a = 1\nday = 2026-12-25\n").rfind("t.toml:2: day: expected a number", 0), 0u);
  EXPECT_EQ(message("names = [\"a\", \"b\"]\n"), "t.toml:1: names: array items must be numbers");
  EXPECT_EQ(message("[[case]]\nspa = 1\n"), "t.toml:1: case: array items must be numbers");
}

// Characters that are not ASCII anywhere toml++ 3.3 would ask whether they are whitespace (its
// undefined behaviour there; the fuzz target runs under UBSan): read where TOML allows them,
// errors with the line elsewhere, and text that is not UTF-8 refused.
TEST(Toml, CharactersThatAreNotAsciiWhereverTomlAllowsThem) {
  const auto d = io::parse_toml(
      "# 10\xc2\xb0 seat pan\ns = \"10\xc2\xb0\"\nl = '\xc2\xa7'\n"
      "m = \"\"\"\n\xc2\xb0\"\"\"\"\n\"k\xc2\xb0\" = 1\nn = '''\xc2\xb0''''\n",
      "t.toml");
  EXPECT_EQ(d.string("s", ""), "10\xc2\xb0");
  EXPECT_EQ(d.string("l", ""), "\xc2\xa7");
  EXPECT_EQ(d.string("m", ""), "\xc2\xb0\"");
  EXPECT_EQ(d.string("n", ""), "\xc2\xb0'");
  EXPECT_DOUBLE_EQ(d.number("k\xc2\xb0"), 1.0);
  EXPECT_EQ(message("a = 1\nx = 1\xc2\xb0\n"),
            "t.toml:2: Error while parsing decimal integer: expected digit, saw '\xc2\xb0' (TOML "
            "v1.0.0)");
  EXPECT_EQ(message("x = \"a\" \xc2\xb0\n"),
            "t.toml:1: Error while parsing key-value pair: expected a comment or whitespace, saw "
            "'\xc2\xb0' (TOML v1.0.0)");
  EXPECT_EQ(message("s = \"\"\"\\\xc2\xa7\"\"\"\n"),
            "t.toml:1: Error while parsing string: unknown escape sequence '\\\xc2\xa7' (TOML "
            "v1.0.0)");
  EXPECT_EQ(message("a = 1\n\nx = \"\xff\"\n"), "t.toml:3: the text is not UTF-8");
  EXPECT_EQ(message("x = \"\xed\xa0\x80\"\n"), "t.toml:1: the text is not UTF-8");  // a surrogate
  EXPECT_EQ(message("x = \"\xc0\xaf\"\n"), "t.toml:1: the text is not UTF-8");      // overlong
  // a line-ending backslash trims the whitespace up to the next character, whatever it is
  EXPECT_EQ(io::parse_toml("s = \"\"\"\\\n  \xc2\xa7\"\"\"\n", "t.toml").string("s", ""),
            "\xc2\xa7");
  // the private use area is read as itself
  EXPECT_EQ(io::parse_toml("s = \"\xee\x80\x80\xc2\xb0\"\n", "t.toml").string("s", ""),
            "\xee\x80\x80\xc2\xb0");
}

}  // namespace
