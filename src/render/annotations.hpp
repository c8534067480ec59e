// Annotations: what is drawn around the picture to read it — a scalar bar (the colour map
// with its title and tick labels), an axes triad and the scene's bounding box.
//
// The scalar bar and the triad are overlays: draw_annotations() paints them into the
// resolved image (after supersampling), touching only the pixels they cover. The bounding
// box is geometry: add_bounding_box() adds its 12 edges to the scene as a line drawable, so
// it is depth-tested with the surfaces and its hidden parts are hidden. Nothing here
// changes a render that asks for no annotations.
#pragma once

#include <string>

#include "render/camera.hpp"
#include "render/font.hpp"
#include "render/framebuffer.hpp"
#include "render/scene.hpp"

namespace strata::render {

struct Annotations {
  bool scalar_bar = false;       ///< for the first drawable coloured by a field
  std::string scalar_bar_title{};  ///< empty: the field's name
  bool axes = false;             ///< the axes triad, bottom left
  Rgba8 text_color{255, 255, 255, 255};
  std::string font_path{kDefaultFontPath};

  bool any() const { return scalar_bar || axes; }
};

/// Paints the overlays `annotations` asks for into `image`, the frame `scene` rendered
/// through `camera`. A scalar bar with no drawable coloured by a field is a strata::Error.
void draw_annotations(Framebuffer& image, const Scene& scene, const Camera& camera, const Annotations& annotations);

/// Adds the 12 edges of the scene's bounds as a line drawable of `color` and `line_width`
/// pixels (depth-tested like any edge); returns its index. An empty scene gets nothing
/// (returns scene.drawables().size()). The bounds, and so a fitted camera, do not change.
std::size_t add_bounding_box(Scene& scene, Rgba8 color = {255, 255, 255, 255}, float line_width = 1);
/// The same for the box `bounds` (a distributed scene's, over every rank).
std::size_t add_bounding_box(Scene& scene, const Aabb& bounds, Rgba8 color = {255, 255, 255, 255},
                             float line_width = 1);

}  // namespace strata::render
