#include "render/scalar_bar.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/nice_ticks.hpp"
#include "render/overlay.hpp"

namespace strata::render {

ScalarBarLayout scalar_bar_layout(int width, int height, int index) {
  auto scaled = [&](double fraction, int least) { return std::max(least, static_cast<int>(std::lround(height * fraction))); };
  ScalarBarLayout l;
  // Readable at 400x300 (12 px) and in proportion at 1920x1080 (36 px).
  l.font_px = std::min(128, scaled(1.0 / 30, 12));
  l.outline = scaled(1.0 / 512, 1);
  l.tick_length = scaled(1.0 / 128, 2);
  const int margin = scaled(0.02, 4);
  const int bar_width = scaled(0.025, 4);
  const int bar_height = scaled(0.4, 16);
  // A slot: the bar, its tick marks and labels of about 8 characters, and a margin.
  const int slot = bar_width + 2 * l.tick_length + 5 * l.font_px + 2 * margin;
  l.x1 = width - margin - index * slot;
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

Ticks scalar_bar_ticks(double lo, double hi, int max_ticks, bool integer) {
  Ticks ticks = nice_ticks(lo, hi, max_ticks);
  if (!integer || ticks.step >= 1) return ticks;
  // An integer field: its integers, when they fit (else only the ends, labelled anyway).
  Ticks whole;
  whole.step = 1;
  const double first = std::ceil(lo), last = std::floor(hi);
  if (last - first + 1 <= max_ticks)
    for (double v = first; v <= last; ++v) whole.values.push_back(v);
  return whole;
}

std::string range_label(double value) {
  std::string s = fmt::format("{:.3g}", value);
  if (s == "-0") s = "0";
  return s;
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

void draw_ticks(Framebuffer& image, const ScalarBarLayout& l, double lo, double hi, Font& font, Rgba8 color,
                bool integer) {
  const Ticks ticks = scalar_bar_ticks(lo, hi, l.max_ticks, integer);
  // Digits are centred on the tick: half the height of a '0' below the tick's row.
  const int half_digit = font.glyph(U'0').top / 2;
  const int right = l.x0 - l.outline - l.tick_length;
  auto row = [&](double v) {
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
    return std::clamp(static_cast<int>(std::floor(l.y1 - t * (l.y1 - l.y0))), l.y0, l.y1 - 1);
  };
  auto tick = [&](int y, const std::string& label) {
    fill_rect(image, right, y - l.outline / 2, l.x0 - l.outline, y - l.outline / 2 + l.outline, color);
    font.draw(image, label, right - l.tick_length - font.measure(label), y + half_digit, color);
  };
  // The range's ends, always (ParaView's range labels); then the nice values that leave
  // them a line of room.
  const int bottom = row(lo), top = row(hi);
  tick(bottom, range_label(lo));
  if (top != bottom) tick(top, range_label(hi));
  for (double v : ticks.values) {
    const int y = row(v);
    if (std::abs(y - bottom) < l.font_px || std::abs(y - top) < l.font_px) continue;
    tick(y, format_tick(v, ticks));
  }
}

}  // namespace

void draw_scalar_bar(Framebuffer& image, const ScalarBarLayout& layout, const ColorLut& lut, double lo, double hi,
                     const std::string& title, Font& font, Rgba8 color, bool integer) {
  draw_gradient(image, layout, lut, lo, hi);
  draw_outline(image, layout, color);
  draw_ticks(image, layout, lo, hi, font, color, integer);
  if (!title.empty()) {
    // Right-aligned with the bar so that it stays in the image; a long title runs left.
    const int x = std::max(0, layout.x1 + layout.outline - font.measure(title));
    font.draw(image, title, x, layout.y0 - layout.outline - font.descent() - layout.font_px / 2, color);
  }
}

}  // namespace strata::render
