// ParaView's colour-map presets beyond strata's own maps (color_map.cpp maps the names).
#pragma once

#include <vector>

#include "render/color_map.hpp"

namespace strata::render {

enum class PresetMap { Jet, RainbowUniform, BlackBody, Inferno, Plasma, RainbowDesaturated, XRay, BlueOrange };

/// The control points of a preset, t in [0, 1].
std::vector<ColorPoint> paraview_preset_points(PresetMap which);

}  // namespace strata::render
