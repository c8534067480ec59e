// Writing any mesh as a VTK XML UnstructuredGrid file (.vtu).
//
// Uniform and shell grids are written with explicit points and cells; octahedra, which VTK
// lacks, become four tetrahedra each with their cell values repeated. Point and cell
// fields are written as PointData and CellData, global fields as FieldData.
#pragma once

#include <string>

#include "mesh/mesh.hpp"

namespace strata::io {

struct VtuWriteOptions {
  /// Ascii: numbers as text; Binary: base64 inside each <DataArray>; Appended: raw bytes
  /// after the XML (the fastest to read, and zero copy when strata reads it back).
  enum class Encoding { Ascii, Binary, Appended } encoding = Encoding::Appended;
  /// zlib-compress binary and appended arrays in VTK's 32 KiB blocks (ignored for Ascii).
  bool compress = false;
  /// UInt64 sizes in binary headers (header_type="UInt64"); UInt32 limits arrays to 4 GiB.
  bool header64 = true;
};

void write_vtu(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options = {});

/// The file write_vtu would write, as a string.
std::string vtu_to_string(const mesh::Mesh& mesh, const VtuWriteOptions& options = {});

}  // namespace strata::io
