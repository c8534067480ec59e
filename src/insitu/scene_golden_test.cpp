// Whole frames of the scene modes against committed images (src/insitu/testdata/golden_*.png):
// a boundary with edges, shrunken elements in partition colours and a grid opened by element
// clipping, through build_scene. Regenerate with STRATA_UPDATE_GOLDEN=1 after a change that
// is meant to move pixels, and look at the images before committing them. Tolerance:
// render/golden_support.hpp.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <unistd.h>

#include "insitu/scene_builder.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"
#include "render/golden_support.hpp"
#include "render/renderer.hpp"

namespace strata::insitu {
namespace scene_golden_test {

using render::Framebuffer;
using render::Renderer;

void expect_matches_golden(const Framebuffer& fb, const std::string& name) {
  render::testing::expect_matches_golden(fb, STRATA_SOURCE_DIR "/src/insitu/testdata/golden_" + name + ".png");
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

/// A box of hexahedra has flat faces: every pixel of the solid-coloured boundary is within 2
/// levels of one of the three colours its visible faces show (before feature normals, the
/// normals averaged across the box's edges shaded each face in bands, like a pillow).
TEST_F(GoldenModes, HexBoxFacesShadeFlat) {
  ObjectSpec o;
  o.color = {200, 200, 200, 255};
  const Framebuffer fb = render(o);
  const render::Rgba8 bg{82, 87, 110, 255};
  std::map<std::uint32_t, int> counts;
  auto pack = [](render::Rgba8 c) { return c.r | c.g << 8 | c.b << 16; };
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x)
      if (fb.pixel(x, y) != bg) ++counts[pack(fb.pixel(x, y))];
  std::vector<std::pair<int, std::uint32_t>> by_count;
  for (const auto& [c, n] : counts) by_count.push_back({n, c});
  std::sort(by_count.rbegin(), by_count.rend());
  ASSERT_GE(by_count.size(), 3u);
  int covered = 0, off = 0;
  for (const auto& [c, n] : counts) {
    covered += n;
    bool near = false;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t m = by_count[k].second;
      bool all = true;
      for (int shift : {0, 8, 16})
        all &= std::abs(static_cast<int>((c >> shift) & 0xff) - static_cast<int>((m >> shift) & 0xff)) <= 2;
      near |= all;
    }
    if (!near) off += n;
  }
  EXPECT_GT(covered, fb.width() * fb.height() / 5);
  EXPECT_EQ(off, 0) << "of " << covered << " pixels, " << counts.size() << " colours";
}

/// A shell clipped through its centre, seen face-on from the cut: the cut is one flat
/// colour up to its rims (before feature normals, the rims' normals were averaged with the
/// spheres' and shaded the cut's edges dark, and with specular light, in white specks).
TEST_F(GoldenModes, ClippedShellsCutIsFlatUpToItsRims) {
  const std::string shell = (dir_ / "shell.vtu").string();
  io::write_mesh(mesh::generate_shell(8, 4), shell);
  SceneSpec s;
  s.width = 96;
  s.height = 96;
  s.camera.position = Vec3d{5, 0, 0};
  s.camera.focal_point = Vec3d{0, 0, 0};
  s.camera.view_up = Vec3d{0, 0, 1};
  ObjectSpec o;
  o.input = shell;
  o.color = {200, 200, 200, 255};
  o.clip = {filters::Plane{{0, 0, 0}, {-1, 0, 0}}};
  s.objects.push_back(o);
  const BuiltScene b = build_scene(s);
  const Framebuffer fb = Renderer().render(b.scene, b.camera, b.options);
  // The cut is the annulus 0.55 < r < 1, about 19.7 to 35.8 pixels from the centre (30
  // degrees of view at distance 5); inside it the inner sphere shows through the hole.
  int covered = 0, off = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const double r = std::hypot(x + 0.5 - 48, y + 0.5 - 48);
      if (r < 21 || r > 34.5) continue;
      const render::Rgba8 c = fb.pixel(x, y);
      ++covered;
      off += std::abs(c.r - 200) > 2 || std::abs(c.g - 200) > 2 || std::abs(c.b - 200) > 2;
    }
  EXPECT_GT(covered, 1500);
  EXPECT_EQ(off, 0) << "of " << covered << " pixels";
}

}  // namespace scene_golden_test
}  // namespace strata::insitu
