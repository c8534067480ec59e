// The rasterizer's exactness: fill rule, coverage, clipping, order independence.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "mesh/generate.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"

namespace strata::render {
namespace rasterizer_test {

using testing::pixel_camera;
using testing::triangles;
using testing::uv_sphere;

/// Counts fragments per pixel through the fragment hook.
struct Coverage {
  int width, height;
  std::unique_ptr<std::atomic<int>[]> counts;
  Coverage(int w, int h) : width(w), height(h), counts(new std::atomic<int>[static_cast<std::size_t>(w) * h]) {
    for (int i = 0; i < w * h; ++i) counts[i] = 0;
  }
  FragmentHook hook() {
    return [this](int x, int y, float, std::uint32_t) { counts[static_cast<std::size_t>(y) * width + x]++; };
  }
  int at(int x, int y) const { return counts[static_cast<std::size_t>(y) * width + x]; }
};

/// A square [lo, hi]^2 cut into an n x n grid of jittered cells, two triangles each, in a
/// random mix of windings.
mesh::Mesh jittered_grid(double lo, double hi, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<float> p;
  const double h = (hi - lo) / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = lo + i * h, y = lo + j * h;
      if (i > 0 && i < n) x += jitter(rng) * h;
      if (j > 0 && j < n) y += jitter(rng) * h;
      p.insert(p.end(), {float(x), float(y), 0.0f});
    }
  std::vector<std::int32_t> ids;
  std::bernoulli_distribution flip(0.5);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::int32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if (flip(rng))
        ids.insert(ids.end(), {a, b, d, a, d, c});
      else
        ids.insert(ids.end(), {b, a, c, b, c, d});
    }
  return triangles(std::move(p), std::move(ids));
}

/// A fan of `n` thin triangles around a centre, covering a regular polygon.
mesh::Mesh fan(double cx, double cy, double radius, int n) {
  std::vector<float> p = {float(cx), float(cy), 0};
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    p.insert(p.end(), {float(cx + radius * std::cos(a)), float(cy + radius * std::sin(a)), 0.0f});
  }
  std::vector<std::int32_t> ids;
  for (int k = 0; k < n; ++k) ids.insert(ids.end(), {0, 1 + k, 1 + (k + 1) % n});
  return triangles(std::move(p), std::move(ids));
}

TEST(Rasterizer, TopLeftRuleDrawsEveryPixelOfATilingOnce) {
  const int w = 150, h = 130;
  std::mt19937 rng(7);
  for (int n : {3, 17, 60}) {
    Scene scene;
    const double lo = 10.37, hi = 120.71;
    scene.add({.mesh = jittered_grid(lo, hi, n, rng)});
    Coverage coverage(w, h);
    RenderOptions options{.width = w, .height = h, .fragment_hook = coverage.hook()};
    Renderer().render(scene, pixel_camera(w, h), options);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        // World y of the pixel centre (the camera flips y).
        const double cx = x + 0.5, cy = h - (y + 0.5);
        const int expected = (cx > lo && cx < hi && cy > lo && cy < hi) ? 1 : 0;
        ASSERT_EQ(coverage.at(x, y), expected) << "n " << n << " pixel " << x << "," << y;
      }
  }
}

TEST(Rasterizer, FanCentreAndSpokesAreDrawnOnce) {
  const int w = 160, h = 96;
  Scene scene;
  // The centre sits exactly on a pixel centre, so every spoke passes through it.
  scene.add({.mesh = fan(48.5, 48.5, 40.3, 97)});
  scene.add({.mesh = fan(130.0, 20.0, 12.0, 16)});  // centre on a pixel corner
  Coverage coverage(w, h);
  Renderer().render(scene, pixel_camera(w, h), {.width = w, .height = h, .fragment_hook = coverage.hook()});
  int covered = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ASSERT_LE(coverage.at(x, y), 1) << x << "," << y;
      covered += coverage.at(x, y);
    }
  EXPECT_EQ(coverage.at(48, h - 49), 1);  // the big fan's centre pixel
  EXPECT_GT(covered, 4000);
}

double covered_fraction_error(const Framebuffer& fb, Rgba8 background, double expected) {
  return std::abs(static_cast<double>(fb.count_not(background)) - expected) / expected;
}

