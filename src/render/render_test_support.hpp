// Small meshes and cameras for the renderer's unit tests.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "mesh/mesh.hpp"
#include "render/camera.hpp"

namespace strata::render::testing {

/// A triangle mesh from flat arrays (Float32 points, Int32 ids), optional per-point scalar.
inline mesh::Mesh triangles(std::vector<float> points, std::vector<std::int32_t> ids, std::vector<float> scalar = {},
                            std::vector<float> normals = {}) {
  mesh::Mesh m(mesh::UnstructuredMesh(DataArray::owned(std::move(points), 3), mesh::CellShape::Triangle,
                                      DataArray::owned(std::move(ids))));
  if (!scalar.empty()) m.add_field({"s", mesh::Association::Point, DataArray::owned(std::move(scalar))});
  if (!normals.empty()) m.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(normals), 3)});
  return m;
}

/// A UV sphere of `rings` latitude bands and `segments` longitudes, with unit normals and
/// the scalar "s" = z.
inline mesh::Mesh uv_sphere(double radius, int rings, int segments, Vec3d center = {0, 0, 0}) {
  std::vector<float> p, n, s;
  std::vector<std::int32_t> ids;
  for (int i = 0; i <= rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      const Vec3d d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      const Vec3d q = center + d * radius;
      p.insert(p.end(), {float(q.x), float(q.y), float(q.z)});
      n.insert(n.end(), {float(d.x), float(d.y), float(d.z)});
      s.push_back(float(d.z));
    }
  }
  auto at = [&](int i, int j) { return static_cast<std::int32_t>(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) ids.insert(ids.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + 1 < rings) ids.insert(ids.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  return triangles(std::move(p), std::move(ids), std::move(s), std::move(n));
}

/// An orthographic camera that maps world (x, y) to raster pixels (x, height - y).
inline Camera pixel_camera(int width, int height) {
  Camera c;
  c.parallel = true;
  c.position = {width * 0.5, height * 0.5, 10};
  c.focal_point = {width * 0.5, height * 0.5, 0};
  c.view_up = {0, 1, 0};
  c.parallel_scale = height * 0.5;
  c.near = 1;
  c.far = 100;
  return c;
}

}  // namespace strata::render::testing
