// Cell shapes and their tables: one traits entry per shape (gridlib's element abstraction).
//
// The numeric codes are VTK's cell type ids, so a solver that already uses VTK's codes hands
// its shape array over as it is. Vertex ordering, edges and faces follow VTK for every shape
// VTK has. Faces are listed so that, for a cell of positive volume, the right-hand rule gives
// the outward normal.
//
// The octahedron (not a VTK linear cell; code 100 here) has six vertices:
//   0, 1, 2, 3  the equator, counter-clockwise seen from vertex 5;
//   4           the apex below the equator; 5 the apex above it.
// Its parametric coordinates are (1,0,0), (0,1,0), (-1,0,0), (0,-1,0), (0,0,-1), (0,0,1)
// (the unit octahedron |r|+|s|+|t| <= 1), interpolation is linear on each of the four
// tetrahedra (i, i+1, 4, 5) around the 4-5 axis, and files for VTK get those four
// tetrahedra instead (see octahedron_tetrahedra).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/math.hpp"

namespace strata::mesh {

enum class CellShape : std::uint8_t {
  Vertex = 1,
  Line = 3,
  Triangle = 5,
  Quad = 9,
  Tetra = 10,
  Hexahedron = 12,
  Wedge = 13,
  Pyramid = 14,
  Octahedron = 100,
};

inline constexpr int kMaxCellVertices = 8;
inline constexpr int kMaxCellEdges = 12;
inline constexpr int kMaxCellFaces = 8;
inline constexpr int kShapeCount = 9;

/// A face of a cell: 3 or 4 local vertex indices (2 for the "faces" of 2D cells).
struct FaceTable {
  std::uint8_t count = 0;
  std::array<std::uint8_t, 4> vertices{};
};

struct ShapeInfo {
  CellShape shape;
  std::string_view name;  ///< as `strata info` prints it: "tetra", "wedge", ...
  int dimension;          ///< 0, 1, 2 or 3
  int vertex_count;
  int edge_count;
  int face_count;  ///< 2D faces of a 3D cell; 0 for lower dimensions
  std::array<std::array<std::uint8_t, 2>, kMaxCellEdges> edges;
  std::array<FaceTable, kMaxCellFaces> faces;
  std::array<Vec3d, kMaxCellVertices> parametric;  ///< parametric coordinates of the vertices
};

/// The traits of `shape` (which must be a valid shape).
const ShapeInfo& shape_info(CellShape shape);
/// True when `code` is one of the shapes above.
bool is_valid_shape(std::uint8_t code);
/// Shape from its name ("tetra", "hexahedron", ...).
std::optional<CellShape> shape_from_name(std::string_view name);
/// All shapes in a fixed order (for tables and loops).
const std::array<CellShape, kShapeCount>& all_shapes();

inline constexpr int vertex_count(CellShape shape) {
  switch (shape) {
    case CellShape::Vertex: return 1;
    case CellShape::Line: return 2;
    case CellShape::Triangle: return 3;
    case CellShape::Quad: return 4;
    case CellShape::Tetra: return 4;
    case CellShape::Hexahedron: return 8;
    case CellShape::Wedge: return 6;
    case CellShape::Pyramid: return 5;
    case CellShape::Octahedron: return 6;
  }
  return 0;
}

/// The four tetrahedra an octahedron is exported as (local vertex ids, positive orientation).
inline constexpr std::array<std::array<std::uint8_t, 4>, 4> octahedron_tetrahedra = {
    {{0, 1, 4, 5}, {1, 2, 4, 5}, {2, 3, 4, 5}, {3, 0, 4, 5}}};

}  // namespace strata::mesh
