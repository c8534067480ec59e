// Comparing a rendered frame with a committed golden image, for the tests that do.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io/png_reader.hpp"
#include "render/framebuffer.hpp"

namespace strata::render::testing {

// Golden images. Tolerance: a pixel may differ by up to 2 levels per channel (floating-point
// contraction and libm differ between compilers and CPUs, which moves a lit colour by a level
// or a colour-map lookup across one LUT entry), and at most 0.5% of the pixels may differ by
// more (a pixel centre exactly on an edge going the other way). A changed shading model,
// colour map, camera or fill rule moves far more than that.
inline constexpr int kLevelTolerance = 2;
inline constexpr double kOutlierFraction = 0.005;

/// Expects `fb` to match the PNG at `path` within the tolerance above; with
/// STRATA_UPDATE_GOLDEN set, writes it there instead (and skips).
inline void expect_matches_golden(const Framebuffer& fb, const std::string& path) {
  const std::string name = std::filesystem::path(path).stem().string();
  if (std::getenv("STRATA_UPDATE_GOLDEN")) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    fb.write_png(path);
    GTEST_SKIP() << "wrote " << path;
  }
  const io::RgbaImage golden = io::read_png(path);
  ASSERT_EQ(golden.width, fb.width());
  ASSERT_EQ(golden.height, fb.height());
  std::size_t outliers = 0;
  int worst = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const std::uint8_t* g = &golden.rgba[(static_cast<std::size_t>(y) * fb.width() + x) * 4];
      const Rgba8 got = fb.pixel(x, y);
      const int diff =
          std::max({std::abs(g[0] - got.r), std::abs(g[1] - got.g), std::abs(g[2] - got.b), std::abs(g[3] - got.a)});
      worst = std::max(worst, diff);
      outliers += diff > kLevelTolerance;
    }
  EXPECT_LE(outliers, kOutlierFraction * fb.pixel_count())
      << name << ": " << outliers << " pixels differ by more than " << kLevelTolerance << " (worst " << worst << ")";
}


}  // namespace strata::render::testing
