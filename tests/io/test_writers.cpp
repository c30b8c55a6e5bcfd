// VTU/PVD and JSON writers: well-formed output with the right counts; unwritable paths raise.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/json_writer.hpp"
#include "seatfe/io/vtu_writer.hpp"
#include "support/block_model.hpp"

using namespace seatfe;

TEST(VtuWriter, WritesPointsCellsAndFields) {
  BoxSpec s;
  s.divisions = {2, 1, 1};
  Model m = test::box_model(s, LinearElastic{1, 0.3}, 1e-9);
  std::vector<double> u(3 * m.num_nodes(), 0.5), st(6 * m.num_elements(), 1.0);
  const std::string path = std::string(SEATFE_TEST_TMP) + "/w.vtu";
  io::write_vtu(path, m, {&u, &u, &st});
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string t = ss.str();
  EXPECT_NE(t.find("NumberOfPoints=\"12\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(t.find("Name=\"displacement\""), std::string::npos);
  EXPECT_NE(t.find("Name=\"von_mises\""), std::string::npos);
  EXPECT_NE(t.find("</VTKFile>"), std::string::npos);
  EXPECT_THROW(io::write_vtu("/nonexistent/dir/w.vtu", m, {}), InputError);
  io::PvdWriter p(std::string(SEATFE_TEST_TMP) + "/w.pvd");
  p.add(0.0, "w.vtu");
  p.add(0.5, "w.vtu");
  p.write();
  std::ifstream g(std::string(SEATFE_TEST_TMP) + "/w.pvd");
  std::stringstream gs;
  gs << g.rdbuf();
  EXPECT_NE(gs.str().find("timestep=\"0.5\""), std::string::npos);
}

TEST(JsonWriter, NestedAndEscaped) {
  std::ostringstream s;
  io::JsonWriter j(s);
  j.begin_object().value("a", 1.5).value("s", "q\"uote\n").begin_array("v").value(1.0).value(2.0);
  j.end_array().begin_object("o").end_object().value("nan", std::nan("")).end_object();
  EXPECT_EQ(s.str(),
            "{\n  \"a\": 1.5,\n  \"s\": \"q\\\"uote\\n\",\n  \"v\": [\n    1,\n    2\n  ],\n"
            "  \"o\": {},\n  \"nan\": null\n}\n");
}
