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
#include "mesh/mesh.hpp"

namespace strata::io {

mesh::Mesh read_legacy_vtk(const std::string& path);
mesh::Mesh read_legacy_vtk_buffer(std::shared_ptr<const FileBuffer> buffer);

}  // namespace strata::io
