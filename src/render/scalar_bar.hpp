// Scalar bar: the colour map as a vertical gradient at the right of the image, ParaView's
// placement, with the title above it, its range's ends and nice tick values on its left and
// a thin outline. All sizes, the text's too, follow the image height (a thirtieth of it, at
// least 12 px), so the bar looks the same at any resolution. Several coloured fields get a
// bar each, side by side leftwards.
#pragma once

#include <string>

#include "render/color_map.hpp"
#include "render/font.hpp"
#include "render/framebuffer.hpp"
#include "render/nice_ticks.hpp"

namespace strata::render {

struct ScalarBarLayout {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the gradient, [x0, x1) x [y0, y1), high values on top
  int outline = 1;                     ///< outline width, drawn just outside the gradient
  int tick_length = 0;                 ///< tick marks left of the outline
  int font_px = 0;
  int max_ticks = 2;
};

/// The placement for an image of `width` x `height`: bar `index` 0 at the right, each next
/// one a bar's slot (the bar with its labels) further left.
ScalarBarLayout scalar_bar_layout(int width, int height, int index = 0);

/// The ticks between the range's ends: nice values, and for an integer field only integers.
Ticks scalar_bar_ticks(double lo, double hi, int max_ticks, bool integer);

/// The label of a range's end: 3 significant digits, as %.3g prints them (ParaView's range
/// labels show 3 too).
std::string range_label(double value);

/// The scalar that row y of the gradient shows: the value at the row's centre, lo at the
/// bottom edge and hi at the top edge.
double scalar_bar_value(const ScalarBarLayout& layout, double lo, double hi, int y);

/// Draws the bar: every gradient pixel is lut.lookup(scalar_bar_value(...)), made opaque;
/// the range's ends labelled, and ticks at nice values of [lo, hi] (integers only for an
/// `integer` field) where they leave the ends' labels room; the text in `font` (at
/// layout.font_px) and `color`.
void draw_scalar_bar(Framebuffer& image, const ScalarBarLayout& layout, const ColorLut& lut, double lo, double hi,
                     const std::string& title, Font& font, Rgba8 color, bool integer = false);

}  // namespace strata::render
