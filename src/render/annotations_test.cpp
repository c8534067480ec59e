// Annotations: the scalar bar shows the LUT exactly, the triad turns with the camera, the
// bounding box is depth-tested geometry, and asking for nothing changes nothing.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/annotations.hpp"
#include "render/axes_triad.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "render/scalar_bar.hpp"

namespace strata::render {
namespace annotations_test {

using testing::triangles;
using testing::uv_sphere;

const Rgba8 kBackground{82, 87, 110, 255};

Rgba8 unpack(std::uint32_t packed) {
  return {static_cast<std::uint8_t>(packed), static_cast<std::uint8_t>(packed >> 8),
          static_cast<std::uint8_t>(packed >> 16), static_cast<std::uint8_t>(packed >> 24)};
}

/// A scene with one small triangle coloured by "s" over `range` (none: the data's, [0, 2]).
Scene coloured_scene(std::optional<std::pair<double, double>> range, const char* map = "viridis") {
  Scene scene;
  scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {0, 2, 1}),
             .color_by = "s",
             .color_map = ColorMap::builtin(map),
             .range = range});
  return scene;
}

Framebuffer blank(int w, int h) {
  Framebuffer fb(w, h);
  fb.clear(kBackground);
  return fb;
}

TEST(ScalarBar, GradientPixelsAreTheLutColoursExactly) {
  for (auto range : {std::optional<std::pair<double, double>>{{0.0, 1.0}}, std::optional<std::pair<double, double>>{{-3.7, 12.1}},
                     std::optional<std::pair<double, double>>{}}) {
    for (const char* map : {"viridis", "cool-warm", "turbo"}) {
      const Scene scene = coloured_scene(range, map);
      const int w = 320, h = 240;
      Framebuffer fb = blank(w, h);
      draw_annotations(fb, scene, Camera{}, {.scalar_bar = true});
      const ScalarBarLayout l = scalar_bar_layout(w, h);
      const ColorLut& lut = scene.drawables()[0].lut;
      const double lo = range ? range->first : 0, hi = range ? range->second : 2;
      ASSERT_GT(l.x1 - l.x0, 3);
      ASSERT_GT(l.y1 - l.y0, 50);
      for (int y = l.y0; y < l.y1; ++y) {
        const Rgba8 expected = unpack(lut.lookup(static_cast<float>(scalar_bar_value(l, lo, hi, y))) | 0xff000000u);
        for (int x = l.x0; x < l.x1; ++x) ASSERT_EQ(fb.pixel(x, y), expected) << map << " " << x << "," << y;
      }
      // The bar runs upwards: the bottom row is half a row above lo, the top half below hi.
      const double half_row = 0.5 * (hi - lo) / (l.y1 - l.y0);
      EXPECT_DOUBLE_EQ(scalar_bar_value(l, lo, hi, l.y1 - 1), lo + half_row);
      EXPECT_DOUBLE_EQ(scalar_bar_value(l, lo, hi, l.y0), hi - half_row);
      // The outline is the text colour, all round.
      const Rgba8 white{255, 255, 255, 255};
      EXPECT_EQ(fb.pixel(l.x0 - 1, (l.y0 + l.y1) / 2), white);
      EXPECT_EQ(fb.pixel(l.x1, (l.y0 + l.y1) / 2), white);
      EXPECT_EQ(fb.pixel((l.x0 + l.x1) / 2, l.y0 - 1), white);
      EXPECT_EQ(fb.pixel((l.x0 + l.x1) / 2, l.y1), white);
    }
  }
}

