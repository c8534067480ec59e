#include "filters/feature_normals.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "filters/surface_output.hpp"

namespace strata::filters {
namespace {

/// The triangles around each point, as compressed rows (offsets into `corners`, which holds
/// triangle * 3 + corner).
struct PointCorners {
  std::vector<std::size_t> offsets;
  std::vector<std::size_t> corners;
};

PointCorners point_corners(const std::vector<std::int64_t>& tris, std::size_t points) {
  PointCorners pc;
  pc.offsets.assign(points + 1, 0);
  for (std::int64_t v : tris) ++pc.offsets[static_cast<std::size_t>(v) + 1];
  for (std::size_t i = 0; i < points; ++i) pc.offsets[i + 1] += pc.offsets[i];
  pc.corners.resize(tris.size());
  std::vector<std::size_t> next(pc.offsets.begin(), pc.offsets.end() - 1);
  for (std::size_t k = 0; k < tris.size(); ++k) pc.corners[next[static_cast<std::size_t>(tris[k])]++] = k;
  return pc;
}

}  // namespace

mesh::Mesh split_feature_normals(const mesh::Mesh& surface, const FeatureNormalsOptions& options,
                                 FilterReport* report) {
  if (!(options.feature_angle >= 0 && options.feature_angle <= 180))
    fail("feature angle {} is not in 0..180 degrees", options.feature_angle);
  const auto* u = std::get_if<mesh::UnstructuredMesh>(&surface.geometry());
  if (!u || u->single_shape() != mesh::CellShape::Triangle || options.feature_angle >= 180) return surface;
  Stopwatch clock;
  const std::size_t points = surface.point_count();
  std::vector<std::int64_t> tris;
  std::vector<Vec3d> xyz(points);
  mesh::visit_cells(surface, [&](const auto& source) {
    tris.resize(3 * source.cell_count());
    mesh::CellIds ids;
    for (std::size_t c = 0; c < source.cell_count(); ++c) {
      source.get(c, ids);
      for (int k = 0; k < 3; ++k) tris[3 * c + k] = ids.ids[k];
    }
    for (std::size_t p = 0; p < points; ++p) xyz[p] = source.point(static_cast<std::int64_t>(p));
  });
  const std::size_t triangles = tris.size() / 3;
  // Face normals: `area` twice the area times the unit normal (area weighting), `unit` unit.
  std::vector<Vec3d> area(triangles), unit(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const Vec3d a = xyz[static_cast<std::size_t>(tris[3 * t])], b = xyz[static_cast<std::size_t>(tris[3 * t + 1])],
                c = xyz[static_cast<std::size_t>(tris[3 * t + 2])];
    area[t] = cross(b - a, c - a);
    const double len = length(area[t]);
    unit[t] = len > 0 ? area[t] * (1 / len) : Vec3d{0, 0, 0};
  }
  const double cos_angle = std::cos(options.feature_angle * std::numbers::pi / 180);
  const PointCorners pc = point_corners(tris, points);
  const mesh::Field* given = surface.fields().find("Normals", mesh::Association::Point);

  // Per output point: the input point it copies and its normal.
  std::vector<std::int64_t> source_point;
  std::vector<Vec3d> normal;
  source_point.reserve(points);
  normal.reserve(points);
  std::vector<std::int32_t> out_tris(tris.size());
  std::vector<Vec3d> corner_normal;
  for (std::size_t p = 0; p < points; ++p) {
    const std::size_t b = pc.offsets[p], e = pc.offsets[p + 1];
    // A corner's normal: the sum over the point's triangles within the angle of its own.
    bool smooth = true;
    corner_normal.assign(e - b, Vec3d{0, 0, 0});
    for (std::size_t i = b; i < e; ++i) {
      const Vec3d& ni = unit[pc.corners[i] / 3];
      for (std::size_t j = b; j < e; ++j) {
        const std::size_t tj = pc.corners[j] / 3;
        if (dot(ni, unit[tj]) >= cos_angle)
          corner_normal[i - b] += area[tj];
        else
          smooth = false;
      }
    }
    if (smooth) {
      // One normal: the one given (seam-finished on a distributed surface), else the sum.
      const auto id = static_cast<std::int32_t>(source_point.size());
      source_point.push_back(static_cast<std::int64_t>(p));
      Vec3d n{0, 0, 0};
      if (given) {
        n = {given->data.as_double(p, 0), given->data.as_double(p, 1), given->data.as_double(p, 2)};
      } else {
        for (std::size_t i = b; i < e; ++i) n += area[pc.corners[i] / 3];
      }
      normal.push_back(normalize(n));
      for (std::size_t i = b; i < e; ++i) out_tris[pc.corners[i]] = id;
      continue;
    }
    // Split: one copy of the point per distinct corner normal.
    const std::size_t first = source_point.size();
    for (std::size_t i = b; i < e; ++i) {
      const Vec3d n = normalize(corner_normal[i - b]);
      std::size_t id = first;
      while (id < source_point.size() && !(normal[id].x == n.x && normal[id].y == n.y && normal[id].z == n.z)) ++id;
      if (id == source_point.size()) {
        source_point.push_back(static_cast<std::int64_t>(p));
        normal.push_back(n);
      }
      out_tris[pc.corners[i]] = static_cast<std::int32_t>(id);
    }
  }

  mesh::Mesh out(mesh::UnstructuredMesh(gather_points(surface, source_point), mesh::CellShape::Triangle,
                                        DataArray::owned(std::move(out_tris))));
  for (const auto& f : surface.fields().all()) {
    if (f.association == mesh::Association::Cell)
      out.add_field(f);
    else if (f.name != "Normals")
      out.add_field({f.name, mesh::Association::Point, gather_tuples(f.data, source_point)});
  }
  std::vector<float> flat(3 * normal.size());
  for (std::size_t i = 0; i < normal.size(); ++i) {
    flat[3 * i] = static_cast<float>(normal[i].x);
    flat[3 * i + 1] = static_cast<float>(normal[i].y);
    flat[3 * i + 2] = static_cast<float>(normal[i].z);
  }
  out.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(flat), 3)});
  if (report) report->seconds += clock.seconds();
  return out;
}

}  // namespace strata::filters
