// Scene files: `strata render SCENE.json` — a SceneSpec written as JSON (docs/scene.md).
//
// The reader is strict, because a typo in a scene should not silently draw something
// else: unknown keys and values of the wrong type are errors whose message names the file
// and the key path ("scene.json: objects[1].contour.values[2]: expected a number, got
// string \"x\""); JSON syntax errors give the line and column. Relative input paths are
// taken from the scene file's directory, so a scene and its data travel together.
#pragma once

#include <string>
#include <string_view>

#include "insitu/scene_spec.hpp"

namespace strata::insitu {

/// Parses a scene; `what` names it in errors, `base_dir` resolves relative input paths.
SceneSpec parse_scene_json(std::string_view text, const std::string& what, const std::string& base_dir = "");

/// Reads and parses a scene file.
SceneSpec read_scene_json(const std::string& path);

}  // namespace strata::insitu
