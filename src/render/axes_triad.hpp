// Axes triad: three short lines in the bottom-left corner showing where the world's X, Y
// and Z axes point in this view (red, green, blue, as ParaView's orientation axes), turned
// by the camera's view rotation only, and labelled with the font.
#pragma once

#include <array>

#include "core/math.hpp"
#include "render/camera.hpp"
#include "render/font.hpp"
#include "render/framebuffer.hpp"

namespace strata::render {

struct AxesLayout {
  double cx = 0, cy = 0;  ///< the origin in pixels (x right, y down)
  double length = 0;      ///< pixels of an axis that lies in the image plane
  double line_width = 2;
  int font_px = 0;
};

inline constexpr std::array<Rgba8, 3> kAxisColors = {Rgba8{255, 0, 0, 255}, Rgba8{0, 255, 0, 255},
                                                     Rgba8{0, 0, 255, 255}};

AxesLayout axes_layout(int width, int height);

/// The world axes in view space (x right, y up, z towards the viewer): the columns of the
/// camera's view rotation.
std::array<Vec3d, 3> axes_in_view(const Camera& camera);

/// Draws the triad, the axis pointing farthest away first so that nearer ones cover it.
void draw_axes_triad(Framebuffer& image, const AxesLayout& layout, const Camera& camera, Font& font);

}  // namespace strata::render
