// Reading and writing meshes by file name: the format follows the extension.
//   read:  .vtu (VTK XML), .pvtu (its pieces merged), .vtk (legacy VTK), .msh (Gmsh 4.1)
//   write: .vtu (any mesh), .pvtu (one piece), .vtp (surfaces, lines and points)
#pragma once

#include <string>

#include "io/vtu_writer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

mesh::Mesh read_mesh(const std::string& path);
void write_mesh(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options = {});

}  // namespace strata::io
