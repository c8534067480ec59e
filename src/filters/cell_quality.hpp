// Quality metrics of one cell from its vertex coordinates (the quality filter's worklet).
//
//  - volume: signed volume of a 3D cell (cell_measure: negative when inverted), area of a
//    2D cell, length of a line.
//  - aspect_ratio: longest edge / shortest edge (Verdict's and VTK's "edge ratio"); 1 for
//    a regular tetrahedron, a cube, an equilateral triangle, a square.
//  - scaled_jacobian: the smallest normalized Jacobian determinant over the cell's
//    corners: det(e1/|e1|, e2/|e2|, e3/|e3|) of the three edges leaving a corner, scaled so
//    that the ideal cell gives 1 (tetrahedron x sqrt 2, prism x 2/sqrt 3, pyramid x sqrt 2
//    over its base corners and clamped at 1, hexahedron x 1 with the centre's principal
//    axes as a ninth "corner", all as in Verdict). Zero for a flat cell, negative for an
//    inverted one. Octahedra (not in Verdict): the normalized determinant of the
//    parametric map on each of their four tetrahedra. Triangles: Verdict's (never
//    negative, a triangle alone has no inside); quadrilaterals: corners measured against
//    the normal at the centre, so a folded quadrilateral is negative.
//  - min_dihedral_angle (degrees): the smallest angle between two faces of a 3D cell that
//    share an edge (about 70.53 for a regular tetrahedron, 90 for a cube); for a 2D cell
//    the smallest corner angle.
// Metrics that do not apply (a vertex's aspect ratio, say) are NaN.
#pragma once

#include <span>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::filters {

struct CellQuality {
  double volume = 0;
  double aspect_ratio = 0;
  double scaled_jacobian = 0;
  double min_dihedral_angle = 0;
};

CellQuality cell_quality(mesh::CellShape shape, std::span<const Vec3d> points);

double aspect_ratio(mesh::CellShape shape, std::span<const Vec3d> points);
double scaled_jacobian(mesh::CellShape shape, std::span<const Vec3d> points);
double min_dihedral_angle(mesh::CellShape shape, std::span<const Vec3d> points);

}  // namespace strata::filters
