// Writing a mesh of points, lines and surface cells as a VTK XML PolyData file (.vtp).
//
// Cells of dimension 0, 1 and 2 go into <Verts>, <Lines> and <Polys>; VTK numbers PolyData
// cells verts first, then lines, then polys, so cell fields are reordered to match. A mesh
// with 3D cells is an error (write it with write_vtu).
#pragma once

#include <string>

#include "io/vtu_writer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

void write_vtp(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options = {});

/// The file write_vtp would write, as a string.
std::string vtp_to_string(const mesh::Mesh& mesh, const VtuWriteOptions& options = {});

}  // namespace strata::io
