#include "render/annotations.hpp"

#include <cstdint>

#include "core/dtype.hpp"
#include "core/error.hpp"
#include "render/axes_triad.hpp"
#include "render/scalar_bar.hpp"

namespace strata::render {
namespace {

/// The bar's title for a drawable: its field, with " Magnitude" for a vector's length as
/// ParaView writes it.
std::string default_title(const Drawable& d) {
  return d.component == -1 ? d.color_by + " Magnitude" : d.color_by;
}

/// Whether the field a drawable is coloured by holds integers (ids, materials, counts).
bool integer_field(const Drawable& d) {
  const mesh::Field* f = d.mesh.fields().find(d.color_by);
  return f && dtype_is_integer(f->data.dtype());
}

void scalar_bar(Framebuffer& image, const Scene& scene, const Annotations& a) {
  // One bar per coloured field (and component), in the order the drawables first show them.
  std::vector<const PreparedDrawable*> coloured;
  for (const auto& d : scene.drawables()) {
    if (!d.scalars) continue;
    bool seen = false;
    for (const PreparedDrawable* c : coloured)
      seen |= c->source.color_by == d.source.color_by && c->source.component == d.source.component;
    if (!seen) coloured.push_back(&d);
  }
  if (coloured.empty()) fail("scalar bar: no surface is coloured by a field (colour one, e.g. --color-by FIELD)");
  for (std::size_t i = 0; i < coloured.size(); ++i) {
    const PreparedDrawable& d = *coloured[i];
    const ScalarBarLayout layout = scalar_bar_layout(image.width(), image.height(), static_cast<int>(i));
    // The drawable's own range when given (exact doubles for the labels), else the LUT's.
    const auto [lo, hi] = d.source.range ? *d.source.range : std::pair<double, double>(d.lut.lo(), d.lut.hi());
    Font font(layout.font_px, a.font_path);
    // The title given names the first bar; the others are their fields'.
    const std::string title = i == 0 && !a.scalar_bar_title.empty() ? a.scalar_bar_title : default_title(d.source);
    draw_scalar_bar(image, layout, d.lut, lo, hi, title, font, a.text_color, integer_field(d.source));
  }
}

}  // namespace

void draw_annotations(Framebuffer& image, const Scene& scene, const Camera& camera, const Annotations& a) {
  if (a.scalar_bar) scalar_bar(image, scene, a);
  if (a.axes) {
    const AxesLayout layout = axes_layout(image.width(), image.height());
    Font font(layout.font_px, a.font_path);
    draw_axes_triad(image, layout, camera, font);
  }
}

std::size_t add_bounding_box(Scene& scene, Rgba8 color, float line_width) {
  return add_bounding_box(scene, scene.bounds(), color, line_width);
}

std::size_t add_bounding_box(Scene& scene, const Aabb& b, Rgba8 color, float line_width) {
  if (b.empty()) return scene.drawables().size();
  std::vector<float> points;
  for (int k = 0; k < 8; ++k) {
    const Vec3d p{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
    points.insert(points.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  }
  // Corner k has bit 0 for x, 1 for y, 2 for z: an edge joins corners one bit apart.
  std::vector<std::int32_t> ids;
  for (int k = 0; k < 8; ++k)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(k & bit)) ids.insert(ids.end(), {k, k | bit});
  Drawable d;
  d.mesh = mesh::Mesh(mesh::UnstructuredMesh(DataArray::owned(std::move(points), 3), mesh::CellShape::Line,
                                             DataArray::owned(std::move(ids))));
  d.edge_color = color;
  d.line_width = line_width;
  return scene.add(std::move(d));
}

}  // namespace strata::render
