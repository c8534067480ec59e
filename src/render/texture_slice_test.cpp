#include "render/texture_slice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "filters/slice.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"

namespace strata::render {
namespace texture_slice_test {

constexpr int kWidth = 320, kHeight = 256;

Camera oblique_camera(const Aabb& bounds) {
  Camera c;
  c.fit(bounds, static_cast<double>(kWidth) / kHeight);
  c.azimuth(35);
  c.elevation(25);
  c.orthogonalize_view_up();
  c.fit_clipping_range(bounds);
  return c;
}

Framebuffer render_one(Drawable d, const Camera& camera) {
  Scene scene;
  scene.add(std::move(d));
  Renderer renderer;
  RenderOptions options;
  options.width = kWidth;
  options.height = kHeight;
  return renderer.render(scene, camera, options);
}

struct Agreement {
  double mask_disagree = 0;  ///< pixels covered by one image only, over pixels covered by either
  double mean_diff = 0;      ///< mean over pixels both cover of the largest channel difference / 255
  double p99_diff = 0;       ///< its 99th percentile
  std::size_t covered = 0;
};

Agreement compare(const Framebuffer& a, const Framebuffer& b) {
  Agreement out;
  std::size_t either = 0, one = 0;
  std::vector<double> diffs;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    const bool ca = a.depth()[i] < 1, cb = b.depth()[i] < 1;
    either += ca || cb;
    one += ca != cb;
    if (!(ca && cb)) continue;
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.color()[4 * i + k]) - int(b.color()[4 * i + k])));
    diffs.push_back(d / 255.0);
  }
  out.covered = either;
  out.mask_disagree = either ? static_cast<double>(one) / either : 0;
  if (!diffs.empty()) {
    out.mean_diff = std::accumulate(diffs.begin(), diffs.end(), 0.0) / diffs.size();
    std::sort(diffs.begin(), diffs.end());
    out.p99_diff = diffs[diffs.size() * 99 / 100];
  }
  return out;
}

/// Renders the geometric slice (filters/slice) and the texture slice of one plane with the
/// same camera, colour map and range, and compares the images.
Agreement geometric_vs_texture(const mesh::Mesh& m, const std::string& field, const filters::Plane& plane,
                               std::optional<Camera> given = {}) {
  const auto* f = m.fields().find(field);
  const auto range = mesh::value_range(f->data, 0);
  const Camera camera = given ? *given : oblique_camera(m.bounds());

  filters::SliceOptions so;
  so.planes = {plane.unit()};
  so.carry = {field};
  Drawable geometric;
  geometric.mesh = filters::slice(m, so);
  geometric.color_by = field;
  geometric.range = range;

  Drawable texture;
  texture.texture_slice = TextureSlice{plane.origin, plane.normal, std::make_shared<const mesh::Mesh>(m)};
  texture.color_by = field;
  texture.range = range;
  const Agreement a = compare(render_one(std::move(geometric), camera), render_one(std::move(texture), camera));
  std::printf("  %s: %zu pixels covered, masks disagree in %.4f%%, colour diff mean %.5f, p99 %.5f\n",
              std::string(m.kind_name()).c_str(), a.covered, 100 * a.mask_disagree, a.mean_diff, a.p99_diff);
  return a;
}

// The stated tolerances (docs/render.md): masks agree in >= 99% of the covered pixels, the
// colour differs by a mean of <= 2/255 and by <= 8/255 in 99% of the pixels both cover.
void expect_agreement(const Agreement& a) {
  EXPECT_GT(a.covered, 5000u);
  EXPECT_LE(a.mask_disagree, 0.01);
  EXPECT_LE(a.mean_diff, 2.0 / 255);
  EXPECT_LE(a.p99_diff, 8.0 / 255);
}

TEST(TextureSlice, MatchesGeometricSliceOnUniformGrid) {
  mesh::Mesh m(mesh::UniformGrid({0, 0, 0}, {1.0 / 24, 1.0 / 20, 1.0 / 16}, {25, 21, 17}));
  m.add_field({"gauss", mesh::Association::Point, mesh::sample_points(m, mesh::gauss_field)});
  expect_agreement(geometric_vs_texture(m, "gauss", {{0.5, 0.45, 0.5}, {0.3, 0.2, 1}}));
}

TEST(TextureSlice, MatchesGeometricSliceSeenFromInside) {
  // The camera inside the grid: the polygon reaches behind it and goes through the clipper.
  mesh::Mesh m(mesh::UniformGrid({0, 0, 0}, {1.0 / 16, 1.0 / 16, 1.0 / 16}, {17, 17, 17}));
  m.add_field({"gauss", mesh::Association::Point, mesh::sample_points(m, mesh::gauss_field)});
  Camera c;
  c.position = {0.5, 0.05, 0.9};
  c.focal_point = {0.5, 0.7, 0.4};
  c.view_up = {0, 0, 1};
  c.fit_clipping_range(m.bounds());
  expect_agreement(geometric_vs_texture(m, "gauss", {{0.5, 0.5, 0.5}, {0, 0.3, 1}}, c));
}

