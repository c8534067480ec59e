// Test helper: the geometric facts a user checks of a triangle surface.
#pragma once

#include <map>

#include "mesh/mesh.hpp"

namespace strata::filters {

using mesh::Mesh;

struct SurfaceFacts {
  std::size_t triangles = 0, vertices = 0;
  double area = 0;
  bool watertight = true;  // every edge in exactly two triangles, once in each direction
  long euler = 0;          // V - E + F
  double normal_alignment = 1;  // min over triangles of dot(face normal, mean vertex normal)
};

inline SurfaceFacts facts(const Mesh& surface) {
  SurfaceFacts f;
  const auto& m = std::get<mesh::UnstructuredMesh>(surface.geometry());
  const auto conn = m.connectivity().view<std::int32_t>();
  const auto pts = m.points().view<float>();
  auto p = [&](std::int32_t i) { return Vec3d{pts(i, 0), pts(i, 1), pts(i, 2)}; };
  f.triangles = m.cell_count();
  f.vertices = m.point_count();
  std::map<std::pair<int, int>, int> directed;
  const auto* normals = surface.fields().find("Normals", mesh::Association::Point);
  for (std::size_t t = 0; t < f.triangles; ++t) {
    const int a = conn(3 * t), b = conn(3 * t + 1), c = conn(3 * t + 2);
    const Vec3d n = cross(p(b) - p(a), p(c) - p(a));
    f.area += 0.5 * length(n);
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
    if (normals && length(n) > 1e-12) {
      Vec3d vn{};
      for (int v : {a, b, c}) vn += Vec3d{normals->data.as_double(v, 0), normals->data.as_double(v, 1), normals->data.as_double(v, 2)};
      f.normal_alignment = std::min(f.normal_alignment, dot(normalize(n), normalize(vn)));
    }
  }
  std::size_t edges = 0;
  for (const auto& [e, count] : directed) {
    if (count != 1 || !directed.count({e.second, e.first})) f.watertight = false;
    if (e.first < e.second || !directed.count({e.second, e.first})) ++edges;
  }
  f.euler = static_cast<long>(f.vertices) - static_cast<long>(edges) + static_cast<long>(f.triangles);
  return f;
}

}  // namespace strata::filters
