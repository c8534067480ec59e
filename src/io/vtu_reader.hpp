// Reading VTK XML UnstructuredGrid (.vtu) and PolyData (.vtp) files.
//
// Every variant VTK writes is read: ascii, inline base64 and appended (raw or base64) data,
// zlib-compressed or not, UInt32 or UInt64 headers, either byte order, any numeric element
// type, point, cell and field data, and several pieces (merged into one mesh). Appended raw
// arrays are views into the file buffer where their alignment allows (zero copy).
// Malformed input throws strata::Error naming the file and where in it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/file_buffer.hpp"
#include "io/read_options.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

class VtkXmlDocument;

/// Reads the .vtu file at `path`. Nonlinear cells, prisms of 5 and 6 sides and polyhedra
/// are tessellated at options.subdivision (io/cell_tessellation.hpp), with one warning.
mesh::Mesh read_vtu(const std::string& path, const ReadOptions& options = {});

/// Reads a .vtu held in memory; buffer->name() names it in messages. The mesh's arrays may
/// view the buffer and keep it alive.
mesh::Mesh read_vtu_buffer(std::shared_ptr<const FileBuffer> buffer, const ReadOptions& options = {});

/// Reads a VTK XML PolyData file (.vtp) with the same encodings. Vertices, lines, polygons
/// and strips become vertex, line, triangle and quad cells: poly-vertices, polylines,
/// polygons of more than four points and strips are split (a split cell's cell data is
/// repeated on each part).
mesh::Mesh read_vtp(const std::string& path);
mesh::Mesh read_vtp_buffer(std::shared_ptr<const FileBuffer> buffer);

/// The arrays of the dataset element's <FieldData>, as global fields (none when it has
/// none): for other VTK XML files that carry FieldData, such as a .pvtu.
std::vector<mesh::Field> read_field_data(const VtkXmlDocument& document);

}  // namespace strata::io
