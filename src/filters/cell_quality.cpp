#include "filters/cell_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mesh/cell_geometry.hpp"

namespace strata::filters {
namespace {

using mesh::CellShape;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegrees = 180 / std::numbers::pi;

// The corners of a shape whose vertex has three edges: the vertex and its three
// neighbours, ordered to be right-handed in a positively oriented cell.
struct Corners {
  int count = 0;
  std::array<std::array<std::uint8_t, 4>, 8> v{};
};

Corners make_corners(CellShape shape) {
  const mesh::ShapeInfo& info = mesh::shape_info(shape);
  const auto& ref = info.parametric;
  const std::span<const Vec3d> ref_points(ref.data(), static_cast<std::size_t>(info.vertex_count));
  const bool ref_positive = mesh::cell_measure(shape, ref_points) > 0;
  Corners out;
  for (int v = 0; v < info.vertex_count; ++v) {
    std::array<std::uint8_t, 4> c{static_cast<std::uint8_t>(v)};
    int degree = 0;
    for (int e = 0; e < info.edge_count; ++e) {
      const auto& edge = info.edges[e];
      if (edge[0] != v && edge[1] != v) continue;
      if (++degree <= 3) c[degree] = edge[0] == v ? edge[1] : edge[0];
    }
    if (degree != 3) continue;  // a pyramid's apex
    const double det = dot(ref[c[1]] - ref[v], cross(ref[c[2]] - ref[v], ref[c[3]] - ref[v]));
    if ((det > 0) != ref_positive) std::swap(c[2], c[3]);
    out.v[out.count++] = c;
  }
  return out;
}

const Corners& corners(CellShape shape) {
  static const Corners tet = make_corners(CellShape::Tetra), hex = make_corners(CellShape::Hexahedron),
                       wedge = make_corners(CellShape::Wedge), pyramid = make_corners(CellShape::Pyramid);
  switch (shape) {
    case CellShape::Tetra:
      return tet;
    case CellShape::Hexahedron:
      return hex;
    case CellShape::Wedge:
      return wedge;
    default:
      return pyramid;
  }
}

double normalized_det(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const double scale = length(a) * length(b) * length(c);
  return scale > 0 ? dot(a, cross(b, c)) / scale : 0;
}

double min_corner_jacobian(CellShape shape, std::span<const Vec3d> p) {
  const Corners& table = corners(shape);
  double m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < table.count; ++k) {
    const auto& c = table.v[k];
    m = std::min(m, normalized_det(p[c[1]] - p[c[0]], p[c[2]] - p[c[0]], p[c[3]] - p[c[0]]));
  }
  return m;
}

// The trilinear map's Jacobian at the hexahedron's centre (Verdict's principal axes).
double hex_centre_jacobian(std::span<const Vec3d> p) {
  const Vec3d x = (p[1] + p[2] + p[5] + p[6]) - (p[0] + p[3] + p[4] + p[7]);
  const Vec3d y = (p[2] + p[3] + p[6] + p[7]) - (p[0] + p[1] + p[4] + p[5]);
  const Vec3d z = (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3]);
  return normalized_det(x, y, z);
}

// The octahedron's parametric map is linear on each tetrahedron (i, i+1, 4, 5); its
// Jacobian there is dX dP^-1, with columns dX/dr, dX/ds, dX/dt.
double octahedron_jacobian(std::span<const Vec3d> p) {
  const auto& ref = mesh::shape_info(CellShape::Octahedron).parametric;
  double m = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh::octahedron_tetrahedra) {
    const Vec3d dp[3] = {ref[t[0]] - ref[t[2]], ref[t[1]] - ref[t[2]], ref[t[3]] - ref[t[2]]};
    const Vec3d dx[3] = {p[t[0]] - p[t[2]], p[t[1]] - p[t[2]], p[t[3]] - p[t[2]]};
    // Rows of dP^-1 are the dual basis: cross products over the determinant.
    const double det = dot(dp[0], cross(dp[1], dp[2]));
    const Vec3d inv[3] = {cross(dp[1], dp[2]) / det, cross(dp[2], dp[0]) / det, cross(dp[0], dp[1]) / det};
    Vec3d column[3];  // column j of J: sum over k of dx[k] * inv[k][j]
    for (int j = 0; j < 3; ++j) column[j] = dx[0] * inv[0][j] + dx[1] * inv[1][j] + dx[2] * inv[2][j];
    m = std::min(m, normalized_det(column[0], column[1], column[2]));
  }
  return m;
}

