#include "mesh/parametric_inverse.hpp"

#include <cmath>

#include "mesh/cell_geometry.hpp"

namespace strata::mesh {
namespace {

/// Solves [a b c] x = rhs by Cramer's rule; false when the matrix is singular.
bool solve3(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& rhs, Vec3d& x) {
  const double det = dot(a, cross(b, c));
  if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
  x = {dot(rhs, cross(b, c)) / det, dot(a, cross(rhs, c)) / det, dot(a, cross(b, rhs)) / det};
  return true;
}

/// Barycentric (r, s, t) of p in the tetrahedron (a, b, c, d): p = a + r(b-a) + s(c-a) + t(d-a).
bool tet_coordinates(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, const Vec3d& p, Vec3d& rst) {
  return solve3(b - a, c - a, d - a, p - a, rst);
}

/// d(weights)/d(r, s, t) of the trilinear shapes, one row per vertex.
void weight_derivatives(CellShape shape, const Vec3d& pc, std::span<Vec3d> dw) {
  const double r = pc.x, s = pc.y, t = pc.z;
  switch (shape) {
    case CellShape::Hexahedron:
      dw[0] = {-(1 - s) * (1 - t), -(1 - r) * (1 - t), -(1 - r) * (1 - s)};
      dw[1] = {(1 - s) * (1 - t), -r * (1 - t), -r * (1 - s)};
      dw[2] = {s * (1 - t), r * (1 - t), -r * s};
      dw[3] = {-s * (1 - t), (1 - r) * (1 - t), -(1 - r) * s};
      dw[4] = {-(1 - s) * t, -(1 - r) * t, (1 - r) * (1 - s)};
      dw[5] = {(1 - s) * t, -r * t, r * (1 - s)};
      dw[6] = {s * t, r * t, r * s};
      dw[7] = {-s * t, (1 - r) * t, (1 - r) * s};
      return;
    case CellShape::Wedge:
      dw[0] = {-(1 - t), -(1 - t), -(1 - r - s)};
      dw[1] = {1 - t, 0, -r};
      dw[2] = {0, 1 - t, -s};
      dw[3] = {-t, -t, 1 - r - s};
      dw[4] = {t, 0, r};
      dw[5] = {0, t, s};
      return;
    default:  // pyramid
      dw[0] = {-(1 - s) * (1 - t), -(1 - r) * (1 - t), -(1 - r) * (1 - s)};
      dw[1] = {(1 - s) * (1 - t), -r * (1 - t), -r * (1 - s)};
      dw[2] = {s * (1 - t), r * (1 - t), -r * s};
      dw[3] = {-s * (1 - t), (1 - r) * (1 - t), -(1 - r) * s};
      dw[4] = {0, 0, 1};
      return;
  }
}

/// Newton's method on x(pc) = p for the trilinear shapes.
bool newton_inverse(CellShape shape, std::span<const Vec3d> points, const Vec3d& p, Vec3d& pc) {
  const int n = vertex_count(shape);
  pc = parametric_center(shape);
  // Converged when the step is this small relative to the cell's size, in parametric units.
  constexpr double kStep = 1e-13;
  Vec3d dw[kMaxCellVertices];
  for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
    const Vec3d residual = p - parametric_to_world(shape, points, pc);
    weight_derivatives(shape, pc, dw);
    Vec3d jr{}, js{}, jt{};  // columns of the Jacobian
    for (int k = 0; k < n; ++k) {
      jr += points[k] * dw[k].x;
      js += points[k] * dw[k].y;
      jt += points[k] * dw[k].z;
    }
    Vec3d step;
    if (!solve3(jr, js, jt, residual, step)) return false;
    pc += step;
    if (!(std::abs(pc.x) < 1e3 && std::abs(pc.y) < 1e3 && std::abs(pc.z) < 1e3)) return false;  // diverging
    if (std::abs(step.x) + std::abs(step.y) + std::abs(step.z) < kStep) return true;
  }
  return false;
}

/// The octahedron's tetrahedron (i, i+1, 4, 5) holding p, with its parametric coordinates.
bool octahedron_inverse(std::span<const Vec3d> points, const Vec3d& p, Vec3d& pc, double tolerance) {
  const auto& info = shape_info(CellShape::Octahedron);
  bool any = false;
  for (const auto& tet : octahedron_tetrahedra) {
    Vec3d b;
    if (!tet_coordinates(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]], p, b)) continue;
    const Vec3d q = info.parametric[tet[0]] * (1 - b.x - b.y - b.z) + info.parametric[tet[1]] * b.x +
                    info.parametric[tet[2]] * b.y + info.parametric[tet[3]] * b.z;
    if (!any || parametric_inside(CellShape::Tetra, b, tolerance)) {
      pc = q;
      any = true;
    }
    if (parametric_inside(CellShape::Tetra, b, tolerance)) return true;
  }
  return false;
}

}  // namespace

bool parametric_inside(CellShape shape, const Vec3d& pc, double tol) {
  const double r = pc.x, s = pc.y, t = pc.z;
  const double lo = -tol, hi = 1 + tol;
  switch (shape) {
    case CellShape::Tetra:
      return r >= lo && s >= lo && t >= lo && r + s + t <= hi;
    case CellShape::Hexahedron:
    case CellShape::Pyramid:
      return r >= lo && r <= hi && s >= lo && s <= hi && t >= lo && t <= hi;
    case CellShape::Wedge:
      return r >= lo && s >= lo && r + s <= hi && t >= lo && t <= hi;
    case CellShape::Octahedron:
      return std::abs(r) + std::abs(s) + std::abs(t) <= hi;
    default:
      return false;
  }
}

bool parametric_inverse(CellShape shape, std::span<const Vec3d> points, const Vec3d& p, Vec3d& pc, double tol) {
  switch (shape) {
    case CellShape::Tetra:
      return tet_coordinates(points[0], points[1], points[2], points[3], p, pc) && parametric_inside(shape, pc, tol);
    case CellShape::Hexahedron:
    case CellShape::Wedge:
    case CellShape::Pyramid:
      return newton_inverse(shape, points, p, pc) && parametric_inside(shape, pc, tol);
    case CellShape::Octahedron:
      return octahedron_inverse(points, p, pc, tol);
    default:
      pc = {};
      return false;
  }
}

}  // namespace strata::mesh