TEST(ScalarBar, LabelsAndTitleSitLeftOfAndAboveTheBarAndNothingElseChanges) {
  const int w = 400, h = 300;
  const Scene scene = coloured_scene(std::pair{0.0, 1.0});
  Framebuffer fb = blank(w, h);
  draw_annotations(fb, scene, Camera{}, {.scalar_bar = true, .scalar_bar_title = "Temperature"});
  const ScalarBarLayout l = scalar_bar_layout(w, h);
  std::size_t labels = 0, title = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (fb.pixel(x, y) == kBackground) continue;
      EXPECT_GT(x, w / 2) << "changed pixel far from the bar at " << x << "," << y;
      labels += x < l.x0 - l.outline && y >= l.y0 - l.font_px && y < l.y1 + l.font_px;
      title += y < l.y0 - l.outline;
    }
  EXPECT_GT(labels, 50u);
  EXPECT_GT(title, 50u);
  // A longer title covers more pixels; the field's name is the default.
  Framebuffer named = blank(w, h);
  draw_annotations(named, scene, Camera{}, {.scalar_bar = true});
  EXPECT_LT(named.count_not(kBackground), fb.count_not(kBackground));
}

TEST(ScalarBar, SizesFollowTheImageHeight) {
  const ScalarBarLayout small = scalar_bar_layout(640, 480), large = scalar_bar_layout(1280, 960);
  EXPECT_NEAR(large.y1 - large.y0, 2 * (small.y1 - small.y0), 1);
  EXPECT_NEAR(large.font_px, 2 * small.font_px, 1);
  EXPECT_EQ(large.x1, 1280 - (1280 - large.x1));
  EXPECT_LT(large.x1, 1280);
}

TEST(ScalarBar, TextIsReadableAtSmallSizesAndInProportionAtLargeOnes) {
  EXPECT_GE(scalar_bar_layout(400, 300).font_px, 12);
  EXPECT_EQ(scalar_bar_layout(1920, 1080).font_px, 36);
  EXPECT_EQ(scalar_bar_layout(1280, 960).font_px, 32);
}

/// Text pixels left of the bar in the rows within a third of a line of row `y`.
std::size_t text_near_row(const Framebuffer& fb, const ScalarBarLayout& l, int y) {
  std::size_t n = 0;
  for (int yy = y - l.font_px / 3; yy <= y + l.font_px / 3; ++yy)
    for (int x = 0; x < l.x0 - l.outline - l.tick_length; ++x) n += fb.pixel(x, yy) != kBackground;
  return n;
}

TEST(ScalarBar, LabelsTheRangesEnds) {
  // Nice ticks (0.2 ... 0.8) lie well inside [0.03, 0.97]: the ends get labels of their own.
  const int w = 400, h = 300;
  const Scene scene = coloured_scene(std::pair{0.03, 0.97});
  Framebuffer fb = blank(w, h);
  draw_annotations(fb, scene, Camera{}, {.scalar_bar = true});
  const ScalarBarLayout l = scalar_bar_layout(w, h);
  EXPECT_GT(text_near_row(fb, l, l.y1 - 1), 10u) << "no label at the minimum";
  EXPECT_GT(text_near_row(fb, l, l.y0), 10u) << "no label at the maximum";
  EXPECT_EQ(range_label(0.123456789), "0.123");
  EXPECT_EQ(range_label(-0.0), "0");
  EXPECT_EQ(range_label(42), "42");
}

