// Nonlinear and polyhedral cells: VTK's quadratic cells (types 21-34), Lagrange cells
// (68-73, mesh/lagrange_cells.hpp), the pentagonal and hexagonal prisms (15, 16) and
// general polyhedra (42), split into the linear cells strata holds.
//
// strata's cells have at most 8 vertices and every filter's inner loop relies on it, so a
// cell with more nodes is tessellated once, when a file is read, the way ParaView's
// nonlinear subdivision does it (level 1, its default):
//   level 1: a quadratic cell becomes the linear cells between its nodes, at half the
//            parametric size: TETRA10 -> 8 tets (the inner octahedron cut along its shortest
//            diagonal, as vtkQuadraticTetra does), HEX20/HEX27 -> 8 hexes, WEDGE15/18 -> 8
//            wedges, PYRAMID13 -> 6 pyramids + 4 tets, TRI6 -> 4 triangles, QUAD8/9 -> 4 quads,
//            EDGE3 -> 2 lines, HEX24 (33) -> 8 hexes. Lattice points that are no node (the face
//            centres of a HEX20, its centre, a QUAD8's centre) are added, placed with the
//            cell's serendipity shape functions. A Lagrange cell of order n becomes the
//            linear cells of its lattice, on its own nodes (n^3 hexahedra, ...).
//   level L > 1: each linear cell of level 1 halved again L - 1 times in the parent's
//            parametric space (as a quadratic cell with straight edges splits at level 1:
//            a tet into 8, a hexahedron into 8, a pyramid into 6 pyramids and 4 tets, ...),
//            each point the tessellation adds placed by the parent's own shape functions
//            (mesh/cell_interpolation.hpp): a quadratic tet at level 2 is 64 tets, at level
//            L 8^L. The quadratic pyramid has no shape functions here and stays at level 1.
//   level 0: the corner cell (the linear cell of the first nodes), as VTK's level 0.
// Prisms and polyhedra are split exactly at every level: a prism into wedges fanned from
// the centres of its two polygons; a polyhedron into pyramids (quad faces) and tetrahedra
// (triangles, and faces of more than four vertices fanned from their centre) with apex at
// the mean of its vertices.
//
// This is the mesh layer because it is a cell table like cell_shape.hpp: it knows nodes,
// weights and sub-cells, nothing of arrays or files. Every added point is a weighted sum of
// the cell's nodes, so a reader places it and interpolates any point field with the same
// weights (io/cell_tessellation.hpp). An added point's weights depend only on the nodes
// they name (a face centre only on that face's nodes; above level 1, a point on a face is
// weighted by that face's nodes alone, since the shape functions of the others vanish
// there), so two cells that share a face add the same point there: the reader merges added
// points by the nodes they are made from and their weights (rounded to 2^-40, the same
// in either cell), and the tessellation stays conforming.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"
#include "mesh/lagrange_cells.hpp"

namespace strata::mesh {

inline constexpr std::uint8_t kVtkPolyhedron = 42;
/// The highest subdivision level (ParaView's): a quadratic tet is 8^4 = 4096 tets there.
inline constexpr int kMaxSubdivision = 4;

struct NonlinearType {
  std::uint8_t vtk_type;
  std::string_view name;   ///< VTK's name without "vtk": "quadratic tetra", "polyhedron"
  int nodes;               ///< node count; 0 for the polyhedron (any), -1 for Lagrange cells (by order)
  CellShape corner_shape;  ///< the linear cell of its first nodes (level 0); Wedge for prisms
};

/// The type entry of VTK cell type `vtk_type`, or null when it is no type tessellated here.
const NonlinearType* nonlinear_type(std::uint8_t vtk_type);

/// One cell's tessellation. Added point k is the sum of weights[w] * node[nodes[w]] for w in
/// [added_begin[k], added_begin[k + 1]) (local node indices). Sub-cell c has shape
/// shapes[c] and the vertices refs[ref_begin[c] .. ref_begin[c + 1]): a ref below the cell's
/// node count is a node, ref = node_count + k is added point k.
struct CellSplit {
  std::vector<std::int32_t> added_begin{0};
  std::vector<std::int32_t> nodes;
  std::vector<double> weights;
  std::vector<CellShape> shapes;
  std::vector<std::int32_t> ref_begin{0};
  std::vector<std::int32_t> refs;
  /// Per added point when filled: 1 when it lies on the cell's boundary, where a neighbour
  /// may add it too; 0 inside the cell. Empty: any added point may be shared.
  std::vector<std::uint8_t> shared;

  std::size_t added_count() const { return added_begin.size() - 1; }
  std::size_t cell_count() const { return shapes.size(); }
  void clear();
};

/// The split of one cell of `type` at subdivision `level` (0 to kMaxSubdivision; higher
/// levels give kMaxSubdivision). `nodes` are its node coordinates in VTK's order (they
/// choose the tetra's diagonal and orient polyhedra); `faces` is a polyhedron's faces in
/// VTK's stream layout (face count, then each face's vertex count and vertices) with local
/// node indices, empty otherwise; `degrees` a Lagrange cell's (lagrange_degrees), ignored
/// for other types. The faces must have passed polyhedron_problem. Returns a table kept
/// for the type for the program's life (built once, thread-safe), or `scratch` filled for
/// this cell (polyhedra).
const CellSplit& cell_split(const NonlinearType& type, int level, std::span<const Vec3d> nodes,
                            std::span<const std::int32_t> faces, const LagrangeDegrees& degrees, CellSplit& scratch);

/// cell_split, copied into `out`.
void split_cell(const NonlinearType& type, int level, std::span<const Vec3d> nodes, std::span<const std::int32_t> faces,
                CellSplit& out, const LagrangeDegrees& degrees = {});

/// The parametric coordinates of a quadratic type's nodes (types 21-34), in VTK's order
/// (vtkCell::GetParametricCoords); empty for other types.
std::vector<Vec3d> nonlinear_parametric_nodes(std::uint8_t vtk_type);

/// What makes a polyhedron's faces (local indices as for split_cell into `point_ids`, the
/// cell's points, which the message names) unusable: a stream that does not add up, a face of fewer than 3 vertices, an
/// index out of range, or an edge that does not belong to exactly two faces (an open or non-manifold cell). Empty when
/// they close.
std::string polyhedron_problem(std::span<const std::int32_t> faces, std::span<const std::int64_t> point_ids);

}  // namespace strata::mesh