double triangle_jacobian(std::span<const Vec3d> p) {
  const double l0 = length(p[1] - p[0]), l1 = length(p[2] - p[0]), l2 = length(p[2] - p[1]);
  const double largest = std::max({l0 * l1, l1 * l2, l2 * l0});
  if (!(largest > 0)) return 0;
  return 2 / std::sqrt(3.0) * length(cross(p[1] - p[0], p[2] - p[0])) / largest;
}

double quad_jacobian(std::span<const Vec3d> p) {
  const Vec3d normal = normalize(cross((p[1] + p[2]) - (p[0] + p[3]), (p[2] + p[3]) - (p[0] + p[1])));
  double m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec3d a = p[(k + 1) % 4] - p[k], b = p[(k + 3) % 4] - p[k];
    const double scale = length(a) * length(b);
    m = std::min(m, scale > 0 ? dot(cross(a, b), normal) / scale : 0);
  }
  return m;
}

// Newell normal of face f of a cell, unit length (zero for a degenerate face).
Vec3d face_normal(const mesh::FaceTable& face, std::span<const Vec3d> p) {
  Vec3d n{};
  for (int k = 0; k < face.count; ++k) n += cross(p[face.vertices[k]], p[face.vertices[(k + 1) % face.count]]);
  return normalize(n);
}

bool face_has(const mesh::FaceTable& face, int v) {
  return std::find(face.vertices.begin(), face.vertices.begin() + face.count, v) != face.vertices.begin() + face.count;
}

double min_face_angle(CellShape shape, std::span<const Vec3d> p) {
  const mesh::ShapeInfo& info = mesh::shape_info(shape);
  std::array<Vec3d, mesh::kMaxCellFaces> normal;
  for (int f = 0; f < info.face_count; ++f) normal[f] = face_normal(info.faces[f], p);
  double m = std::numeric_limits<double>::infinity();
  for (int e = 0; e < info.edge_count; ++e) {
    int faces[2], n = 0;  // the two faces around the edge
    for (int f = 0; f < info.face_count && n < 2; ++f)
      if (face_has(info.faces[f], info.edges[e][0]) && face_has(info.faces[f], info.edges[e][1])) faces[n++] = f;
    if (n < 2) continue;
    const double c = std::clamp(-dot(normal[faces[0]], normal[faces[1]]), -1.0, 1.0);
    m = std::min(m, std::acos(c) * kDegrees);
  }
  return m;
}

double min_corner_angle(std::span<const Vec3d> p) {
  double m = std::numeric_limits<double>::infinity();
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3d a = p[(k + 1) % n] - p[k], b = p[(k + n - 1) % n] - p[k];
    m = std::min(m, std::atan2(length(cross(a, b)), dot(a, b)) * kDegrees);
  }
  return m;
}

}  // namespace

double aspect_ratio(CellShape shape, std::span<const Vec3d> p) {
  const mesh::ShapeInfo& info = mesh::shape_info(shape);
  if (info.edge_count == 0) return kNaN;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int e = 0; e < info.edge_count; ++e) {
    const double l = length(p[info.edges[e][1]] - p[info.edges[e][0]]);
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

double scaled_jacobian(CellShape shape, std::span<const Vec3d> p) {
  switch (shape) {
    case CellShape::Tetra:
      return std::sqrt(2.0) * min_corner_jacobian(shape, p);
    case CellShape::Hexahedron:
      return std::min(min_corner_jacobian(shape, p), hex_centre_jacobian(p));
    case CellShape::Wedge:
      return 2 / std::sqrt(3.0) * min_corner_jacobian(shape, p);
    case CellShape::Pyramid:
      return std::min(1.0, std::sqrt(2.0) * min_corner_jacobian(shape, p));
    case CellShape::Octahedron:
      return octahedron_jacobian(p);
    case CellShape::Triangle:
      return triangle_jacobian(p);
    case CellShape::Quad:
      return quad_jacobian(p);
    default:
      return kNaN;
  }
}

double min_dihedral_angle(CellShape shape, std::span<const Vec3d> p) {
  switch (mesh::shape_info(shape).dimension) {
    case 3:
      return min_face_angle(shape, p);
    case 2:
      return min_corner_angle(p.first(static_cast<std::size_t>(mesh::vertex_count(shape))));
    default:
      return kNaN;
  }
}

CellQuality cell_quality(CellShape shape, std::span<const Vec3d> points) {
  const int dimension = mesh::shape_info(shape).dimension;
  return {dimension > 0 ? mesh::cell_measure(shape, points) : kNaN, aspect_ratio(shape, points),
          scaled_jacobian(shape, points), min_dihedral_angle(shape, points)};
}

}  // namespace strata::filters
