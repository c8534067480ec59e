// Reader for legacy VTK files (.vtk), ASCII or BINARY, holding an UNSTRUCTURED_GRID, a
// STRUCTURED_POINTS image (a UniformGrid; flat or mirrored ones a StructuredGrid), a
// STRUCTURED_GRID or RECTILINEAR_GRID (a StructuredGrid) or POLYDATA (vertices, lines,
// polygons and strips split as read_vtp splits them; split cells repeat their cell data).
//
// Reads POINTS (any numeric type; float and double are kept, others become Float64),
// CELLS in the classic layout and in VTK 5.1's OFFSETS/CONNECTIVITY layout, CELL_TYPES,
// and the POINT_DATA / CELL_DATA attributes (SCALARS, COLOR_SCALARS, VECTORS, NORMALS,
// TEXTURE_COORDINATES, TENSORS, TENSORS6, GLOBAL_IDS, PEDIGREE_IDS, FIELD), each array in
// the element type the file gives it. The dataset's own FIELD data become global fields.
// METADATA blocks, lookup tables and string arrays are read past. Bad input throws one
// strata::Error naming the file and the line (ASCII) or byte offset (BINARY).
#pragma once

#include <memory>
#include <string>

#include "io/file_buffer.hpp"
#include "io/read_options.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

/// Quadratic cells (VTK types 21-32, 34) and 5- and 6-sided prisms are tessellated at
/// options.subdivision (io/cell_tessellation.hpp); legacy polyhedra are not read.
mesh::Mesh read_legacy_vtk(const std::string& path, const ReadOptions& options = {});
mesh::Mesh read_legacy_vtk_buffer(std::shared_ptr<const FileBuffer> buffer, const ReadOptions& options = {});

}  // namespace strata::io