TEST(Rasterizer, OrthographicSphereCoversPiRSquared) {
  const int w = 400, h = 300;
  Scene scene;
  scene.add({.mesh = uv_sphere(1.0, 200, 400)});
  Camera c;
  c.parallel = true;
  c.position = {0, 0, 5};
  c.parallel_scale = 1.25;  // r = 1 world unit is h / 2.5 = 120 pixels
  c.near = 1;
  c.far = 10;
  RenderOptions options{.width = w, .height = h, .background = {0, 0, 0, 255}};
  const Framebuffer fb = Renderer().render(scene, c, options);
  const double r = h / 2.5;
  EXPECT_LT(covered_fraction_error(fb, options.background, std::numbers::pi * r * r), 0.005);
}

TEST(Rasterizer, PerspectiveSphereCoversItsProjectedDisc) {
  const int w = 320, h = 320;
  Scene scene;
  scene.add({.mesh = uv_sphere(1.0, 200, 400)});
  for (double d : {3.0, 6.0}) {
    Camera c;
    c.position = {0, 0, d};
    c.view_angle = 40;
    c.near = 0.5;
    c.far = 20;
    RenderOptions options{.width = w, .height = h, .background = {0, 0, 0, 255}};
    const Framebuffer fb = Renderer().render(scene, c, options);
    // The silhouette is a circle of angular radius asin(r / d).
    const double t = std::tan(std::asin(1.0 / d)) / std::tan(20 * std::numbers::pi / 180);
    const double radius = t * h / 2;
    EXPECT_LT(covered_fraction_error(fb, options.background, std::numbers::pi * radius * radius), 0.005) << d;
  }
}

TEST(Rasterizer, NearPlaneCutsTrianglesInsteadOfDroppingThem) {
  // A floor from behind the camera to far ahead: only the part in front is visible, below
  // the horizon (the lower half of the image).
  const int w = 64, h = 64;
  Scene scene;
  scene.add({.mesh = triangles({-50, -1, 50, 50, -1, 50, 0, -1, -200}, {0, 1, 2})});
  Camera c;
  c.position = {0, 0, 0};
  c.focal_point = {0, 0, -1};
  c.near = 0.1;
  c.far = 1000;
  // (The floor is seen edge-on: unlit by the headlight with no ambient term, it is black.)
  RenderOptions options{.width = w, .height = h, .background = {0, 0, 200, 255}};
  RenderStats stats;
  const Framebuffer fb = Renderer().render(scene, c, options, &stats);
  EXPECT_EQ(stats.clipped, 1u);
  EXPECT_NE(fb.pixel(w / 2, h - 1), options.background);  // right below the camera
  EXPECT_EQ(fb.pixel(w / 2, 0), options.background);      // the sky
  EXPECT_GT(fb.count_not(options.background), std::size_t(w * h / 4));
  // No pixel above the horizon row.
  for (int y = 0; y < h / 2 - 1; ++y)
    for (int x = 0; x < w; ++x) ASSERT_EQ(fb.pixel(x, y), options.background) << x << "," << y;
}

TEST(Rasterizer, HugeTrianglesBeyondTheGuardBandStillCoverTheScreen) {
  const int w = 80, h = 60;
  Scene scene;
  const float big = 1e7f;
  scene.add({.mesh = triangles({-big, -big, 0, big, -big, 0, 0, big, 0}, {0, 1, 2})});
  Camera c;
  c.parallel = true;
  c.position = {0, 0, 1};
  c.parallel_scale = 1;
  c.near = 0.5;
  c.far = 2;
  RenderOptions options{.width = w, .height = h, .background = {0, 0, 0, 255}};
  RenderStats stats;
  const Framebuffer fb = Renderer().render(scene, c, options, &stats);
  EXPECT_EQ(stats.clipped, 1u);
  EXPECT_EQ(fb.count_not(options.background), std::size_t(w * h));
}

