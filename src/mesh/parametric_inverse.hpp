// Parametric inversion: the parametric coordinates of a world point in one 3D cell, and
// whether the point lies in the cell — the exact test a point locator runs after its
// acceleration structure has narrowed the candidates.
//
// Tetrahedra are inverted in closed form (barycentric coordinates). Hexahedra, wedges and
// pyramids are inverted by Newton's method on their trilinear maps (the shape functions of
// cell_geometry.hpp), started at the parametric centre; it converges quadratically for the
// convex, mildly distorted cells meshes are made of, and a point whose iteration does not
// settle within kNewtonIterations steps is reported as not inside. Octahedra are linear on
// their four tetrahedra (cell_shape.hpp), each inverted in closed form.
//
// "Inside" allows `tolerance` in parametric units beyond every face, so that a point on a
// face shared by two cells is inside both (the locator then keeps the first it tries).
#pragma once

#include <span>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::mesh {

inline constexpr int kNewtonIterations = 24;
inline constexpr double kDefaultParametricTolerance = 1e-9;

/// Parametric coordinates of `p` in the 3D cell (`shape`, `points`), written to `pcoords`
/// (also when outside, as far as the inversion got); returns true when `p` is inside within
/// `tolerance`. Cells of lower dimension are never inside.
bool parametric_inverse(CellShape shape, std::span<const Vec3d> points, const Vec3d& p, Vec3d& pcoords,
                        double tolerance = kDefaultParametricTolerance);

/// True when parametric coordinates `pc` lie in the shape's parametric domain, within `tolerance`.
bool parametric_inside(CellShape shape, const Vec3d& pc, double tolerance);

}  // namespace strata::mesh
