#include "render/axes_triad.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "render/overlay.hpp"

namespace strata::render {

AxesLayout axes_layout(int width, int height) {
  (void)width;  // the triad sits in the corner whatever the width
  auto scaled = [&](double fraction, int least) { return std::max(least, static_cast<int>(std::lround(height * fraction))); };
  AxesLayout l;
  l.font_px = std::min(128, scaled(1.0 / 36, 8));
  l.length = scaled(0.07, 10);
  l.line_width = scaled(1.0 / 300, 2);
  const double reach = l.length + l.font_px;  // the axis and its label
  const int margin = scaled(0.02, 4);
  l.cx = margin + reach;
  l.cy = height - margin - reach;
  return l;
}

std::array<Vec3d, 3> axes_in_view(const Camera& camera) {
  const Mat4 view = camera.view_matrix();
  return {view.transform_vector({1, 0, 0}), view.transform_vector({0, 1, 0}), view.transform_vector({0, 0, 1})};
}

void draw_axes_triad(Framebuffer& image, const AxesLayout& l, const Camera& camera, Font& font) {
  static constexpr const char* kNames[3] = {"X", "Y", "Z"};
  const std::array<Vec3d, 3> axes = axes_in_view(camera);
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return axes[a].z < axes[b].z; });
  for (int i : order) {
    const Vec3d& v = axes[i];
    draw_segment(image, l.cx, l.cy, l.cx + v.x * l.length, l.cy - v.y * l.length, l.line_width, kAxisColors[i]);
    // The label just beyond the tip, centred on the axis' direction.
    const double reach = l.length + l.font_px * 0.6;
    const int half_width = font.measure(kNames[i]) / 2, half_height = font.glyph(U'X').top / 2;
    const int x = static_cast<int>(std::lround(l.cx + v.x * reach)) - half_width;
    const int y = static_cast<int>(std::lround(l.cy - v.y * reach)) + half_height;
    font.draw(image, kNames[i], x, y, kAxisColors[i]);
  }
}

}  // namespace strata::render