TEST(ScalarBar, IntegerFieldsGetIntegerTicks) {
  const Ticks plain = scalar_bar_ticks(0, 3, 11, false);
  EXPECT_LT(plain.step, 1);  // 0, 0.5, 1, ...
  const Ticks whole = scalar_bar_ticks(0, 3, 11, true);
  EXPECT_EQ(whole.values, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(format_tick(2, whole), "2");
  // Less room: coarser steps, still integers.
  for (double v : scalar_bar_ticks(0, 3, 2, true).values) EXPECT_EQ(v, std::floor(v));
  // Wide ranges keep their nice steps.
  EXPECT_EQ(scalar_bar_ticks(0, 100, 6, true).step, 20);
}

TEST(ScalarBar, OneBarPerColouredField) {
  Scene scene;
  scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {0, 2, 1}),
             .color_by = "s",
             .range = std::pair{0.0, 2.0}});
  mesh::Mesh other = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {0, 2, 1});
  other.add_field({"t", mesh::Association::Point, DataArray::owned(std::vector<float>{5, 6, 7})});
  scene.add({.mesh = std::move(other),
             .color_by = "t",
             .color_map = ColorMap::builtin("turbo"),
             .range = std::pair{5.0, 7.0}});
  // A second surface coloured by "s" again adds no bar.
  scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, {0, 2, 1}),
             .color_by = "s",
             .range = std::pair{0.0, 2.0}});
  const int w = 640, h = 480;
  Framebuffer fb = blank(w, h);
  draw_annotations(fb, scene, Camera{}, {.scalar_bar = true});
  for (int i = 0; i < 2; ++i) {
    const ScalarBarLayout l = scalar_bar_layout(w, h, i);
    const ColorLut& lut = scene.drawables()[i].lut;
    const double lo = i == 0 ? 0 : 5, hi = i == 0 ? 2 : 7;
    const int y = (l.y0 + l.y1) / 2;
    EXPECT_EQ(fb.pixel((l.x0 + l.x1) / 2, y),
              unpack(lut.lookup(static_cast<float>(scalar_bar_value(l, lo, hi, y))) | 0xff000000u))
        << "bar " << i;
  }
  // No third bar.
  const ScalarBarLayout third = scalar_bar_layout(w, h, 2);
  EXPECT_EQ(fb.pixel((third.x0 + third.x1) / 2, (third.y0 + third.y1) / 2), kBackground);
  // The bars do not overlap.
  EXPECT_LT(scalar_bar_layout(w, h, 1).x1, scalar_bar_layout(w, h, 0).x0 - 2 * scalar_bar_layout(w, h).font_px);
}

