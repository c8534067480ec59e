// Overlay painting: the few 2D primitives annotations are made of (blended pixels, filled
// rectangles, thick segments), drawn straight into a resolved Framebuffer. They touch only
// the pixels they cover and leave depth alone.
#pragma once

#include "render/framebuffer.hpp"

namespace strata::render {

/// Blends `color` into pixel (x, y) with weight coverage * alpha / 255^2; skips pixels
/// outside the framebuffer. Coverage 255 with an opaque colour writes the colour exactly.
void blend_pixel(Framebuffer& target, int x, int y, Rgba8 color, int coverage);

/// Sets the pixels of [x0, x1) x [y0, y1) (clipped to the framebuffer) to `color`.
void fill_rect(Framebuffer& target, int x0, int y0, int x1, int y1, Rgba8 color);

/// Sets the pixels whose centres lie within width / 2 of the segment (ax, ay)-(bx, by)
/// (pixel coordinates, x right, y down) to `color`: a hard-edged line, so its pixels are
/// exactly `color` and can be counted.
void draw_segment(Framebuffer& target, double ax, double ay, double bx, double by, double width, Rgba8 color);

}  // namespace strata::render
