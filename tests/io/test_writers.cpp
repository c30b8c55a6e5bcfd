// VTU/PVD and JSON writers: well-formed output with the right counts; unwritable paths raise.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/json_reader.hpp"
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

namespace {

std::string slurp_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The values of the DataArray called `name` (Float64, Int64 or UInt8), read as the VTK XML
/// file formats define each encoding: inline ASCII; appended raw, a UInt64 byte count then the
/// bytes at `offset` past the `_` that opens AppendedData; appended zlib, a UInt64 header
/// (blocks, block size, last block's size, each block's compressed size) then the blocks.
std::vector<double> array_values(const std::string& t, const std::string& name) {
  const std::size_t at = t.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t open = t.rfind("<DataArray", at), close = t.find('>', at);
  const std::string tag = t.substr(open, close - open);
  const std::string type = tag.substr(tag.find("type=\"") + 6, 5);  // Float / Int64 / UInt8
  std::vector<double> out;
  if (tag.find("format=\"ascii\"") != std::string::npos) {
    std::istringstream in(t.substr(close + 1, t.find("</DataArray>", close) - close - 1));
    for (double v; in >> v;) out.push_back(v);
    return out;
  }
  const std::size_t off = std::stoul(tag.substr(tag.find("offset=\"") + 8));
  const std::size_t data = t.find("<AppendedData encoding=\"raw\">") + 30;
  const char* p = t.data() + t.find('_', data) + 1 + off;
  auto u64 = [&](std::size_t k) {
    uint64_t v;
    std::memcpy(&v, p + 8 * k, 8);
    return v;
  };
  std::string raw;
  if (t.find("vtkZLibDataCompressor") == std::string::npos) {
    raw.assign(p + 8, u64(0));
  } else {
    const uint64_t nb = u64(0), bs = u64(1), last = u64(2);
    std::size_t pos = 8 * (3 + nb);
    for (uint64_t b = 0; b < nb; ++b) {
      uLongf len = static_cast<uLongf>(b + 1 == nb ? last : bs);
      std::string blk(len, '\0');
      EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(blk.data()), &len,
                           reinterpret_cast<const Bytef*>(p + pos), static_cast<uLong>(u64(3 + b))),
                Z_OK);
      raw += blk.substr(0, len);
      pos += u64(3 + b);
    }
  }
  const std::size_t size = type == "UInt8" ? 1 : 8;
  for (std::size_t k = 0; k + size <= raw.size(); k += size) {
    if (type == "Float") {
      double v;
      std::memcpy(&v, raw.data() + k, 8);
      out.push_back(v);
    } else if (type == "Int64") {
      int64_t v;
      std::memcpy(&v, raw.data() + k, 8);
      out.push_back(static_cast<double>(v));
    } else {
      out.push_back(static_cast<unsigned char>(raw[k]));
    }
  }
  return out;
}

}  // namespace

// The same state in the three encodings: every array holds the same values (ASCII to its 9
// significant digits), the binary ones exactly what was given.
TEST(VtuWriter, BinaryAndCompressedHoldWhatAsciiHolds) {
  BoxSpec s;
  s.divisions = {3, 2, 2};
  Model m = test::box_model(s, LinearElastic{1, 0.3}, 1e-9);
  std::vector<double> u(3 * m.num_nodes()), st(6 * m.num_elements());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 0.001 * double(i) - 1.0 / 3.0;
  for (std::size_t i = 0; i < st.size(); ++i) st[i] = std::sin(double(i));
  std::map<std::string, std::string> text;
  for (const auto& [name, enc] :
       {std::pair{"ascii", io::VtuEncoding::Ascii}, std::pair{"binary", io::VtuEncoding::Binary},
        std::pair{"zlib", io::VtuEncoding::Compressed}}) {
    const std::string path = std::string(SEATFE_TEST_TMP) + "/enc_" + name + ".vtu";
    io::write_vtu(path, m, {&u, nullptr, &st}, enc);
    text[name] = slurp_file(path);
  }
  EXPECT_LT(text["zlib"].size(), text["binary"].size());
  for (const char* a : {"displacement", "connectivity", "offsets", "types", "node_id", "element_id",
                        "part_id", "cauchy_stress", "von_mises"}) {
    const auto ref = array_values(text["ascii"], a);
    ASSERT_FALSE(ref.empty()) << a;
    for (const char* enc : {"binary", "zlib"}) {
      const auto v = array_values(text[enc], a);
      ASSERT_EQ(v.size(), ref.size()) << a << " " << enc;
      for (std::size_t k = 0; k < v.size(); ++k)
        EXPECT_NEAR(v[k], ref[k], 1e-8 * (1.0 + std::abs(ref[k]))) << a << " " << enc << " " << k;
    }
  }
  const auto d = array_values(text["binary"], "displacement");
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_EQ(d[i], u[i]);  // bit for bit
}

TEST(JsonWriter, NestedAndEscaped) {
  std::ostringstream s;
  io::JsonWriter j(s);
  j.begin_object().value("a", 1.5).value("s", "q\"uote\n").begin_array("v").value(1.0).value(2.0);
  j.end_array().begin_object("o").end_object().value("nan", std::nan("")).end_object();
  EXPECT_EQ(s.str(),
            "{\n  \"a\": 1.5,\n  \"s\": \"q\\\"uote\\n\",\n  \"v\": [\n    1,\n    2\n  ],\n"
            "  \"o\": {},\n  \"nan\": null\n}\n");
  // control characters escaped, bytes that are not UTF-8 replaced: the output stays JSON
  EXPECT_EQ(io::JsonWriter::escape(std::string("a\x01\tb\xff\xc3\xa9", 7)),
            "\"a\\u0001\\tb\xef\xbf\xbd\xc3\xa9\"");
  EXPECT_NO_THROW(io::parse_json(io::JsonWriter::escape("\xc0\xaf\xed\xa0\x80"), "x"));
}
