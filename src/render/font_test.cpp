// Font: glyphs have coverage, strings measure by advances, text blends only where it covers.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/font.hpp"

namespace strata::render {
namespace font_test {

TEST(Font, GlyphsHaveCoverageAndSpacesHaveNone) {
  Font font(24);
  const Glyph& a = font.glyph(U'A');
  ASSERT_GT(a.width, 0);
  ASSERT_GT(a.height, 0);
  int covered = 0, full = 0;
  for (std::uint8_t c : a.coverage) {
    covered += c > 0;
    full += c == 255;
  }
  EXPECT_GT(covered, a.width * a.height / 5);
  EXPECT_GT(full, 0);  // some pixels are wholly inside the letter
  EXPECT_GT(a.advance, 0);
  EXPECT_LE(a.top, font.ascent());
  const Glyph& space = font.glyph(U' ');
  EXPECT_EQ(space.coverage.size(), 0u);
  EXPECT_GT(space.advance, 0);
  // Cached: the same object again.
  EXPECT_EQ(&font.glyph(U'A'), &a);
}

TEST(Font, WidthGrowsWithLengthAndIsTheSumOfAdvances) {
  Font font(16);
  int previous = 0;
  std::string text;
  for (const char* piece : {"1", "0", ".", "2", "5", "e", "-", "9"}) {
    text += piece;
    const int w = font.measure(text);
    EXPECT_GT(w, previous) << text;
    previous = w;
  }
  EXPECT_EQ(font.measure("ab"), font.glyph(U'a').advance + font.glyph(U'b').advance);
  EXPECT_EQ(font.measure(""), 0);
  // A bigger size is wider.
  Font big(32);
  EXPECT_GT(big.measure("temperature"), font.measure("temperature"));
}

TEST(Font, DrawChangesOnlyCoveredPixels) {
  Font font(20);
  const Rgba8 bg{10, 20, 30, 255};
  Framebuffer fb(80, 30);
  fb.clear(bg);
  font.draw(fb, "T=1", 4, 22, {255, 255, 255, 255});
  const std::size_t changed = fb.count_not(bg);
  EXPECT_GT(changed, 20u);
  // Nothing left of the pen, above the ascent, or right of the measured width (+ a pixel
  // of overhang).
  const int right = 4 + font.measure("T=1") + 1;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x)
      if (x < 3 || x > right || y < 22 - font.ascent()) {
        EXPECT_EQ(fb.pixel(x, y), bg) << x << "," << y;
      }
  // Drawing off the image is clipped, not a crash.
  font.draw(fb, "clipped", -30, 5, {255, 0, 0, 255});
  font.draw(fb, "clipped", 70, 40, {255, 0, 0, 255});
}

TEST(Font, Utf8DecodesAndMalformedBytesAreReplaced) {
  EXPECT_EQ(decode_utf8("a\xC2\xB0" "b"), (std::vector<char32_t>{U'a', 0xB0, U'b'}));  // degree sign
  EXPECT_EQ(decode_utf8("\xE2\x82\xAC"), (std::vector<char32_t>{0x20AC}));            // euro sign
  EXPECT_EQ(decode_utf8("\xF0\x9F\x98\x80"), (std::vector<char32_t>{0x1F600}));
  EXPECT_EQ(decode_utf8("\xFF" "a"), (std::vector<char32_t>{0xFFFD, U'a'}));
  EXPECT_EQ(decode_utf8("\xC2"), (std::vector<char32_t>{0xFFFD}));           // truncated
  EXPECT_EQ(decode_utf8("\xC0\xAF"), (std::vector<char32_t>{0xFFFD, 0xFFFD}));  // overlong
  Font font(12);
  EXPECT_GT(font.measure("\xC2\xB0" "C"), font.measure("C"));
}

TEST(Font, MissingFileNamesThePathAndBadSizesAreRejected) {
  try {
    Font font(12, "/nonexistent/Nope.ttf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/Nope.ttf"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Font(2), Error);
  EXPECT_THROW(Font(1000), Error);
  // A file that is not a font.
  try {
    Font font(12, STRATA_SOURCE_DIR "/CMakeLists.txt");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("CMakeLists.txt"), std::string::npos) << e.what();
  }
}

}  // namespace font_test
}  // namespace strata::render
