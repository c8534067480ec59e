// Transparency: exact front-to-back compositing, independence of triangle order and thread
// count, the opaque path unchanged, and the k-buffer's overflow rule.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "filters/contour.hpp"
#include "filters/slice.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "render/transparency.hpp"

namespace strata::render {
namespace transparency_test {

using testing::pixel_camera;
using testing::triangles;

/// Unlit: every pixel of the surface is exactly its colour.
constexpr Material kFlat{1, 0, 0, 1};

/// The axis-aligned square [x0, x1] x [y0, y1] at height z, two triangles.
mesh::Mesh square(float x0, float y0, float x1, float y1, float z) {
  return triangles({x0, y0, z, x1, y0, z, x1, y1, z, x0, y1, z}, {0, 1, 2, 0, 2, 3});
}

Drawable flat(mesh::Mesh m, Rgba8 color, float opacity) {
  return {.mesh = std::move(m), .color = color, .material = kFlat, .opacity = opacity};
}

std::vector<std::uint8_t> pixels(const Framebuffer& fb) { return {fb.color(), fb.color() + fb.pixel_count() * 4}; }

/// Front-to-back "over" in double precision: layers nearest first, then the opaque colour.
Rgba8 expected(const std::vector<std::pair<Rgba8, double>>& layers, Rgba8 under) {
  double acc[3] = {0, 0, 0}, t = 1;
  for (const auto& [c, a] : layers) {
    acc[0] += t * a * c.r;
    acc[1] += t * a * c.g;
    acc[2] += t * a * c.b;
    t *= 1 - a;
  }
  auto round = [](double v) { return static_cast<std::uint8_t>(std::lround(std::min(255.0, v))); };
  return {round(acc[0] + t * under.r), round(acc[1] + t * under.g), round(acc[2] + t * under.b), 255};
}

void expect_near(Rgba8 got, Rgba8 want, const char* where) {
  EXPECT_NEAR(got.r, want.r, 1) << where;
  EXPECT_NEAR(got.g, want.g, 1) << where;
  EXPECT_NEAR(got.b, want.b, 1) << where;
  EXPECT_EQ(got.a, 255) << where;
}

TEST(Transparency, OverlappingSquaresCompositeFrontToBack) {
  const int w = 80, h = 80;
  const Rgba8 red{200, 0, 0, 255}, green{0, 200, 0, 255}, blue{0, 0, 250, 255}, grey{100, 100, 100, 255};
  const RenderOptions options{.width = w, .height = h, .background = {20, 40, 60, 255}};
  // Nearer is higher z (the camera looks down -z). A red square in front, green behind it,
  // blue behind both, over an opaque grey floor on the right half.
  std::vector<Drawable> ds = {flat(square(5, 5, 45, 45, 3), red, 0.5f), flat(square(25, 25, 65, 65, 2), green, 0.25f),
                              flat(square(15, 15, 55, 55, 1), blue, 0.75f), flat(square(40, 0, 80, 80, 0), grey, 1.0f)};
  auto render = [&](const std::vector<int>& order) {
    Scene scene;
    for (int k : order) scene.add(ds[static_cast<std::size_t>(k)]);
    return Renderer().render(scene, pixel_camera(w, h), options);
  };
  const Framebuffer fb = render({0, 1, 2, 3});
  const Rgba8 bg = options.background;
  // Raster row = h - world y; sample points well inside each region.
  auto at = [&](int x, int world_y) { return fb.pixel(x, h - world_y); };
  expect_near(at(10, 10), expected({{red, 0.5}}, bg), "red alone");
  expect_near(at(20, 20), expected({{red, 0.5}, {blue, 0.75}}, bg), "red over blue");
  expect_near(at(30, 30), expected({{red, 0.5}, {green, 0.25}, {blue, 0.75}}, bg), "three layers");
  expect_near(at(42, 42), expected({{red, 0.5}, {green, 0.25}, {blue, 0.75}}, grey), "three over grey");
  expect_near(at(60, 60), expected({{green, 0.25}}, grey), "green over grey");
  expect_near(at(50, 50), expected({{green, 0.25}, {blue, 0.75}}, grey), "green over blue over grey");
  EXPECT_EQ(at(70, 75), grey);
  EXPECT_EQ(at(2, 2), bg);
  // The three-layer value by hand: r = .5*200 + .5*.25*0 + .375*.75*0 + .09375*20.
  EXPECT_NEAR(at(30, 30).r, std::lround(100 + 0.09375 * 20), 1);
  // The depth buffer holds the opaque floor only.
  EXPECT_EQ(fb.depth_at(10, h - 10), 1.0f);
  EXPECT_LT(fb.depth_at(60, h - 60), 1.0f);
  // The order the drawables were added in changes nothing.
  EXPECT_EQ(pixels(fb), pixels(render({3, 2, 1, 0})));
  EXPECT_EQ(pixels(fb), pixels(render({1, 3, 0, 2})));
}

TEST(Transparency, SupersamplingCompositesPerSample) {
  const int w = 40, h = 40;
  Scene scene;
  scene.add(flat(square(0, 0, 40, 40, 0), {0, 0, 200, 255}, 1.0f));
  scene.add(flat(square(10, 10, 30, 30, 1), {200, 0, 0, 255}, 0.5f));
  const Framebuffer fb = Renderer().render(scene, pixel_camera(w, h), {.width = w, .height = h, .ssaa = true});
  EXPECT_EQ(fb.width(), w);
  expect_near(fb.pixel(20, 20), expected({{{200, 0, 0, 255}, 0.5}}, {0, 0, 200, 255}), "inside");
  EXPECT_EQ(fb.pixel(3, 3), (Rgba8{0, 0, 200, 255}));
}

TEST(Transparency, EdgesOfATransparentSurfaceStayOpaque) {
  const int w = 40, h = 40;
  const Rgba8 bg{0, 0, 0, 255}, edge{0, 255, 0, 255};
  Scene scene;
  Drawable d = flat(square(10, 10, 30, 30, 0), {200, 0, 0, 255}, 0.5f);
  d.mode = DrawMode::SurfaceWithEdges;
  d.edge_color = edge;
  scene.add(std::move(d));
  const Framebuffer fb = Renderer().render(scene, pixel_camera(w, h), {.width = w, .height = h, .background = bg});
  int edge_pixels = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) edge_pixels += fb.pixel(x, y) == edge;
  EXPECT_GE(edge_pixels, 4 * 19);  // the outline, in the edge colour exactly
  expect_near(fb.pixel(20, 20), expected({{{200, 0, 0, 255}, 0.5}}, bg), "inside");
}

/// The surfaces of an analytic scene: three isosurfaces of `gauss` and a slice.
std::vector<mesh::Mesh> analytic_surfaces() {
  const int n = 24;
  const double h = 1.0 / n;
  mesh::Mesh grid(mesh::UniformGrid({0, 0, 0}, {h, h, h}, {n + 1, n + 1, n + 1}));
  grid.add_field({"gauss", mesh::Association::Point, mesh::sample_points(grid, mesh::gauss_field)});
  grid.add_field({"distance", mesh::Association::Point,
                  mesh::sample_points(grid, [](const Vec3d& p) { return mesh::distance_field(p); })});
  std::vector<mesh::Mesh> out;
  for (double v : {0.2, 0.45, 0.7}) {
    filters::ContourOptions c;
    c.field = "gauss";
    c.values = {v};
    c.carry = {"distance"};
    out.push_back(filters::contour(grid, c));
  }
  filters::SliceOptions s;
  s.planes = {filters::Plane{{0.5, 0.5, 0.4}, {0.2, 0.1, 1}}.unit()};
  out.push_back(filters::slice(grid, s));
  return out;
}

/// The same triangles in a random order (points and their fields untouched).
mesh::Mesh shuffled(const mesh::Mesh& m, unsigned seed) {
  const auto& u = std::get<mesh::UnstructuredMesh>(m.geometry());
  const std::vector<std::int32_t> ids = u.connectivity().to_vector<std::int32_t>();
  std::vector<std::size_t> perm(ids.size() / 3);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::int32_t> out;
  out.reserve(ids.size());
  for (std::size_t t : perm) out.insert(out.end(), {ids[3 * t], ids[3 * t + 1], ids[3 * t + 2]});
  mesh::Mesh r(mesh::UnstructuredMesh(u.points(), mesh::CellShape::Triangle, DataArray::owned(std::move(out))));
  for (const mesh::Field& f : m.fields().all()) r.add_field(f);
  return r;
}

struct AnalyticScene {
  Scene scene;
  Camera camera;
};

/// Three transparent isosurfaces (opacities 0.3, 0.5, 0.7, coloured by distance) and an
/// opaque slice; with `seed`, every surface's triangles are shuffled.
AnalyticScene analytic_scene(const std::vector<mesh::Mesh>& surfaces, int w, int h, unsigned seed) {
  AnalyticScene a;
  const float opacity[] = {0.3f, 0.5f, 0.7f, 1.0f};
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    Drawable d;
    d.mesh = seed ? shuffled(surfaces[k], seed + static_cast<unsigned>(k)) : surfaces[k];
    d.color_by = "distance";
    d.range = std::make_pair(0.0, 0.8);
    d.opacity = opacity[k];
    a.scene.add(std::move(d));
  }
  a.camera = fit_camera(a.scene, w, h);
  a.camera.azimuth(30);
  a.camera.elevation(20);
  a.camera.orthogonalize_view_up();
  a.camera.fit_clipping_range(a.scene.bounds());
  return a;
}

