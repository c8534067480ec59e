#include "render/texture_slice.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "render/field_values.hpp"
#include "render/geometry_stage.hpp"
#include "render/scene.hpp"

namespace strata::render {
namespace {

/// The polygon as a Float32/Int32 triangle fan (the form Scene::add uses in place).
mesh::Mesh fan(const std::vector<Vec3d>& polygon) {
  std::vector<float> points;
  std::vector<std::int32_t> ids;
  for (const Vec3d& p : polygon)
    points.insert(points.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    ids.insert(ids.end(), {0, static_cast<std::int32_t>(k), static_cast<std::int32_t>(k + 1)});
  return mesh::Mesh(mesh::UnstructuredMesh(DataArray::owned(std::move(points), 3), mesh::CellShape::Triangle,
                                           DataArray::owned(std::move(ids))));
}

}  // namespace

TextureSliceFrame::TextureSliceFrame(const TextureSliceData& data, const FrameTransform& frame)
    : data_(&data),
      inverse_((frame.projection * frame.view).inverse()),
      sx_(2.0 / frame.width),
      sy_(2.0 / frame.height) {}

std::vector<Vec3d> plane_box_polygon(const Vec3d& origin, const Vec3d& normal, const Aabb& box) {
  if (box.empty() || !(length(normal) > 0)) return {};
  const Vec3d n = normalize(normal);
  // Where the plane crosses each of the box's 12 edges (corner a to corner b).
  std::vector<Vec3d> points;
  auto corner = [&](int c) {
    return Vec3d{c & 1 ? box.hi.x : box.lo.x, c & 2 ? box.hi.y : box.lo.y, c & 4 ? box.hi.z : box.lo.z};
  };
  for (int a = 0; a < 8; ++a)
    for (int axis = 0; axis < 3; ++axis) {
      const int b = a | (1 << axis);
      if (b == a) continue;
      const Vec3d pa = corner(a), pb = corner(b);
      const double da = dot(pa - origin, n), db = dot(pb - origin, n);
      if ((da > 0 && db > 0) || (da < 0 && db < 0)) continue;
      if (da == db) {  // the edge lies in the plane
        points.push_back(pa);
        points.push_back(pb);
        continue;
      }
      points.push_back(pa + (pb - pa) * (da / (da - db)));
    }
  if (points.size() < 3) return {};
  // Order by angle around the centre, in a basis of the plane; drop repeated corners.
  Vec3d centre{};
  for (const Vec3d& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  const Vec3d u = normalize(std::abs(n.x) < 0.9 ? cross(n, Vec3d{1, 0, 0}) : cross(n, Vec3d{0, 1, 0}));
  const Vec3d v = cross(n, u);
  std::sort(points.begin(), points.end(), [&](const Vec3d& p, const Vec3d& q) {
    return std::atan2(dot(p - centre, v), dot(p - centre, u)) < std::atan2(dot(q - centre, v), dot(q - centre, u));
  });
  const double eps = 1e-12 * std::max(1.0, length(box.extent()));
  std::vector<Vec3d> polygon;
  for (const Vec3d& p : points)
    if (polygon.empty() || length(p - polygon.back()) > eps) polygon.push_back(p);
  while (polygon.size() > 1 && length(polygon.front() - polygon.back()) <= eps) polygon.pop_back();
  if (polygon.size() < 3) return {};
  return polygon;
}

void prepare_texture_slice(PreparedDrawable& d) {
  Drawable& s = d.source;
  const TextureSlice& slice = *s.texture_slice;
  if (!slice.source) fail("texture slice: no source mesh");
  const mesh::Mesh& m = *slice.source;
  if (!(length(slice.normal) > 0) || !std::isfinite(length(slice.normal)) || !std::isfinite(length(slice.origin)))
    fail("texture slice: plane ({}, {}, {}), normal ({}, {}, {}) is not a plane", slice.origin.x, slice.origin.y,
         slice.origin.z, slice.normal.x, slice.normal.y, slice.normal.z);
  if (s.color_by.empty()) fail("texture slice: needs a point field to colour by");
  const mesh::Field* f = m.fields().find(s.color_by, mesh::Association::Point);
  if (!f) {
    if (m.fields().find(s.color_by))
      fail("texture slice: '{}' is not a point field (a texture slice interpolates point fields)", s.color_by);
    fail("texture slice: no point field '{}' (present: {})", s.color_by, m.fields().describe());
  }
  auto data = std::make_shared<TextureSliceData>();
  data->origin = slice.origin;
  data->normal = normalize(slice.normal);
  data->source = slice.source;
  data->locator = slice.locator ? slice.locator : std::make_shared<const mesh::PointLocator>(m);
  data->values = field_values(*f, s.component);
  const auto [lo, hi] = s.range ? *s.range : finite_range(data->values.data(), data->values.size());
  d.lut = ColorLut(s.color_map, lo, hi);
  s.mesh = fan(plane_box_polygon(data->origin, data->normal, data->locator->bounds()));
  d.texture = std::move(data);
}

}  // namespace strata::render
