#include "render/scalar_bar.hpp"

#include <algorithm>
#include <cmath>

#include "render/nice_ticks.hpp"
#include "render/overlay.hpp"

namespace strata::render {

ScalarBarLayout scalar_bar_layout(int width, int height) {
  auto scaled = [&](double fraction, int least) { return std::max(least, static_cast<int>(std::lround(height * fraction))); };
  ScalarBarLayout l;
  l.font_px = std::min(128, scaled(1.0 / 36, 8));
  l.outline = scaled(1.0 / 512, 1);
  l.tick_length = scaled(1.0 / 128, 2);
  const int margin = scaled(0.02, 4);
  const int bar_width = scaled(0.025, 4);
  const int bar_height = scaled(0.4, 16);
  l.x1 = width - margin;
  l.x0 = l.x1 - bar_width;
  // Lower right, leaving room for half a label below the bottom tick.
  l.y1 = height - margin - l.font_px / 2;
  l.y0 = l.y1 - bar_height;
  l.max_ticks = std::clamp(bar_height / (2 * l.font_px), 2, 11);
  return l;
}

double scalar_bar_value(const ScalarBarLayout& layout, double lo, double hi, int y) {
  const double t = (layout.y1 - (y + 0.5)) / (layout.y1 - layout.y0);
  return lo + (hi - lo) * t;
}

namespace {

void draw_gradient(Framebuffer& image, const ScalarBarLayout& l, const ColorLut& lut, double lo, double hi) {
  for (int y = l.y0; y < l.y1; ++y) {
    const std::uint32_t packed = lut.lookup(static_cast<float>(scalar_bar_value(l, lo, hi, y))) | 0xff000000u;
    const Rgba8 c{static_cast<std::uint8_t>(packed), static_cast<std::uint8_t>(packed >> 8),
                  static_cast<std::uint8_t>(packed >> 16), 255};
    fill_rect(image, l.x0, y, l.x1, y + 1, c);
  }
}

void draw_outline(Framebuffer& image, const ScalarBarLayout& l, Rgba8 color) {
  const int w = l.outline;
  fill_rect(image, l.x0 - w, l.y0 - w, l.x1 + w, l.y0, color);  // top
  fill_rect(image, l.x0 - w, l.y1, l.x1 + w, l.y1 + w, color);  // bottom
  fill_rect(image, l.x0 - w, l.y0, l.x0, l.y1, color);          // left
  fill_rect(image, l.x1, l.y0, l.x1 + w, l.y1, color);          // right
}

void draw_ticks(Framebuffer& image, const ScalarBarLayout& l, double lo, double hi, Font& font, Rgba8 color) {
  const Ticks ticks = nice_ticks(lo, hi, l.max_ticks);
  // Digits are centred on the tick: half the height of a '0' below the tick's row.
  const int half_digit = font.glyph(U'0').top / 2;
  const int right = l.x0 - l.outline - l.tick_length;
  for (double v : ticks.values) {
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
    const int y = std::clamp(static_cast<int>(std::floor(l.y1 - t * (l.y1 - l.y0))), l.y0, l.y1 - 1);
    fill_rect(image, right, y - l.outline / 2, l.x0 - l.outline, y - l.outline / 2 + l.outline, color);
    const std::string label = format_tick(v, ticks);
    font.draw(image, label, right - l.tick_length - font.measure(label), y + half_digit, color);
  }
}

}  // namespace

void draw_scalar_bar(Framebuffer& image, const ScalarBarLayout& layout, const ColorLut& lut, double lo, double hi,
                     const std::string& title, Font& font, Rgba8 color) {
  draw_gradient(image, layout, lut, lo, hi);
  draw_outline(image, layout, color);
  draw_ticks(image, layout, lo, hi, font, color);
  if (!title.empty()) {
    // Right-aligned with the bar so that it stays in the image; a long title runs left.
    const int x = std::max(0, layout.x1 + layout.outline - font.measure(title));
    font.draw(image, title, x, layout.y0 - layout.outline - font.descent() - layout.font_px / 2, color);
  }
}

}  // namespace strata::render