TEST(TextureSlice, GeometryInFrontHidesTheSlice) {
  auto grid = std::make_shared<mesh::Mesh>(mesh::UniformGrid({0, 0, 0}, {0.25, 0.25, 0.25}, {5, 5, 5}));
  grid->add_field({"s", mesh::Association::Point, mesh::sample_points(*grid, [](const Vec3d& p) { return p.x; })});
  Scene scene;
  Drawable slice;
  slice.texture_slice = TextureSlice{{0.5, 0.5, 0.5}, {0, 0, 1}, grid};
  slice.color_by = "s";
  scene.add(std::move(slice));
  Drawable lid;  // a red square over the left half, above the plane
  lid.mesh = testing::triangles({0, 0, 0.8f, 0.5f, 0, 0.8f, 0.5f, 1, 0.8f, 0, 1, 0.8f}, {0, 1, 2, 0, 2, 3});
  lid.color = {255, 0, 0, 255};
  lid.material.specular = 0;
  scene.add(std::move(lid));
  Camera camera;
  camera.parallel = true;
  camera.position = {0.5, 0.5, 3};
  camera.focal_point = {0.5, 0.5, 0};
  camera.parallel_scale = 0.5;
  camera.fit_clipping_range(grid->bounds());
  Renderer renderer;
  RenderOptions options;
  options.width = options.height = 64;
  const Framebuffer& image = renderer.render(scene, camera, options);
  EXPECT_EQ(image.pixel(16, 32), (Rgba8{255, 0, 0, 255}));  // the lid wins the depth test
  EXPECT_NE(image.pixel(48, 32), (Rgba8{255, 0, 0, 255}));  // the slice shows beside it
  EXPECT_NE(image.pixel(48, 32), options.background);
}

TEST(TextureSlice, MatchesGeometricSliceOnShell) {
  const mesh::Mesh m = mesh::generate_shell(12, 8);
  expect_agreement(geometric_vs_texture(m, "temperature", {{0.05, 0, 0.1}, {0.2, 1, 0.4}}));
}

TEST(TextureSlice, MatchesGeometricSliceOnJitteredTets) {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Tet;
  o.n = 14;
  o.jitter = 0.2;
  const mesh::Mesh m = mesh::generate_box(o);
  expect_agreement(geometric_vs_texture(m, "gauss", {{0.5, 0.5, 0.45}, {-0.4, 0.3, 1}}));
}

TEST(TextureSlice, HolesShowWhatIsBehind) {
  // The shell's core is in no cell: a sphere inside it shows through the slice.
  auto shell = std::make_shared<const mesh::Mesh>(mesh::generate_shell(8, 4, 0.55, 1.0));
  Scene scene;
  Drawable core;
  core.mesh = testing::uv_sphere(0.3, 16, 32, {0, 0, -0.4});  // below the plane, inside the core
  core.color = {255, 0, 0, 255};
  core.material.specular = 0;
  scene.add(std::move(core));
  Drawable slice;
  slice.texture_slice = TextureSlice{{0, 0, 0}, {0, 0, 1}, shell};
  slice.color_by = "temperature";
  slice.color_map = ColorMap::builtin("grayscale");
  scene.add(std::move(slice));
  Camera camera;
  camera.position = {0, 0, 4};
  camera.fit_clipping_range(shell->bounds());
  Renderer renderer;
  RenderOptions options;
  options.width = options.height = 128;
  const Framebuffer& image = renderer.render(scene, camera, options);
  // The centre shows the red sphere below the plane; a point at radius 0.8 the slice (grey).
  const Rgba8 centre = image.pixel(64, 64);
  EXPECT_GT(centre.r, 100);
  EXPECT_LT(centre.g, 40);
  const double pixels_per_unit = 64 / std::tan(15 * std::acos(-1.0) / 180) / 4;
  const Rgba8 ring = image.pixel(64 + static_cast<int>(0.8 * pixels_per_unit), 64);
  EXPECT_NEAR(ring.r, ring.g, 2);
  // The box corners outside the shell are background.
  EXPECT_EQ(image.pixel(64 + static_cast<int>(0.95 * pixels_per_unit), 64 + static_cast<int>(0.95 * pixels_per_unit)),
            options.background);
}

TEST(TextureSlice, PlaneBoxPolygon) {
  const Aabb box{{0, 0, 0}, {1, 2, 3}};
  EXPECT_EQ(plane_box_polygon({0.5, 1, 1.5}, {0, 0, 1}, box).size(), 4u);
  EXPECT_EQ(plane_box_polygon({0.5, 1, 1.5}, {6, 3, 2}, box).size(), 6u);  // x + y/2 + z/3 = 1.5: a hexagon
  EXPECT_EQ(plane_box_polygon({0.1, 0, 0}, {1, 1, 1}, box).size(), 3u);    // cuts off a corner
  EXPECT_TRUE(plane_box_polygon({0, 0, 5}, {0, 0, 1}, box).empty());
  for (const Vec3d& p : plane_box_polygon({0.5, 1, 1.5}, {1, 2, 3}, box))
    EXPECT_NEAR(dot(p - Vec3d{0.5, 1, 1.5}, Vec3d{1, 2, 3}), 0, 1e-12);
}

TEST(TextureSlice, BadInputIsAnError) {
  auto shell = std::make_shared<const mesh::Mesh>(mesh::generate_shell(2, 2));
  Scene scene;
  Drawable d;
  d.texture_slice = TextureSlice{{0, 0, 0}, {0, 0, 1}, shell};
  EXPECT_THROW(scene.add(d), Error);  // no color_by
  d.color_by = "nope";
  EXPECT_THROW(scene.add(d), Error);
  d.color_by = "temperature";
  d.texture_slice->normal = {0, 0, 0};
  EXPECT_THROW(scene.add(d), Error);
  d.texture_slice->normal = {0, 0, 1};
  d.texture_slice->source = nullptr;
  EXPECT_THROW(scene.add(d), Error);
}

}  // namespace texture_slice_test
}  // namespace strata::render
