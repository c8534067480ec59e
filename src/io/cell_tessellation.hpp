// Cells a reader found that strata cannot hold as they are (VTK's quadratic cells, prisms
// of 5 and 6 sides, polyhedra) made into linear ones, with their fields.
//
// The split of each cell is mesh/nonlinear_cells.hpp's. This file applies it to a whole
// piece: added points are appended after the file's points, merged across cells by the
// nodes they are made from (a face centre shared by two hexahedra is one point, so the
// face stays inside), and every point field, like the coordinates, gets at each added
// point the weighted sum of the cell's nodes (integers rounded). Each sub-cell carries its
// parent's cell field values. Linear cells pass through unchanged, in their place.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/cell_arrays.hpp"
#include "mesh/field.hpp"

namespace strata::io {

/// Polyhedra's faces in VTK's stream layout (per cell: the face count, then each face's
/// vertex count and point ids). Cell i's faces are stream[begin[i] .. begin[i + 1]), empty
/// for a cell that is no polyhedron; `begin` is empty when the piece has no polyhedra.
struct PolyhedronFaces {
  std::vector<std::int64_t> begin;
  std::vector<std::int64_t> stream;
};

struct Tessellation {
  mesh::UnstructuredMesh cells;
  std::vector<mesh::Field> fields;  ///< the point and cell fields, one tuple per output point or cell
  std::uint64_t split_cells = 0;    ///< the input's nonlinear and polyhedral cells
  std::uint64_t linear_cells = 0;   ///< the cells they became
};

/// True when one of the VTK type codes is a type that tessellate_cells splits.
bool has_nonlinear_cells(std::span<const std::uint8_t> vtk_types);

/// The linear mesh of `cells`, whose shapes are VTK type codes (linear or not), at
/// subdivision `level`; `fields` are the piece's point and cell fields (global ones pass
/// through). Checks every cell first: a known type, the type's node count, point ids in
/// range, polyhedra that close; throws strata::Error "`context`: cell N (type): ...".
Tessellation tessellate_cells(DataArray points, CellArrays&& cells, const PolyhedronFaces& faces,
                              std::vector<mesh::Field> fields, int level, std::string_view context);

/// "N nonlinear or polyhedral cells tessellated into M linear cells (subdivision level L)",
/// prefixed with `file`.
std::string tessellation_warning(std::string_view file, std::uint64_t split, std::uint64_t produced, int level);

}  // namespace strata::io
