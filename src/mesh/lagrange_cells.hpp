// VTK's Lagrange cells (types 68-73): curves, triangles, quadrilaterals, tetrahedra,
// hexahedra and wedges of any order, their nodes on the regular lattice of the cell.
//
// A cell of degrees (p, q, r) has a node at every lattice point (i, j, k), 0 <= i <= p, ...
// (simplices: i + j + k <= n), at parametric coordinates (i / p, j / q, k / r). VTK lists
// them (vtkHigherOrder*::PointIndexFromIJK, checked against VTK 9.1's GetParametricCoords):
//   vertices, as the linear cell's;
//   edges, each from its first vertex to its second: the linear cell's edges, except that a
//     quadrilateral's or hexahedron's run along +i or +j (edge 2 from vertex 3 to 2, edge 3
//     from 0 to 3), a hexahedron's vertical edges come as (0,4), (1,5), (2,6), (3,7), and a
//     wedge's as its two triangles' (0-1, 1-2, 2-0) then the vertical ones;
//   faces, each's interior points: a quadrilateral face in rows, i (or its first free axis)
//     fastest; a hexahedron's as -i, +i, -j, +j, -k, +k; a tetrahedron's faces (0,1,3),
//     (2,3,1), (0,3,2), (0,2,1), each's points ordered as a triangle of order n - 3 on those
//     vertices; a wedge's two triangles (rows of its interior, i fastest), then its quads
//     j = 0 (i up), i + j = n (from vertex 1 to 2), i = 0 (from vertex 2 to 0), rows in k;
//   the interior: a quadrilateral's or hexahedron's in rows, i fastest; a triangle's or
//     tetrahedron's recursively as a cell of order n - 3 (n - 4) on the inner lattice;
//     a wedge's triangle rows, layer after layer.
// The order comes from the point count, or from the cell's HigherOrderDegrees (VTK's cell
// array of that name, for quadrilaterals, hexahedra and wedges of different orders along
// their axes). VTK 9.1 has no Lagrange pyramid (type 74 names one, no class draws it), and
// the 7-point triangle, 15-point tetrahedron and 21-point wedge (order 2 with bubble nodes)
// are not read.
//
// Every Lagrange cell is split at level 1 into the linear cells of its lattice (an order-n
// hexahedron into n^3 hexahedra, a triangle into n^2 triangles, a tetrahedron into n^3
// tetrahedra: each lattice cube's corner tet, its octahedron cut along one diagonal into 4,
// and an upside-down tet, as vtkHigherOrderTetra does), on its own nodes.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::mesh {

inline constexpr std::uint8_t kVtkLagrangeCurve = 68;
inline constexpr std::uint8_t kVtkLagrangeTriangle = 69;
inline constexpr std::uint8_t kVtkLagrangeQuadrilateral = 70;
inline constexpr std::uint8_t kVtkLagrangeTetra = 71;
inline constexpr std::uint8_t kVtkLagrangeHexahedron = 72;
inline constexpr std::uint8_t kVtkLagrangeWedge = 73;

/// A Lagrange cell's orders along its parametric axes r, s, t (0 for an axis it lacks;
/// a triangle's or tetrahedron's are all n, a wedge's (n, n, r)).
using LagrangeDegrees = std::array<int, 3>;
/// A node's lattice point (i, j, k).
using LatticePoint = std::array<int, 3>;

/// True for types 68-73.
bool is_lagrange(std::uint8_t vtk_type);

/// The node count of a Lagrange cell of `vtk_type` with `degrees`.
std::int64_t lagrange_node_count(std::uint8_t vtk_type, const LagrangeDegrees& degrees);

/// The degrees of a Lagrange cell of `vtk_type` with `nodes` nodes, from `given` (its three
/// HigherOrderDegrees values; null when the file has none) or from the count alone. Returns
/// what is wrong (a count no order gives, degrees below 1 or that do not give `nodes`), or
/// an empty string with `out` set.
std::string lagrange_degrees(std::uint8_t vtk_type, std::int64_t nodes, const double* given, LagrangeDegrees& out);

/// Each node's lattice point, in VTK's order.
std::vector<LatticePoint> lagrange_lattice(std::uint8_t vtk_type, const LagrangeDegrees& degrees);

/// The parametric coordinates of a lattice point.
Vec3d lagrange_parametric(const LagrangeDegrees& degrees, const LatticePoint& point);

/// The linear cells of the cell's lattice, as lists of lattice points (in VTK's vertex
/// order, not yet oriented).
std::vector<std::pair<CellShape, std::vector<LatticePoint>>> lagrange_sub_grid(std::uint8_t vtk_type,
                                                                              const LagrangeDegrees& degrees);

/// The number of linear cells of the cell's lattice (lagrange_sub_grid's size).
std::int64_t lagrange_sub_cell_count(std::uint8_t vtk_type, const LagrangeDegrees& degrees);

/// The value at parametric point `r` of the shape function of each node of `lattice` (the
/// cell's lagrange_lattice): products of 1D Lagrange polynomials on the lattice (barycentric
/// ones for the triangle and tetrahedron, and a wedge's triangle). `out` holds one value per
/// node.
void lagrange_shape_functions(std::uint8_t vtk_type, const LagrangeDegrees& degrees,
                              std::span<const LatticePoint> lattice, const Vec3d& r, std::span<double> out);

}  // namespace strata::mesh