TEST(Transparency, ImageDoesNotDependOnTriangleOrderOrThreads) {
  const int w = 160, h = 128;
  const std::vector<mesh::Mesh> surfaces = analytic_surfaces();
  const AnalyticScene base = analytic_scene(surfaces, w, h, 0);
  const RenderOptions options{.width = w, .height = h};
  RenderStats stats;
  const Framebuffer reference = Renderer().render(base.scene, base.camera, options, &stats);
  EXPECT_GT(stats.transparent_triangles, 1000u);
  EXPECT_GT(stats.transparent_fragments, static_cast<std::size_t>(w * h) / 4);
  EXPECT_EQ(stats.transparent_dropped, 0u);  // at most 6 layers here, the cap is 8
  const std::vector<std::uint8_t> want = pixels(reference);
  for (unsigned seed : {1u, 2u, 3u}) {
    const AnalyticScene s = analytic_scene(surfaces, w, h, seed);
    EXPECT_EQ(pixels(Renderer().render(s.scene, s.camera, options)), want) << "seed " << seed;
  }
  for (int threads : {1, 2}) {
    ThreadLimit limit(threads);
    EXPECT_EQ(pixels(Renderer().render(base.scene, base.camera, options)), want) << threads << " threads";
  }
  // A renderer reused for a second frame gives the same image.
  Renderer again;
  again.render(base.scene, base.camera, options);
  EXPECT_EQ(pixels(again.render(base.scene, base.camera, options)), want);
  // Supersampled too.
  const RenderOptions ssaa{.width = w, .height = h, .ssaa = true};
  const AnalyticScene s = analytic_scene(surfaces, w, h, 9);
  EXPECT_EQ(pixels(Renderer().render(s.scene, s.camera, ssaa)),
            pixels(Renderer().render(base.scene, base.camera, ssaa)));
}

