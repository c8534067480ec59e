// Whole frames of the scene modes against committed images (src/insitu/testdata/golden_*.png):
// a boundary with edges, shrunken elements in partition colours and a grid opened by element
// clipping, through build_scene. Regenerate with STRATA_UPDATE_GOLDEN=1 after a change that
// is meant to move pixels, and look at the images before committing them. Tolerance:
// render/golden_support.hpp.
#include <filesystem>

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

}  // namespace scene_golden_test
}  // namespace strata::insitu