TEST(Rasterizer, ImageDoesNotDependOnTriangleOrder) {
  const int w = 200, h = 160;
  const mesh::Mesh sphere = uv_sphere(1.0, 40, 80);
  const auto& u = std::get<mesh::UnstructuredMesh>(sphere.geometry());
  std::vector<std::int32_t> ids = u.connectivity().to_vector<std::int32_t>();
  std::vector<float> points = u.points().to_vector<float>();
  std::vector<float> normals = sphere.fields().get("Normals").data.to_vector<float>();
  std::vector<float> s = sphere.fields().get("s").data.to_vector<float>();
  Camera c;
  c.position = {0.3, 0.2, 4};
  c.near = 1;
  c.far = 10;
  RenderOptions options{.width = w, .height = h};
  auto render = [&](const std::vector<std::int32_t>& order) {
    Scene scene;
    scene.add({.mesh = triangles(points, order, s, normals), .color_by = "s"});
    return Renderer().render(scene, c, options);
  };
  const Framebuffer a = render(ids);
  std::mt19937 rng(3);
  std::vector<std::size_t> perm(ids.size() / 3);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::int32_t> shuffled;
  for (std::size_t t : perm) shuffled.insert(shuffled.end(), {ids[3 * t], ids[3 * t + 1], ids[3 * t + 2]});
  const Framebuffer b = render(shuffled);
  EXPECT_EQ(std::vector<std::uint8_t>(a.color(), a.color() + a.pixel_count() * 4),
            std::vector<std::uint8_t>(b.color(), b.color() + b.pixel_count() * 4));
  EXPECT_GT(a.count_not(options.background), 1000u);
}

TEST(Rasterizer, DepthIsNearerInFrontAndOneOnTheBackground) {
  const int w = 64, h = 64;
  Scene scene;
  scene.add({.mesh = uv_sphere(1.0, 30, 60)});
  Camera c;
  c.position = {0, 0, 4};
  c.near = 1;
  c.far = 10;
  const Framebuffer fb = Renderer().render(scene, c, {.width = w, .height = h});
  EXPECT_EQ(fb.depth_at(0, 0), 1.0f);
  const float centre = fb.depth_at(w / 2, h / 2);
  EXPECT_GT(centre, 0.0f);
  EXPECT_LT(centre, fb.depth_at(w / 2 + 12, h / 2));  // the sphere curves away
  // Window depth of the sphere's front point at eye distance 3.
  const double n = 1, f = 10, z_eye = -3;
  const double z_ndc = ((f + n) / (f - n) * z_eye * -1 - 2 * f * n / (f - n)) / -z_eye;
  EXPECT_NEAR(centre, (z_ndc + 1) / 2, 2e-3);
}

TEST(Rasterizer, BackgroundIsExactWithoutSupersampling) {
  const int w = 90, h = 70;
  Scene scene;
  // Unlit: every surface pixel is exactly the colour.
  scene.add({.mesh = uv_sphere(1.0, 20, 40), .color = {250, 10, 10, 255}, .material = {1, 0, 0, 1}});
  Camera c = fit_camera(scene, w, h);
  const Rgba8 bg{1, 2, 3, 255};
  const Framebuffer plain = Renderer().render(scene, c, {.width = w, .height = h, .background = bg});
  const Framebuffer smooth = Renderer().render(scene, c, {.width = w, .height = h, .background = bg, .ssaa = true});
  EXPECT_EQ(smooth.width(), w);
  EXPECT_EQ(smooth.height(), h);
  // Every pixel is either exactly the background or a pure surface colour (red dominant).
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = plain.pixel(x, y);
      if (p != bg) {
        ASSERT_EQ(p, (Rgba8{250, 10, 10, 255})) << x << "," << y;
      } else {
        ASSERT_EQ(plain.depth_at(x, y), 1.0f);
      }
    }
  // Supersampling blends the silhouette: colours appear that are neither.
  std::size_t blended = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = smooth.pixel(x, y);
      blended += p != bg && p != Rgba8{250, 10, 10, 255};
    }
  EXPECT_GT(blended, 0u);
}

TEST(Rasterizer, BackFaceCullingKeepsTheFrontHalf) {
  const int w = 100, h = 100;
  const Rgba8 bg{0, 0, 0, 255};
  Camera c;
  c.parallel = true;
  c.position = {0, 0, 5};
  c.parallel_scale = 1.5;
  c.near = 1;
  c.far = 10;
  // A counter-clockwise (front-facing) and a clockwise (back-facing) triangle.
  Scene scene;
  scene.add({.mesh = triangles({-1, -1, 0, 0, -1, 0, -1, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2, 3, 4, 5}),
             .cull_back_faces = true});
  const Framebuffer fb = Renderer().render(scene, c, {.width = w, .height = h, .background = bg});
  EXPECT_NE(fb.pixel(30, 70), bg);  // lower left: the front-facing one
  EXPECT_EQ(fb.pixel(70, 30), bg);  // upper right: culled
}