TEST(Transparency, OpaqueScenesRenderAsBefore) {
  // Opacity 1 is the opaque path, untouched: no fragment is kept. A transparent surface
  // wholly behind an opaque one changes no pixel; one in front changes the pixels it covers.
  const int w = 160, h = 128;
  const std::vector<mesh::Mesh> surfaces = analytic_surfaces();
  Scene opaque;
  for (const mesh::Mesh& m : surfaces) opaque.add({.mesh = m, .color_by = "distance", .opacity = 1.0f});
  Camera camera = fit_camera(opaque, w, h);
  camera.azimuth(30);
  camera.fit_clipping_range(opaque.bounds());
  const RenderOptions options{.width = w, .height = h};
  RenderStats stats;
  const std::vector<std::uint8_t> z_buffered = pixels(Renderer().render(opaque, camera, options, &stats));
  EXPECT_EQ(stats.transparent_triangles, 0u);
  EXPECT_EQ(stats.transparent_fragments, 0u);

  Scene one_transparent;
  for (std::size_t k = 0; k < surfaces.size(); ++k)
    one_transparent.add({.mesh = surfaces[k], .color_by = "distance", .opacity = k == 0 ? 0.5f : 1.0f});
  EXPECT_NE(pixels(Renderer().render(one_transparent, camera, options, &stats)), z_buffered);
  EXPECT_GT(stats.transparent_fragments, 0u);

  const int sw = 48, sh = 48;
  Scene wall;
  wall.add(flat(square(0, 0, 48, 48, 2), {10, 200, 30, 255}, 1.0f));
  const std::vector<std::uint8_t> alone =
      pixels(Renderer().render(wall, pixel_camera(sw, sh), {.width = sw, .height = sh}));
  wall.add(flat(square(8, 8, 40, 40, 1), {250, 0, 0, 255}, 0.5f));  // behind the wall
  EXPECT_EQ(pixels(Renderer().render(wall, pixel_camera(sw, sh), {.width = sw, .height = sh}, &stats)), alone);
  EXPECT_EQ(stats.transparent_fragments, 0u);
  EXPECT_EQ(stats.transparent_triangles, 2u);
}

