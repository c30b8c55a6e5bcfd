// Frames and the JSON reader: a frame written and read back is the same, field names are the
// experiment's, and malformed files give errors with the file, line and column.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/io/frame_json.hpp"

using namespace seatfe;

namespace {

measure::Frame sample_frame() {
  measure::Frame f;
  f.configuration = "SPA10";
  f.source = measure::Source::Experiment;
  f.trial_id = "trial \"3\"";
  f.time = 0.5;
  f.spa_deg = 10;
  f.sp2ba_deg = 100;
  f.forces = measure::seat_forces(Vec3(-126.2, 0.5, -72.8), Vec3(113.9, 0, -643.0),
                                  Vec3(9.8, 0, -73.5), {20, 10, 0}, 784.8);
  measure::PressureMap m(3, 2, 12.7);
  m.kpa = {0, 1.5, 2.25, 13.4, 0.125, 1e-3};
  f.maps["SP"] = m;
  measure::add_pressure_metrics(f, "SP", measure::pressure_metrics(m));
  f.set("fcorr_SP", 1.54);
  return f;
}

TEST(FrameJson, RoundTrip) {
  const measure::Frame f = sample_frame();
  std::ostringstream out;
  io::write_frame_json(f, out);
  const std::string text = out.str();
  for (const char* key : {"\"Fx_SB_G\"", "\"Fz_SP_L\"", "\"Sum_Fz\"", "\"CA_SP_mm2\"",
                          "\"PP_SP_kPa\"", "\"P_IV_pct\"", "\"fcorr_SP\""})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  const measure::Frame g = io::frame_from_json(io::parse_json(text, "frame.json"));
  EXPECT_EQ(g.configuration, "SPA10");
  EXPECT_EQ(g.source, measure::Source::Experiment);
  EXPECT_EQ(g.trial_id, f.trial_id);
  ASSERT_TRUE(g.forces);
  EXPECT_NEAR(g.forces->sb.l.fx, -143.5, 0.05);  // recomputed from the global forces
  EXPECT_NEAR(g.forces->sum_fz, f.forces->sum_fz, 1e-9);
  EXPECT_EQ(g.forces->sb.global.y(), 0.5);
  EXPECT_EQ(g.metrics.size(), f.metrics.size());
  for (const auto& [k, v] : f.metrics) EXPECT_NEAR(*g.get(k), v, 1e-9 * std::abs(v)) << k;
  EXPECT_NEAR(*g.get("Fz_SB_L"), f.forces->sb.l.fz, 1e-9);
  ASSERT_EQ(g.maps.count("SP"), 1u);
  EXPECT_EQ(g.maps.at("SP").kpa, f.maps.at("SP").kpa);
}

TEST(FrameJson, MalformedFilesNameTheLineAndField) {
  auto message = [](const std::string& text) {
    try {
      io::frame_from_json(io::parse_json(text, "f.json"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("{\n  \"configuration\": \"SPA0\",\n  \"source\": 3\n}"),
            "f.json:3:13: source: expected a string, found a number");
  EXPECT_EQ(message("{\"configuration\": \"SPA0\"}"),
            "f.json:1:1: frame: missing field \"source\"");
  EXPECT_EQ(message("{\"configuration\": \"SPA0\",\n \"source\": \"exp\"}"),
            "f.json:2:12: source: expected \"simulation\" or \"experiment\", found \"exp\"");
  EXPECT_EQ(
      message("{\"a\": [1, 2,, 3]}"),
      "f.json:1:13: syntax error while parsing value - unexpected ','; expected '[', '{', or a "
      "literal");
  EXPECT_EQ(
      message("{\"a\": 1"),
      "f.json:1:8: syntax error while parsing object - unexpected end of input; expected '}'");
  EXPECT_EQ(message("{\"configuration\": \"x\", \"source\": \"simulation\", \"maps\": {\"SP\": "
                    "{\"rows\": 2, \"cols\": 2, \"pitch_mm\": 12.7, \"kPa\": [1, 2, 3]}}}"),
            "f.json:1:63: maps.SP: expected rows x cols = 2 x 2 values in kPa, found 3");
}

TEST(JsonReader, ValuesAndEscapes) {
  const auto v = io::parse_json(R"({"s": "a\"b\\c\u00e9\n", "n": -1.5e3, "t": true,
    "z": null, "a": [], "o": {}})",
                                "x");
  EXPECT_EQ(v.find("s")->string("s"), "a\"b\\c\xc3\xa9\n");
  EXPECT_EQ(v.find("n")->number("n"), -1500.0);
  EXPECT_TRUE(v.find("z")->is_null());
  EXPECT_TRUE(v.find("a")->array("a").empty());
  EXPECT_TRUE(v.find("o")->object("o").empty());
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_THROW(io::parse_json("[1] 2", "x"), InputError);
  EXPECT_THROW(io::read_json_file("/nonexistent/frame.json"), InputError);
}

// RFC 8259's grammar, where hand-written readers tend to stray: numbers with a leading zero, a
// bare point or out of a double's range, lone surrogates and bytes that are not UTF-8 are
// errors; a byte-order mark is skipped; each value's line and column count characters.
TEST(JsonReader, FollowsRfc8259) {
  auto accepts = [](const std::string& text) {
    try {
      io::parse_json(text, "x");
      return true;
    } catch (const InputError&) {
      return false;
    }
  };
  for (const char* bad : {"01",       "1.",           "1.e1",
                          ".1",       "2.",           "-",
                          "[-]",      "+1",           "1e400",
                          "-1e400",   "[1,]",         "{\"a\":1,}",
                          "[1 2]",    "nul",          "true false",
                          "\"\\x\"",  "\"\\ud800\"",  "\"\\udc00\\ud800\"",
                          "\"\xff\"", "\"\xc0\xaf\"", "\"\xed\xa0\x80\"",
                          "\"\t\"",   "\"a\nb\"",     "/*c*/1",
                          "NaN",      "Infinity"})
    EXPECT_FALSE(accepts(bad)) << bad;
  for (const char* good : {"-0", "0e+1", "1E-2", "{\"\":0}", "[\"\xe2\x82\xac\"]", "\"\\/\"",
                           "\xef\xbb\xbf{}", "  [ ]  ", "123456789012345678901234567890"})
    EXPECT_TRUE(accepts(good)) << good;
  const auto v = io::parse_json("{\"\xc3\xa9\": [true,\n  -2.5e1, \"s\"]}", "x");
  const auto& a = v.find("\xc3\xa9")->array("a");
  EXPECT_EQ(v.where, "x:1:1");
  EXPECT_EQ(v.find("\xc3\xa9")->where, "x:1:7");
  EXPECT_EQ(a[0].where, "x:1:8");
  EXPECT_EQ(a[1].where, "x:2:3");
  EXPECT_EQ(a[1].number("n"), -25.0);
  EXPECT_EQ(a[2].where, "x:2:11");
}

TEST(FoamCurveFile, ShippedCurveAndBadRows) {
  const auto f =
      io::read_foam_curve(std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv");
  EXPECT_EQ(f.status, "estimated");
  EXPECT_FALSE(f.source.empty());
  ASSERT_EQ(f.curve.a.size(), 12u);  // docs/reference/physics.md: 12 points, 0.02..0.80
  EXPECT_DOUBLE_EQ(f.curve.a.back(), 0.80);
  EXPECT_DOUBLE_EQ(f.curve.o.back(), 9.31e-3);  // MPa
  const std::string path = std::string(SEATFE_TEST_TMP) + "/bad_foam.csv";
  auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      io::read_foam_curve(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("# status: estimated\nstrain,stress_kPa\n0.1,2\n0.1,3\n"),
            path + ":4: strain 0.1 does not increase");
  EXPECT_EQ(message("# status: estimated\nstrain,stress_kPa\n0.1;2\n"),
            path + ":3: expected 'strain,stress_kPa' as two numbers, found '0.1;2'");
  EXPECT_EQ(message("strain,stress\n"),
            path + ":1: expected the column header 'strain,stress_kPa', found 'strain,stress'");
  EXPECT_EQ(message("strain,stress_kPa\n0.1,2\n0.2,3\n"),
            path + ": header line '# status: measured' or '# status: estimated' missing");
}

}  // namespace

namespace {

TEST(FrameMetrics, TissueFieldsAverageTheTwoSides) {
  // left and right IT, 20 mm ROI: thicknesses 39 -> 15 and 38.6 -> 16 mm, R 60 and 58 %
  measure::TissueChange l, r;
  l.preload.mean_thickness_mm = 39.0, l.loaded.mean_thickness_mm = 15.0;
  r.preload.mean_thickness_mm = 38.6, r.loaded.mean_thickness_mm = 16.0;
  l.r_volume_pct = 60.0, r.r_volume_pct = 58.0;
  l.r_thickness_pct = 100.0 * (1 - 15.0 / 39.0), r.r_thickness_pct = 100.0 * (1 - 16.0 / 38.6);
  measure::Frame f;
  measure::add_tissue_metrics(f, 20.0, {l, r});
  // reference_model_tissue.csv's field names
  EXPECT_DOUBLE_EQ(*f.get("ROI20_T_preload_mm"), 38.8);
  EXPECT_DOUBLE_EQ(*f.get("ROI20_T_loaded_mm"), 15.5);
  EXPECT_DOUBLE_EQ(*f.get("ROI20_R_pct"), 59.0);
  EXPECT_NEAR(*f.get("ROI20_Rt_pct"), 0.5 * (l.r_thickness_pct + r.r_thickness_pct), 1e-12);
  EXPECT_FALSE(f.get("ROI50_R_pct"));
  // the seat pan's shares go with SP only
  measure::PressureMetrics pm;
  pm.shares_pct = {10, 20, 30, 40};
  measure::add_pressure_metrics(f, "SB", pm);
  EXPECT_FALSE(f.get("P_I_pct"));
  measure::add_pressure_metrics(f, "SP", pm);
  EXPECT_DOUBLE_EQ(*f.get("P_IV_pct"), 40.0);
}

}  // namespace

// A map's rows and columns are whole counts of a mat's size: a huge or fractional count is a
// named error, not an undefined conversion or an allocation of rows x cols.
TEST(FrameJson, MapSidesAreWholeCountsOfAMat) {
  std::ifstream in(std::string(SEATFE_TEST_DATA) + "/json/spa10_frame.json");
  const std::string frame((std::istreambuf_iterator<char>(in)), {});
  const std::string key = "\"rows\": 3";
  ASSERT_NE(frame.find(key), std::string::npos);
  auto message = [&](const std::string& rows) {
    std::string text = frame;
    text.replace(text.find(key), key.size(), "\"rows\": " + rows);
    try {
      io::frame_from_json(io::parse_json(text, "f.json"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const char* r : {"1e300", "-1", "0", "2.5", "100000"})
    EXPECT_NE(message(r).find("maps.SP.rows: expected a whole count from 1 to 1024"),
              std::string::npos)
        << r << ": " << message(r);
  EXPECT_EQ(message("3"), "no error");
}
