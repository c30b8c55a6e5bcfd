// PNG writer: written files decoded by libpng's reader (an independent decoder of the format),
// pixels as the colour ramp puts them, and a failed write that leaves the earlier file whole.
#include <gtest/gtest.h>
#include <png.h>

#include <filesystem>
#include <fstream>

#include "seatfe/core/error.hpp"
#include "seatfe/io/png_writer.hpp"

using namespace seatfe;

namespace {
/// Width, height and the RGB pixels of a PNG file, rows top to bottom.
struct Decoded {
  std::uint32_t w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<int> px(int x, int y) const {
    const std::uint8_t* p = &rgb[(std::size_t(y) * w + std::size_t(x)) * 3];
    return {p[0], p[1], p[2]};
  }
};
Decoded decode(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Decoded d;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << path << ": " << image.message;
    return d;
  }
  EXPECT_EQ(image.format & PNG_FORMAT_FLAG_COLOR, PNG_FORMAT_FLAG_COLOR);
  EXPECT_EQ(image.format & PNG_FORMAT_FLAG_ALPHA, 0u);
  image.format = PNG_FORMAT_RGB;
  d.w = image.width;
  d.h = image.height;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) << image.message;
  return d;
}
}  // namespace

TEST(Png, PressureMapDecodesToItsPixels) {
  measure::PressureMap m(2, 3, 12.7);
  m.at(0, 0) = 10.0;  // the peak: red
  m.at(1, 2) = 0.5;   // below the threshold: white
  const std::string path = ::testing::TempDir() + "/map.png";
  io::write_pressure_png(path, m, 2, 0.0, 0.7);
  const Decoded d = decode(path);
  EXPECT_EQ(d.w, 6u);  // 3 columns x 2 pixels
  EXPECT_EQ(d.h, 4u);
  ASSERT_EQ(d.rgb.size(), 6u * 4u * 3u);
  for (int y : {0, 1})
    for (int x : {0, 1}) EXPECT_EQ(d.px(x, y), (std::vector<int>{255, 0, 0}));  // peak: red
  for (int y : {2, 3})
    for (int x : {4, 5}) EXPECT_EQ(d.px(x, y), (std::vector<int>{255, 255, 255}));  // white
  EXPECT_EQ(d.px(2, 0), (std::vector<int>{255, 255, 255}));                         // zero: white
}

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
  ASSERT_EQ(d.rgb.size(), 2u * 3 * 7);
  EXPECT_EQ(d.px(0, 0), (std::vector<int>{255, 0, 0}));
  EXPECT_EQ(d.px(6, 1), (std::vector<int>{255, 0, 0}));  // the recorded peak, same colour
  EXPECT_NE(d.px(5, 0), (std::vector<int>{255, 0, 0}));
  EXPECT_NE(d.px(5, 0), (std::vector<int>{255, 255, 255}));
  EXPECT_EQ(d.px(3, 0), (std::vector<int>{255, 255, 255}));  // the gap
  EXPECT_EQ(d.px(4, 1), (std::vector<int>{255, 255, 255}));
  measure::PressureMap tall(3, 2, 12.7);
  EXPECT_THROW(io::write_pressure_pair_png(path, sim, tall, 1, 0.7), InputError);
}

TEST(Png, AFailedWriteNamesTheFileAndKeepsTheEarlierOne) {
  const std::string path = ::testing::TempDir() + "/kept.png";
  io::write_png(path, 1, 1, {1, 2, 3});
  EXPECT_THROW(io::write_png(path, 2, 1, {1, 2, 3}), InputError);  // pixels for one, not two
  try {
    io::write_png("/nonexistent/dir/x.png", 1, 1, {1, 2, 3});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
  }
  EXPECT_EQ(decode(path).px(0, 0), (std::vector<int>{1, 2, 3}));
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
}