TEST(Rasterizer, EdgesAreDrawnOverTheirSurfaceAndHiddenBehindIt) {
  const int w = 120, h = 120;
  const Rgba8 bg{0, 0, 0, 255};
  Scene surface, edged;
  const mesh::Mesh sphere = uv_sphere(1.0, 8, 12);
  surface.add({.mesh = sphere, .color = {200, 200, 200, 255}});
  edged.add({.mesh = sphere,
             .color = {200, 200, 200, 255},
             .mode = DrawMode::SurfaceWithEdges,
             .edge_color = {255, 0, 0, 255}});
  Camera c = fit_camera(surface, w, h);
  const Framebuffer a = Renderer().render(surface, c, {.width = w, .height = h, .background = bg});
  RenderStats stats;
  const Framebuffer b = Renderer().render(edged, c, {.width = w, .height = h, .background = bg}, &stats);
  EXPECT_GT(stats.lines, 0u);
  std::size_t red = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) red += b.pixel(x, y) == Rgba8{255, 0, 0, 255};
  // The visible edges (about half of them) show; the surface still dominates.
  EXPECT_GT(red, 300u);
  EXPECT_LT(red, a.count_not(bg) / 2);
  // Edges may only widen the silhouette by their half width.
  EXPECT_GE(b.count_not(bg), a.count_not(bg));
  EXPECT_LT(b.count_not(bg), a.count_not(bg) + 4 * w);
}

TEST(Rasterizer, ScalarsAreLookedUpPerPixelSoBandsStaySharp) {
  const int w = 128, h = 128;
  // A step map: black below the middle, white above.
  const ColorMap step("step", {{0, 0, 0, 0}, {0.49, 0, 0, 0}, {0.51, 1, 1, 1}, {1, 1, 1, 1}});
  Scene scene;
  scene.add({.mesh = triangles({0, 0, 0, 128, 0, 0, 0, 128, 0}, {0, 1, 2}, {0, 1, 0}),
             .color_by = "s",
             .color_map = step,
             .material = {1, 0, 0, 1}});
  const Framebuffer fb = Renderer().render(scene, pixel_camera(w, h), {.width = w, .height = h});
  std::size_t black = 0, white = 0, between = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = fb.pixel(x, y);
      if (p == Rgba8{82, 87, 110, 255}) continue;
      black += p.r == 0;
      white += p.r == 255;
      between += p.r > 0 && p.r < 255;
    }
  EXPECT_GT(black, 2000u);
  EXPECT_GT(white, 1800u);                 // s > 0.51: (1 - 0.51)^2 of the 8192-pixel triangle
  EXPECT_LT(between, std::size_t(2 * h));  // only along the band's edge (the 2% ramp)
}

TEST(Rasterizer, SameImageWithOneThreadOrAll) {
  const int w = 300, h = 200;
  Scene scene;
  scene.add({.mesh = uv_sphere(1.0, 60, 120), .color_by = "s", .mode = DrawMode::SurfaceWithEdges});
  scene.add({.mesh = uv_sphere(0.5, 20, 40, {0.8, 0.3, 0.5}), .shading = Shading::Gouraud});
  const Camera c = fit_camera(scene, w, h);
  const RenderOptions options{.width = w, .height = h};
  const Framebuffer all = Renderer().render(scene, c, options);
  Framebuffer one;
  {
    ThreadLimit limit(1);
    one = Renderer().render(scene, c, options);
  }
  EXPECT_EQ(std::vector<std::uint8_t>(all.color(), all.color() + all.pixel_count() * 4),
            std::vector<std::uint8_t>(one.color(), one.color() + one.pixel_count() * 4));
}

TEST(Rasterizer, BadDrawablesAreErrors) {
  Scene scene;
  EXPECT_THROW(scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 5})}), Error);
  EXPECT_THROW(scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}), .color_by = "nope"}), Error);
  EXPECT_THROW(scene.add({.mesh = triangles({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}), .line_width = 7}), Error);
  mesh::BoxOptions box;
  box.n = 2;
  EXPECT_THROW(scene.add({.mesh = mesh::generate_box(box)}), Error);
  EXPECT_THROW(Renderer().render(scene, Camera{}, {.width = 0, .height = 10}), Error);
}

}  // namespace rasterizer_test
}  // namespace strata::render
