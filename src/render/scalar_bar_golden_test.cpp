// The scalar bar against a committed image (src/render/testdata/scalar_bar.png, 160x360,
// viridis over [0, 1], title "s"). Regenerate it with STRATA_UPDATE_GOLDEN=1 after a change
// that is meant to move pixels, and look at it before committing.
//
// Tolerance: the gradient, outline and tick marks involve no font and must match exactly.
// The text is FreeType's: with the FreeType that made the golden (2.12.1, Debian 12) it
// matches exactly too, but other versions hint and anti-alias glyph edges differently, so
// text pixels may differ by up to 24 levels per channel, and at most 3% of the pixels the
// text covers may differ by more (a glyph moved by a pixel). A missing label or title, a
// wrong label or a misplaced one changes far more than that.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "io/png_reader.hpp"
#include "render/annotations.hpp"
#include "render/scalar_bar.hpp"
#include "render/render_test_support.hpp"

namespace strata::render {
namespace scalar_bar_golden_test {

constexpr int kWidth = 160, kHeight = 360;
constexpr int kLevelTolerance = 24;
constexpr double kOutlierFraction = 0.03;

Framebuffer scalar_bar_image() {
  Scene scene;
  scene.add({.mesh = testing::triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {0, 1, 0.5f}),
             .color_by = "s",
             .range = std::pair{0.0, 1.0}});
  Framebuffer fb(kWidth, kHeight);
  fb.clear({82, 87, 110, 255});
  draw_annotations(fb, scene, Camera{}, {.scalar_bar = true});
  return fb;
}

TEST(ScalarBarGolden, MatchesTheCommittedImage) {
  const Framebuffer fb = scalar_bar_image();
  const std::string path = STRATA_SOURCE_DIR "/src/render/testdata/scalar_bar.png";
  if (std::getenv("STRATA_UPDATE_GOLDEN")) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    fb.write_png(path);
    GTEST_SKIP() << "wrote " << path;
  }
  const io::RgbaImage golden = io::read_png(path);
  ASSERT_EQ(golden.width, kWidth);
  ASSERT_EQ(golden.height, kHeight);
  const ScalarBarLayout l = scalar_bar_layout(kWidth, kHeight);
  const Rgba8 bg{82, 87, 110, 255};
  int text_pixels = 0, outliers = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* g = &golden.rgba[(static_cast<std::size_t>(y) * kWidth + x) * 4];
      const Rgba8 want{g[0], g[1], g[2], g[3]}, got = fb.pixel(x, y);
      // The bar with its outline and tick marks: no font involved.
      const bool exact = y >= l.y0 - l.outline && y < l.y1 + l.outline && x >= l.x0 - l.outline - l.tick_length &&
                         x < l.x1 + l.outline;
      if (exact) {
        ASSERT_EQ(got, want) << "bar pixel " << x << "," << y;
        continue;
      }
      text_pixels += want != bg || got != bg;
      const int diff = std::max({std::abs(want.r - got.r), std::abs(want.g - got.g), std::abs(want.b - got.b),
                                 std::abs(want.a - got.a)});
      outliers += diff > kLevelTolerance;
    }
  EXPECT_GT(text_pixels, 100);  // the labels and the title are there
  EXPECT_LE(outliers, kOutlierFraction * text_pixels) << outliers << " of " << text_pixels << " text pixels differ by more than "
                                                      << kLevelTolerance;
}

}  // namespace scalar_bar_golden_test
}  // namespace strata::render
