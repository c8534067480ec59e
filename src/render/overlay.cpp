#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace strata::render {

void blend_pixel(Framebuffer& target, int x, int y, Rgba8 color, int coverage) {
  if (x < 0 || y < 0 || x >= target.width() || y >= target.height()) return;
  std::uint8_t* p = target.color() + (static_cast<std::size_t>(y) * target.width() + x) * 4;
  const int w = coverage * color.a;  // 0 .. 255^2
  const int channels[3] = {color.r, color.g, color.b};
  for (int c = 0; c < 3; ++c)
    p[c] = static_cast<std::uint8_t>((channels[c] * w + p[c] * (65025 - w) + 32512) / 65025);
  p[3] = static_cast<std::uint8_t>(std::max<int>(p[3], (255 * w + 32512) / 65025));
}

void fill_rect(Framebuffer& target, int x0, int y0, int x1, int y1, Rgba8 color) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, target.width());
  y1 = std::min(y1, target.height());
  const std::uint32_t packed = color.packed();
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      std::memcpy(target.color() + (static_cast<std::size_t>(y) * target.width() + x) * 4, &packed, 4);
}

void draw_segment(Framebuffer& target, double ax, double ay, double bx, double by, double width, Rgba8 color) {
  const double r = width * 0.5;
  const int x0 = static_cast<int>(std::floor(std::min(ax, bx) - r)), x1 = static_cast<int>(std::ceil(std::max(ax, bx) + r));
  const int y0 = static_cast<int>(std::floor(std::min(ay, by) - r)), y1 = static_cast<int>(std::ceil(std::max(ay, by) + r));
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  for (int y = std::max(y0, 0); y <= std::min(y1, target.height() - 1); ++y)
    for (int x = std::max(x0, 0); x <= std::min(x1, target.width() - 1); ++x) {
      // Distance from the pixel centre to the nearest point of the segment.
      const double px = x + 0.5 - ax, py = y + 0.5 - ay;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey <= r * r) blend_pixel(target, x, y, color, 255);
    }
}

}  // namespace strata::render
