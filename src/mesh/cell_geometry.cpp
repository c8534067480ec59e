#include "mesh/cell_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace strata::mesh {
namespace {

// Volume enclosed by outward faces, each fanned into triangles around its own centroid,
// measured from the cell centroid (divergence theorem; exact for bilinear faces).
double volume_from_faces(const ShapeInfo& info, std::span<const Vec3d> p) {
  const Vec3d origin = cell_centroid(info.shape, p);
  double six_volume = 0;
  for (int f = 0; f < info.face_count; ++f) {
    const FaceTable& face = info.faces[f];
    if (face.count == 3) {
      const Vec3d& a = p[face.vertices[0]];
      const Vec3d& b = p[face.vertices[1]];
      const Vec3d& c = p[face.vertices[2]];
      six_volume += dot(a - origin, cross(b - a, c - a));
      continue;
    }
    Vec3d center{};
    for (int k = 0; k < face.count; ++k) center += p[face.vertices[k]];
    center /= static_cast<double>(face.count);
    for (int k = 0; k < face.count; ++k) {
      const Vec3d& a = p[face.vertices[k]];
      const Vec3d& b = p[face.vertices[(k + 1) % face.count]];
      six_volume += dot(center - origin, cross(a - center, b - center));
    }
  }
  return six_volume / 6.0;
}

double polygon_area(std::span<const Vec3d> p) {
  if (p.size() == 3) return 0.5 * length(cross(p[1] - p[0], p[2] - p[0]));
  Vec3d center{};
  for (const auto& q : p) center += q;
  center /= static_cast<double>(p.size());
  double area = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    area += 0.5 * length(cross(p[k] - center, p[(k + 1) % p.size()] - center));
  return area;
}

}  // namespace

double cell_measure(CellShape shape, std::span<const Vec3d> points) {
  switch (shape) {
    case CellShape::Vertex: return 0;
    case CellShape::Line: return length(points[1] - points[0]);
    case CellShape::Triangle:
    case CellShape::Quad: return polygon_area(points.first(vertex_count(shape)));
    case CellShape::Tetra: return tet_volume(points[0], points[1], points[2], points[3]);
    default: return volume_from_faces(shape_info(shape), points);
  }
}

Vec3d cell_centroid(CellShape shape, std::span<const Vec3d> points) {
  const int n = vertex_count(shape);
  Vec3d sum{};
  for (int k = 0; k < n; ++k) sum += points[k];
  return sum / static_cast<double>(n);
}

void interpolation_weights(CellShape shape, const Vec3d& pc, std::span<double> w) {
  const double r = pc.x, s = pc.y, t = pc.z;
  switch (shape) {
    case CellShape::Vertex: w[0] = 1; return;
    case CellShape::Line: w[0] = 1 - r; w[1] = r; return;
    case CellShape::Triangle: w[0] = 1 - r - s; w[1] = r; w[2] = s; return;
    case CellShape::Quad:
      w[0] = (1 - r) * (1 - s); w[1] = r * (1 - s); w[2] = r * s; w[3] = (1 - r) * s;
      return;
    case CellShape::Tetra: w[0] = 1 - r - s - t; w[1] = r; w[2] = s; w[3] = t; return;
    case CellShape::Hexahedron:
      w[0] = (1 - r) * (1 - s) * (1 - t); w[1] = r * (1 - s) * (1 - t);
      w[2] = r * s * (1 - t);             w[3] = (1 - r) * s * (1 - t);
      w[4] = (1 - r) * (1 - s) * t;       w[5] = r * (1 - s) * t;
      w[6] = r * s * t;                   w[7] = (1 - r) * s * t;
      return;
    case CellShape::Wedge:
      w[0] = (1 - r - s) * (1 - t); w[1] = r * (1 - t); w[2] = s * (1 - t);
      w[3] = (1 - r - s) * t;       w[4] = r * t;       w[5] = s * t;
      return;
    case CellShape::Pyramid:
      w[0] = (1 - r) * (1 - s) * (1 - t); w[1] = r * (1 - s) * (1 - t);
      w[2] = r * s * (1 - t);             w[3] = (1 - r) * s * (1 - t);
      w[4] = t;
      return;
    case CellShape::Octahedron: {
      // Linear on each tetrahedron (i, i+1, 4, 5): see cell_shape.hpp.
      const double rest = 1 - std::abs(r) - std::abs(s);
      w[0] = std::max(r, 0.0); w[1] = std::max(s, 0.0); w[2] = std::max(-r, 0.0); w[3] = std::max(-s, 0.0);
      w[4] = 0.5 * (rest - t); w[5] = 0.5 * (rest + t);
      return;
    }
  }
}

Vec3d parametric_to_world(CellShape shape, std::span<const Vec3d> points, const Vec3d& pcoords) {
  double w[kMaxCellVertices];
  interpolation_weights(shape, pcoords, w);
  Vec3d out{};
  for (int k = 0; k < vertex_count(shape); ++k) out += points[k] * w[k];
  return out;
}

Vec3d parametric_center(CellShape shape) {
  switch (shape) {
    case CellShape::Vertex: return {0, 0, 0};
    case CellShape::Line: return {0.5, 0, 0};
    case CellShape::Triangle: return {1.0 / 3, 1.0 / 3, 0};
    case CellShape::Quad: return {0.5, 0.5, 0};
    case CellShape::Tetra: return {0.25, 0.25, 0.25};
    case CellShape::Hexahedron: return {0.5, 0.5, 0.5};
    case CellShape::Wedge: return {1.0 / 3, 1.0 / 3, 0.5};
    case CellShape::Pyramid: return {0.5, 0.5, 0.2};
    case CellShape::Octahedron: return {0, 0, 0};
  }
  return {};
}

}  // namespace strata::mesh
