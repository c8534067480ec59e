// The default lighting is ParaView's: a surface facing the camera shows exactly the colour
// its value has in the colour map (the colour the scalar bar shows for that value).
#include <cstdlib>

#include <gtest/gtest.h>

#include "render/render_test_support.hpp"
#include "render/renderer.hpp"

namespace strata::render {
namespace lighting_test {

/// Two face-on rectangles side by side across a w x h raster: the left one at scalar 0
/// (the map's minimum), the right one at 1 (its maximum).
mesh::Mesh two_halves(int w, int h) {
  const float x0 = 0, x1 = w * 0.5f, x2 = static_cast<float>(w), y1 = static_cast<float>(h);
  std::vector<float> p = {x0, 0, 0, x1, 0, 0, x1, y1, 0, x0, y1, 0, x1, 0, 0, x2, 0, 0, x2, y1, 0, x1, y1, 0};
  std::vector<std::int32_t> ids = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  std::vector<float> s = {0, 0, 0, 0, 1, 1, 1, 1};
  return testing::triangles(std::move(p), std::move(ids), std::move(s));
}

void expect_near(Rgba8 got, std::uint32_t want, const char* where) {
  const int r = want & 0xff, g = (want >> 8) & 0xff, b = (want >> 16) & 0xff;
  EXPECT_LE(std::abs(got.r - r), 2) << where;
  EXPECT_LE(std::abs(got.g - g), 2) << where;
  EXPECT_LE(std::abs(got.b - b), 2) << where;
}

void check_face_on(Drawable d, const char* map) {
  const int w = 64, h = 32;
  d.mesh = two_halves(w, h);
  d.color_by = "s";
  d.color_map = ColorMap::builtin(map);
  d.range = std::make_pair(0.0, 1.0);
  Scene scene;
  scene.add(std::move(d));
  const Framebuffer fb = Renderer().render(scene, testing::pixel_camera(w, h), {.width = w, .height = h});
  const ColorMap cm = ColorMap::builtin(map);
  const ColorPoint lo = cm.at(0), hi = cm.at(1);
  expect_near(fb.pixel(w / 4, h / 2), pack_rgba(lo.r, lo.g, lo.b), "at the minimum");
  expect_near(fb.pixel(3 * w / 4, h / 2), pack_rgba(hi.r, hi.g, hi.b), "at the maximum");
}

TEST(Lighting, FaceOnSurfaceShowsTheMapsEndColoursByDefault) {
  check_face_on({}, "viridis");
  check_face_on({}, "cool-warm");
}

TEST(Lighting, GouraudFaceOnSurfaceShowsTheMapsColoursToo) {
  Drawable d;
  d.shading = Shading::Gouraud;
  check_face_on(std::move(d), "viridis");
}

TEST(Lighting, UnlitSurfaceShowsTheMapsColours) {
  Drawable d;
  d.material = Material::unlit();
  check_face_on(std::move(d), "turbo");
}

TEST(Lighting, SpecularBrightensAFaceOnSurface) {
  const int w = 8, h = 8;
  Scene scene;
  Drawable d;
  d.mesh = two_halves(w, h);
  d.color = {100, 100, 100, 255};
  d.material.specular = 0.2;
  scene.add(std::move(d));
  const Framebuffer fb = Renderer().render(scene, testing::pixel_camera(w, h), {.width = w, .height = h});
  EXPECT_EQ(fb.pixel(2, 4).r, 100 + 51);  // 0.2 of white added where n.h = 1
}

}  // namespace lighting_test
}  // namespace strata::render
