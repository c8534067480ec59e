// Any mesh as the explicit arrays VTK files store: points, connectivity, end offsets and
// cell type codes.
//
// An UnstructuredMesh without octahedra is passed through (its own arrays, views where
// possible); uniform and shell grids are materialized through visit_cells. VTK has no
// octahedron, so each becomes its four tetrahedra (octahedron_tetrahedra) and its cell
// values are repeated for each of them: source_cells maps VTK cells back to mesh cells.
// The arrays may view the mesh's memory: use them while the mesh lives.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/data_array.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

struct VtkCells {
  DataArray points;                       ///< Float32 or Float64 triples
  DataArray connectivity;                 ///< Int32 or Int64 point ids
  DataArray offsets;                      ///< VTK's: where each cell ends (cell count entries), connectivity's type
  DataArray types;                        ///< UInt8 VTK cell type codes
  std::vector<std::size_t> source_cells;  ///< VTK cell -> mesh cell; empty when they are the same

  std::size_t cell_count() const { return types.size(); }
};

VtkCells export_cells(const mesh::Mesh& mesh);

/// The element type export_cells gives the points, without exporting anything.
DType exported_points_dtype(const mesh::Mesh& mesh);

/// A cell field's values in VTK cell order: `data` itself when source_cells is empty.
DataArray in_vtk_cell_order(const DataArray& data, std::span<const std::size_t> source_cells);

}  // namespace strata::io
