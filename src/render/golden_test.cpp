// Whole frames against committed images (src/render/testdata/golden_*.png): a lit,
// colour-mapped sphere, a boundary with edges, shrunken elements in partition colours and a
// grid opened by element clipping. Regenerate with STRATA_UPDATE_GOLDEN=1 after a change
// that is meant to move pixels, and look at the images before committing them.
//
// Tolerance: a pixel may differ by up to 2 levels per channel (floating-point contraction
// and libm differ between compilers and CPUs, which moves a lit colour by a level or a
// colour-map lookup across one LUT entry), and at most 0.5% of the pixels may differ by more
// (a pixel centre exactly on an edge going the other way). A changed shading model,
// colour map, camera or fill rule moves far more than that.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/mesh_io.hpp"
#include "io/png_reader.hpp"
#include "mesh/generate.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "render/scene_builder.hpp"

namespace strata::render {
namespace golden_test {

constexpr int kLevelTolerance = 2;
constexpr double kOutlierFraction = 0.005;

void expect_matches_golden(const Framebuffer& fb, const std::string& name) {
  const std::string path = STRATA_SOURCE_DIR "/src/render/testdata/golden_" + name + ".png";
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

TEST(Golden, LitColourMappedSphere) {
  Scene scene;
  scene.add({.mesh = testing::uv_sphere(1, 24, 48), .color_by = "s", .color_map = ColorMap::builtin("turbo")});
  RenderOptions options;
  options.width = 96;
  options.height = 80;
  Camera camera = fit_camera(scene, options.width, options.height);
  camera.elevation(30);
  camera.orthogonalize_view_up();
  camera.fit_clipping_range(scene.bounds());
  Renderer renderer;
  expect_matches_golden(renderer.render(scene, camera, options), "sphere");
}

/// Modes through build_scene, on a generated box with a partition field written to a file.
class GoldenModes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / fmt::format("strata_golden_{}", getpid());
    std::filesystem::create_directories(dir_);
    mesh::BoxOptions box;
    box.shape = mesh::BoxShape::Hex;
    box.n = 5;
    mesh::Mesh m = mesh::generate_box(box);
    std::vector<std::int32_t> part(m.cell_count());
    for (std::size_t c = 0; c < part.size(); ++c)
      part[c] = static_cast<std::int32_t>((c % 5) / 2 + 3 * (c / 25 % 5 >= 3));
    m.add_field({"partition", mesh::Association::Cell, DataArray::owned(std::move(part))});
    path_ = (dir_ / "box.vtu").string();
    io::write_mesh(m, path_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  Framebuffer render(ObjectSpec o) const {
    SceneSpec s;
    s.width = 96;
    s.height = 72;
    s.camera.azimuth = 35;
    s.camera.elevation = 25;
    o.input = path_;
    s.objects.push_back(std::move(o));
    const BuiltScene b = build_scene(s);
    Renderer renderer;
    return renderer.render(b.scene, b.camera, b.options);
  }

  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(GoldenModes, BoundaryWithEdges) {
  ObjectSpec o;
  o.mode = ObjectMode::SurfaceWithEdges;
  o.color_by = "gauss";
  o.colormap = "cool-warm";
  expect_matches_golden(render(o), "edges");
}

TEST_F(GoldenModes, ShrunkenElementsInPartitionColours) {
  ObjectSpec o;
  o.mode = ObjectMode::Partition;
  expect_matches_golden(render(o), "partition");
  o.mode = ObjectMode::Shrink;
  o.shrink_factor = 0.6;
  o.color_by = "partition";
  o.colormap = "blue-to-red";
  expect_matches_golden(render(o), "shrink");
}

TEST_F(GoldenModes, ElementClipOpensTheGrid) {
  ObjectSpec o;
  o.clip = {filters::Plane{{0.5, 0.5, 0.5}, {1, 0, 0}}, filters::Plane{{0.5, 0.5, 0.5}, {0, 0, 1}}};
  o.clip_mode = filters::ClipOptions::Element;
  o.clip_inside_out = true;
  o.mode = ObjectMode::SurfaceWithEdges;
  o.color_by = "distance";
  expect_matches_golden(render(o), "clip");
}

}  // namespace golden_test
}  // namespace strata::render
