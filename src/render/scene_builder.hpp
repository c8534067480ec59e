// build_scene: a SceneSpec made real — inputs read (each file once), filters run, drawables
// prepared, the camera placed — ready for Renderer::render.
#pragma once

#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "render/scene_spec.hpp"

namespace strata::render {

struct BuiltScene {
  Scene scene;
  Camera camera;
  RenderOptions options;
  Annotations annotations;            ///< to draw over the frame (draw_annotations)
  double read_s = 0, filter_s = 0;    ///< time reading inputs, and inside the filters
  std::vector<std::string> warnings;  ///< e.g. isovalues outside the field's range
};

/// Throws strata::Error for unreadable inputs, missing fields (the message lists those
/// present) or an impossible camera; an object's errors start with its ObjectSpec::name.
BuiltScene build_scene(const SceneSpec& spec);

/// The camera of `spec` for a scene with these bounds (see CameraSpec).
Camera place_camera(const CameraSpec& spec, const Aabb& bounds, int width, int height);

/// A categorical colour map for integer ids 0..count-1 over the range [-0.5, count - 0.5]:
/// one distinct colour per id (12 colours, repeating), for partition ids.
ColorMap categorical_map(int count);

}  // namespace strata::render
