// Whole frames against committed images (src/render/testdata/golden_*.png): a lit,
// colour-mapped sphere (the scene modes' goldens are in src/insitu/scene_golden_test.cpp).
// Regenerate with STRATA_UPDATE_GOLDEN=1 after a change that is meant to move pixels, and
// look at the images before committing them. Tolerance: golden_support.hpp.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/png_reader.hpp"
#include "mesh/generate.hpp"
#include "render/golden_support.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"

namespace strata::render {
namespace golden_test {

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
  testing::expect_matches_golden(renderer.render(scene, camera, options), STRATA_SOURCE_DIR "/src/render/testdata/golden_sphere.png");
}

}  // namespace golden_test
}  // namespace strata::render
