// PixelRect: a half-open rectangle of pixels [x0, x1) x [y0, y1), rows top to bottom as in
// render::Framebuffer. Compositing sends rectangles of images: a rank's active rectangle
// (where it drew anything, seed 000's projected bounding rectangle) clipped to the region a
// message is for.
#pragma once

#include <algorithm>
#include <cstddef>

#include "render/framebuffer.hpp"

namespace strata::parallel {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return empty() ? 0 : x1 - x0; }
  int height() const { return empty() ? 0 : y1 - y0; }
  std::size_t area() const { return static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()); }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

/// The pixels in both (empty when disjoint).
inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  PixelRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  return r.empty() ? PixelRect{} : r;
}

/// The smallest rectangle holding both (an empty one adds nothing).
inline PixelRect bounding(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b.empty() ? PixelRect{} : b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

/// The whole image.
inline PixelRect whole(const render::Framebuffer& image) { return {0, 0, image.width(), image.height()}; }

/// The bounding rectangle of the pixels with depth < 1 (something drawn); empty if none.
PixelRect active_rect(const render::Framebuffer& image);

}  // namespace strata::parallel
