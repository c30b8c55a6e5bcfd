// PNG writer: the CRC-32 check value, and a written file decoded by hand (signature, IHDR,
// the stored zlib stream with its Adler-32, IEND), pixels as the colour ramp puts them.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "seatfe/core/error.hpp"
#include "seatfe/io/png_writer.hpp"

using namespace seatfe;

namespace {
std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t p) {
  return (std::uint32_t(b[p]) << 24) | (std::uint32_t(b[p + 1]) << 16) |
         (std::uint32_t(b[p + 2]) << 8) | b[p + 3];
}
}  // namespace

TEST(Png, Crc32CheckValue) {
  const char* s = "123456789";  // the CRC-32/ISO-HDLC check value (ISO 3309)
  EXPECT_EQ(io::crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);
}

TEST(Png, PressureMapDecodesToItsPixels) {
  measure::PressureMap m(2, 3, 12.7);
  m.at(0, 0) = 10.0;  // the peak: red
  m.at(1, 2) = 0.5;   // below the threshold: white
  const std::string path = ::testing::TempDir() + "/map.png";
  io::write_pressure_png(path, m, 2, 0.0, 0.7);
  std::ifstream f(path, std::ios::binary);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(f)), {});
  const std::uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  ASSERT_GT(b.size(), 8u + 25u + 12u + 12u);
  EXPECT_EQ(std::memcmp(b.data(), sig, 8), 0);
  // chunks: length, type, data, CRC over type and data
  std::size_t p = 8;
  std::vector<std::uint8_t> idat;
  std::vector<std::string> types;
  while (p + 12 <= b.size()) {
    const std::uint32_t n = be32(b, p);
    const std::string type(b.begin() + std::ptrdiff_t(p + 4), b.begin() + std::ptrdiff_t(p + 8));
    types.push_back(type);
    EXPECT_EQ(be32(b, p + 8 + n), io::crc32(&b[p + 4], n + 4)) << type;
    if (type == "IHDR") {
      EXPECT_EQ(be32(b, p + 8), 6u);  // 3 columns x 2 pixels
      EXPECT_EQ(be32(b, p + 12), 4u);
      EXPECT_EQ(b[p + 16], 8);
      EXPECT_EQ(b[p + 17], 2);
    }
    if (type == "IDAT")
      idat.assign(b.begin() + std::ptrdiff_t(p + 8), b.begin() + std::ptrdiff_t(p + 8 + n));
    p += 12 + n;
  }
  EXPECT_EQ(p, b.size());
  ASSERT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  // one stored block: header 0x78 0x01, BFINAL 1, LEN and NLEN, raw data, Adler-32
  ASSERT_GE(idat.size(), 2u + 5u + 4u);
  EXPECT_EQ(idat[0], 0x78);
  EXPECT_EQ((idat[0] * 256 + idat[1]) % 31, 0);  // RFC 1950 check bits
  EXPECT_EQ(idat[2], 1);
  const std::size_t len = idat[3] | (idat[4] << 8);
  EXPECT_EQ(len ^ 0xffffu, std::size_t(idat[5] | (idat[6] << 8)));
  ASSERT_EQ(len, 4u * (1 + 6 * 3));
  const std::uint8_t* raw = &idat[7];
  std::uint32_t a = 1, s = 0;
  for (std::size_t i = 0; i < len; ++i) a = (a + raw[i]) % 65521u, s = (s + a) % 65521u;
  EXPECT_EQ(be32(idat, 7 + len), (s << 16) | a);
  auto px = [&](int x, int y) { return &raw[y * 19 + 1 + 3 * x]; };
  EXPECT_EQ(px(0, 0)[0], 255);  // peak: red
  EXPECT_EQ(px(0, 0)[1], 0);
  EXPECT_EQ(px(0, 0)[2], 0);
  EXPECT_EQ(px(5, 3)[0], 255);  // below threshold: white
  EXPECT_EQ(px(5, 3)[1], 255);
  EXPECT_EQ(px(5, 3)[2], 255);
  EXPECT_EQ(raw[0], 0);  // filter type 0
}

namespace {
/// Width, height and the raw (filter byte + RGB) rows of a small PNG of seatfe's writer (one
/// stored deflate block, as the test above decodes it).
struct Decoded {
  std::uint32_t w = 0, h = 0;
  std::vector<std::uint8_t> raw;
  const std::uint8_t* px(int x, int y) const {
    return &raw[std::size_t(y) * (1 + 3 * w) + 1 + 3 * std::size_t(x)];
  }
};
Decoded decode(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(f)), {});
  Decoded d;
  for (std::size_t p = 8; p + 12 <= b.size();) {
    const std::uint32_t n = be32(b, p);
    const std::string type(b.begin() + std::ptrdiff_t(p + 4), b.begin() + std::ptrdiff_t(p + 8));
    if (type == "IHDR") d.w = be32(b, p + 8), d.h = be32(b, p + 12);
    if (type == "IDAT") {
      const std::size_t len = b[p + 8 + 3] | (b[p + 8 + 4] << 8);
      d.raw.assign(b.begin() + std::ptrdiff_t(p + 15), b.begin() + std::ptrdiff_t(p + 15 + len));
    }
    p += 12 + n;
  }
  return d;
}
}  // namespace

TEST(Png, TwoMapsSideBySideShareOneScale) {
  measure::PressureMap sim(2, 3, 12.7), rec(2, 2, 12.7);
  sim.at(0, 0) = 10.0;  // the larger peak: red
  rec.at(1, 1) = 10.0;  // the same value on the right: red too (one scale)
  rec.at(0, 0) = 5.0;   // half the peak: neither red nor white
  const std::string path = ::testing::TempDir() + "/pair.png";
  io::write_pressure_pair_png(path, sim, rec, 1, 0.7);
  const Decoded d = decode(path);
  EXPECT_EQ(d.w, 3u + 2u + 2u);  // 3 columns, two sensors of gap, 2 columns
  EXPECT_EQ(d.h, 2u);
  ASSERT_EQ(d.raw.size(), 2u * (1 + 3 * 7));
  auto rgb = [&](int x, int y) { return std::vector<int>(d.px(x, y), d.px(x, y) + 3); };
  EXPECT_EQ(rgb(0, 0), (std::vector<int>{255, 0, 0}));
  EXPECT_EQ(rgb(6, 1), (std::vector<int>{255, 0, 0}));  // the recorded peak, same colour
  EXPECT_NE(rgb(5, 0), (std::vector<int>{255, 0, 0}));
  EXPECT_NE(rgb(5, 0), (std::vector<int>{255, 255, 255}));
  EXPECT_EQ(rgb(3, 0), (std::vector<int>{255, 255, 255}));  // the gap
  EXPECT_EQ(rgb(4, 1), (std::vector<int>{255, 255, 255}));
  measure::PressureMap tall(3, 2, 12.7);
  EXPECT_THROW(io::write_pressure_pair_png(path, sim, tall, 1, 0.7), InputError);
}