TEST(Transparency, OverflowKeepsTheNearestLayers) {
  // Twelve stacked squares of opacity 0.5 over an opaque floor, with room for 4 layers: the
  // pixel is the 4 nearest composited over the floor, the other 8 are dropped and counted.
  const int w = 32, h = 32, n = 12, cap = 4;
  const Rgba8 floor{0, 0, 0, 255};
  std::vector<Drawable> ds;
  for (int k = 0; k < n; ++k) {
    const auto c = static_cast<std::uint8_t>(20 * k);
    ds.push_back(flat(square(4, 4, 28, 28, 1 + 0.5f * static_cast<float>(k)),
                      {c, 255, static_cast<std::uint8_t>(255 - c), 255}, 0.5f));
  }
  ds.push_back(flat(square(0, 0, 32, 32, 0), floor, 1.0f));
  std::vector<std::pair<Rgba8, double>> nearest;
  for (int k = n - 1; k >= n - cap; --k) nearest.push_back({ds[static_cast<std::size_t>(k)].color, 0.5});

  auto render = [&](unsigned seed) {
    std::vector<std::size_t> order(ds.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(seed);
    if (seed) std::shuffle(order.begin(), order.end(), rng);
    Scene scene;
    for (std::size_t k : order) scene.add(ds[k]);
    RenderStats stats;
    Framebuffer fb =
        Renderer().render(scene, pixel_camera(w, h), {.width = w, .height = h, .transparent_layers = cap}, &stats);
    const std::size_t covered = 24 * 24;
    EXPECT_EQ(stats.transparent_fragments, covered * cap);
    EXPECT_EQ(stats.transparent_dropped, covered * (n - cap));
    return fb;
  };
  const Framebuffer fb = render(0);
  expect_near(fb.pixel(16, 16), expected(nearest, floor), "4 nearest of 12");
  for (unsigned seed : {5u, 6u}) EXPECT_EQ(pixels(render(seed)), pixels(fb));
  EXPECT_EQ(KBuffer::bytes(8), 397312u);  // the bound stated in transparency.hpp and docs
}

TEST(Transparency, KBufferKeepsTheNearestInOrder) {
  KBuffer kb(3);
  kb.clear();
  for (float z : {0.5f, 0.2f, 0.9f, 0.1f, 0.7f, 0.3f}) kb.insert(7, {z, 0, 0});
  ASSERT_EQ(kb.count(7), 3);
  EXPECT_EQ(kb.fragments(7)[0].depth, 0.1f);
  EXPECT_EQ(kb.fragments(7)[1].depth, 0.2f);
  EXPECT_EQ(kb.fragments(7)[2].depth, 0.3f);
  EXPECT_EQ(kb.dropped(), 3u);
  EXPECT_EQ(kb.count(6), 0);
  // Equal depths: the lower triangle id first.
  kb.insert(1, {0.5f, 9, 9});
  kb.insert(1, {0.5f, 4, 4});
  EXPECT_EQ(kb.fragments(1)[0].triangle, 4u);
}

TEST(Transparency, BadOpacityAndLayersAreErrors) {
  for (float a : {0.0f, -0.5f, 1.5f, std::nanf("")}) {
    Scene scene;
    EXPECT_THROW(scene.add(flat(square(0, 0, 1, 1, 0), {}, a)), Error) << a;
  }
  Scene scene;
  scene.add(flat(square(0, 0, 8, 8, 0), {}, 0.5f));
  for (int layers : {0, 65})
    EXPECT_THROW(Renderer().render(scene, pixel_camera(8, 8), {.width = 8, .height = 8, .transparent_layers = layers}),
                 Error);
}

}  // namespace transparency_test
}  // namespace strata::render
