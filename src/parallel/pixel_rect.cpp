#include "parallel/pixel_rect.hpp"

namespace strata::parallel {

PixelRect active_rect(const render::Framebuffer& image) {
  const int w = image.width(), h = image.height();
  int x0 = w, y0 = h, x1 = 0, y1 = 0;
  for (int y = 0; y < h; ++y) {
    const float* row = image.depth() + static_cast<std::size_t>(y) * w;
    // The row's first and last drawn pixel.
    int first = 0;
    while (first < w && !(row[first] < 1.0f)) ++first;
    if (first == w) continue;
    int last = w - 1;
    while (last > first && !(row[last] < 1.0f)) --last;
    x0 = std::min(x0, first);
    x1 = std::max(x1, last + 1);
    if (y0 == h) y0 = y;
    y1 = y + 1;
  }
  if (y0 == h) return {};
  return {x0, y0, x1, y1};
}

}  // namespace strata::parallel
