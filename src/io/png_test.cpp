#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/png_reader.hpp"
#include "io/png_writer.hpp"

namespace strata::io {
namespace png_test {

std::vector<std::uint8_t> pattern(int width, int height) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 3);
      p[3] = static_cast<std::uint8_t>(x < width / 2 ? 255 : 128);
    }
  return rgba;
}

TEST(Png, RoundTripInMemoryKeepsEveryPixel) {
  const int w = 37, h = 23;
  const auto rgba = pattern(w, h);
  for (int level : {0, 1, 6, 9})
    for (bool sub : {false, true})
      for (bool rle : {false, true}) {
        const auto bytes = encode_png(rgba.data(), w, h, {level, sub, true, rle});
        const RgbaImage image = decode_png(bytes.data(), bytes.size());
        EXPECT_EQ(image.width, w);
        EXPECT_EQ(image.height, h);
        EXPECT_EQ(image.rgba, rgba) << "level " << level << (rle ? ", Z_RLE" : "");
      }
}

TEST(Png, ManyBandsRoundTripAndTheBytesDoNotDependOnTheThreadCount) {
  const int w = 301, h = 1000;  // bands of rows are deflated in parallel and joined
  const auto rgba = pattern(w, h);
  for (bool alpha : {true, false}) {
    const auto parallel = encode_png(rgba.data(), w, h, {1, true, alpha});
    std::vector<std::uint8_t> serial;
    {
      ThreadLimit one(1);
      serial = encode_png(rgba.data(), w, h, {1, true, alpha});
    }
    EXPECT_EQ(parallel, serial);
    const RgbaImage image = decode_png(parallel.data(), parallel.size());
    ASSERT_EQ(image.height, h);
    for (std::size_t i = 0; i < rgba.size(); ++i)
      if ((i % 4 != 3 || alpha) && image.rgba[i] != rgba[i]) {
        ADD_FAILURE() << "byte " << i << " differs (alpha " << alpha << ")";
        break;
      }
  }
}

TEST(Png, RgbOutputDropsAlphaOnly) {
  const int w = 8, h = 5;
  const auto rgba = pattern(w, h);
  const auto bytes = encode_png(rgba.data(), w, h, {1, true, false});
  const RgbaImage image = decode_png(bytes.data(), bytes.size());
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    EXPECT_EQ(image.rgba[i], rgba[i]);
    EXPECT_EQ(image.rgba[i + 2], rgba[i + 2]);
    EXPECT_EQ(image.rgba[i + 3], 255);
  }
}

TEST(Png, FileRoundTrip) {
  const std::string path = ::testing::TempDir() + "strata_png_test.png";
  const auto rgba = pattern(64, 48);
  write_png(path, rgba.data(), 64, 48);
  EXPECT_EQ(read_png(path).rgba, rgba);
  std::remove(path.c_str());
}

TEST(Png, BadInputIsAnErrorNamingTheSource) {
  const std::uint8_t junk[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  try {
    decode_png(junk, sizeof(junk), "junk.png");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.png"), std::string::npos);
  }
  // A valid header followed by truncated data.
  const auto rgba = pattern(16, 16);
  auto bytes = encode_png(rgba.data(), 16, 16);
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(decode_png(bytes.data(), bytes.size(), "cut.png"), Error);
  EXPECT_THROW(read_png("/nonexistent/x.png"), Error);
  EXPECT_THROW(encode_png(rgba.data(), 0, 16), Error);
}

}  // namespace png_test
}  // namespace strata::io