TEST(ScalarBar, NeedsAColouredDrawable) {
  Scene scene;
  scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2})});
  Framebuffer fb = blank(64, 64);
  // The missing field is reported first, whatever the font.
  try {
    draw_annotations(fb, scene, Camera{}, {.scalar_bar = true, .font_path = "/nonexistent/font.ttf"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("coloured"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fb.count_not(kBackground), 0u);  // and nothing was drawn
  Scene coloured = coloured_scene(std::pair{0.0, 1.0});
  try {
    draw_annotations(fb, coloured, Camera{}, {.scalar_bar = true, .font_path = "/nonexistent/font.ttf"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
  }
}

TEST(Annotations, NoneAskedLeavesTheImageBitIdentical) {
  Scene scene;
  scene.add({.mesh = uv_sphere(1.0, 12, 16), .color_by = "s"});
  const int w = 96, h = 80;
  const Camera camera = fit_camera(scene, w, h);
  for (bool ssaa : {false, true}) {
    const RenderOptions options{.width = w, .height = h, .ssaa = ssaa};
    const Framebuffer before = Renderer().render(scene, camera, options);
    Framebuffer after = before;
    draw_annotations(after, scene, camera, {});
    ASSERT_EQ(std::memcmp(before.color(), after.color(), before.pixel_count() * 4), 0);
    ASSERT_EQ(std::memcmp(before.depth(), after.depth(), before.pixel_count() * 4), 0);
    // Overlays change colours only, never depth.
    draw_annotations(after, scene, camera, {.scalar_bar = true, .axes = true});
    EXPECT_GT(after.count_not(kBackground), before.count_not(kBackground));
    EXPECT_EQ(std::memcmp(before.depth(), after.depth(), before.pixel_count() * 4), 0);
  }
}

/// Pixels of exactly `color` left and right of column cx, above and below row cy.
struct Sides {
  int left = 0, right = 0, up = 0, down = 0;
};
Sides sides(const Framebuffer& fb, Rgba8 color, double cx, double cy) {
  Sides s;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x)
      if (fb.pixel(x, y) == color) {
        s.left += x + 0.5 < cx - 2;
        s.right += x + 0.5 > cx + 2;
        s.up += y + 0.5 < cy - 2;
        s.down += y + 0.5 > cy + 2;
      }
  return s;
}

TEST(AxesTriad, XPointsRightForTheDefaultCameraAndLeftAfterAzimuth180) {
  Scene scene = coloured_scene(std::pair{0.0, 1.0});
  const int w = 200, h = 160;
  Camera camera = fit_camera(scene, w, h);
  const AxesLayout l = axes_layout(w, h);
  Framebuffer fb = blank(w, h);
  draw_annotations(fb, scene, camera, {.axes = true});
  const Sides x = sides(fb, kAxisColors[0], l.cx, l.cy), y = sides(fb, kAxisColors[1], l.cx, l.cy);
  EXPECT_GT(x.right, static_cast<int>(l.length));
  EXPECT_EQ(x.left, 0);
  EXPECT_GT(y.up, static_cast<int>(l.length));
  EXPECT_EQ(y.down, 0);
  // The triad stays in the bottom-left quarter.
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px)
      if (fb.pixel(px, py) != kBackground) {
        EXPECT_TRUE(px < w / 2 && py > h / 2) << px << "," << py;
      }

  camera.azimuth(180);
  Framebuffer turned = blank(w, h);
  draw_annotations(turned, scene, camera, {.axes = true});
  const Sides xt = sides(turned, kAxisColors[0], l.cx, l.cy), yt = sides(turned, kAxisColors[1], l.cx, l.cy);
  EXPECT_GT(xt.left, static_cast<int>(l.length));
  EXPECT_EQ(xt.right, 0);
  EXPECT_GT(yt.up, static_cast<int>(l.length));  // still up: azimuth turns about view-up

  // The view rotation itself: world x now points to the screen's left.
  EXPECT_NEAR(axes_in_view(camera)[0].x, -1, 1e-12);
}

TEST(BoundingBox, EdgesLandOnTheProjectedCornersAndHideBehindTheSurface) {
  Scene scene;
  const Rgba8 grey{200, 200, 200, 255}, magenta{255, 0, 255, 255};
  scene.add({.mesh = uv_sphere(1.0, 32, 48), .color = grey, .material = {1, 0, 0, 1}});
  const Aabb before = scene.bounds();
  const std::size_t index = add_bounding_box(scene, magenta, 3);
  EXPECT_EQ(index, 1u);
  EXPECT_EQ(scene.drawables()[1].line_count, 12u);
  EXPECT_EQ(scene.bounds().lo, before.lo);
  EXPECT_EQ(scene.bounds().hi, before.hi);
  const int w = 200, h = 200;
  const Camera camera = fit_camera(scene, w, h);
  const Framebuffer fb = Renderer().render(scene, camera, {.width = w, .height = h, .background = kBackground});
  const Mat4 mvp = camera.projection_matrix(1.0) * camera.view_matrix();
  auto pixel_of = [&](Vec3d p) {
    const Vec3d ndc = mvp.transform_point(p);
    return fb.pixel(static_cast<int>(std::floor((ndc.x * 0.5 + 0.5) * w)),
                    static_cast<int>(std::floor((0.5 - ndc.y * 0.5) * h)));
  };
  const Aabb& b = before;
  for (int k = 0; k < 8; ++k) {
    const Vec3d corner{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
    EXPECT_EQ(pixel_of(corner), magenta) << "corner " << k;
  }
  // The middle of a back edge projects inside the sphere's outline: hidden.
  EXPECT_EQ(pixel_of({0, b.lo.y, b.lo.z}), grey);
  EXPECT_EQ(pixel_of({0, b.hi.y, b.lo.z}), grey);
  // The middle of a front edge lies outside it: drawn.
  EXPECT_EQ(pixel_of({0, b.lo.y, b.hi.z}), magenta);
  // An empty scene gets no box.
  Scene empty;
  EXPECT_EQ(add_bounding_box(empty), 0u);
  EXPECT_TRUE(empty.drawables().empty());
}

}  // namespace annotations_test
}  // namespace strata::render
