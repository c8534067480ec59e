// The dataset-specific parts of a legacy VTK file beside UNSTRUCTURED_GRID's cells:
// STRUCTURED_POINTS (DIMENSIONS, ORIGIN, SPACING or ASPECT_RATIO), STRUCTURED_GRID
// (DIMENSIONS, POINTS), RECTILINEAR_GRID (DIMENSIONS, X/Y/Z_COORDINATES) and POLYDATA
// (POINTS, VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS, in the classic and 5.1 layouts).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/data_array.hpp"
#include "core/math.hpp"
#include "io/cell_arrays.hpp"
#include "io/hybrid_input.hpp"

namespace strata::io::legacy {

enum class Dataset { UnstructuredGrid, StructuredPoints, StructuredGrid, RectilinearGrid, PolyData };

/// The dataset named by the DATASET line's second word; nullopt for another name.
std::optional<Dataset> find_dataset(std::string_view name);

/// DIMENSIONS nx ny nz (the keyword already consumed): each at least 1.
std::array<std::int64_t, 3> read_dimensions(HybridInput& in);

/// Three finite numbers (after ORIGIN, SPACING or ASPECT_RATIO); `what` names them.
Vec3d read_triple(HybridInput& in, std::string_view what);

/// X_COORDINATES n type (the keyword, `what`, already consumed): n numbers, Float32 or Float64.
DataArray read_coordinates(HybridInput& in, std::string_view what);

/// The PolyData section that `keyword` names (VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS).
std::optional<PolySection> find_poly_section(std::string_view keyword);

/// Splits the cells of each section read (indexed by PolySection; a section never read is
/// empty) into strata cells in VTK's order, verts to strips, which is the order of the
/// cell data; `origin` receives the PolyData cell of each strata cell. Returns the number
/// of PolyData cells.
std::size_t split_poly_cells(HybridInput& in, const std::array<CellArrays, 4>& sections, CellArrays& out,
                             std::vector<std::size_t>& origin);

}  // namespace strata::io::legacy
