// CSS's named colours (CSS Color Module Level 4: the 148 names, "steelblue", "white", ...),
// accepted wherever strata takes a colour (render::parse_color).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/framebuffer.hpp"

namespace strata::render {

/// The CSS colour called `name` (case-insensitive), if there is one.
std::optional<Rgba8> css_color(std::string_view name);
/// Every CSS colour name, in alphabetical order.
std::vector<std::string> css_color_names();

}  // namespace strata::render
