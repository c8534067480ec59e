// Reading VTK XML UnstructuredGrid files (.vtu).
//
// Every variant VTK writes is read: ascii, inline base64 and appended (raw or base64) data,
// zlib-compressed or not, UInt32 or UInt64 headers, either byte order, any numeric element
// type, point, cell and field data, and several pieces (merged into one mesh). Appended raw
// arrays are views into the file buffer where their alignment allows (zero copy).
// Malformed input throws strata::Error naming the file and where in it.
#pragma once

#include <memory>
#include <string>

#include "io/file_buffer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

/// Reads the .vtu file at `path`.
mesh::Mesh read_vtu(const std::string& path);

/// Reads a .vtu held in memory; buffer->name() names it in messages. The mesh's arrays may
/// view the buffer and keep it alive.
mesh::Mesh read_vtu_buffer(std::shared_ptr<const FileBuffer> buffer);

}  // namespace strata::io
