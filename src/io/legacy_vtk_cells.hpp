// The cells of a legacy VTK UNSTRUCTURED_GRID: CELLS in the classic layout (a count and the
// ids of each cell) or in VTK 5.1's (OFFSETS and CONNECTIVITY arrays), then CELL_TYPES.
#pragma once

#include <cstdint>

#include "io/cell_arrays.hpp"
#include "io/hybrid_input.hpp"

namespace strata::io::legacy {

/// Reads CELLS (the keyword already consumed); every id must be below `point_count`.
/// Leaves `cells.shapes` empty, for read_cell_types to fill.
void read_cells(HybridInput& in, std::uint64_t point_count, CellArrays& cells);

/// Reads CELL_TYPES (the keyword already consumed) for the cells read before. Pixels and
/// voxels become quads and hexahedra (their vertices reordered); a type strata has no shape
/// for, or one whose vertex count does not match its cell's, is an error.
void read_cell_types(HybridInput& in, CellArrays& cells);

}  // namespace strata::io::legacy
