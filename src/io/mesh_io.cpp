#include "io/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "io/gmsh_reader.hpp"
#include "io/legacy_vtk_reader.hpp"
#include "io/pvtu.hpp"
#include "io/vtp_writer.hpp"
#include "io/vtu_reader.hpp"

namespace strata::io {
namespace {

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

mesh::Mesh read_mesh(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == ".vtu") return read_vtu(path);
  if (ext == ".pvtu") return read_pvtu(path);
  if (ext == ".vtp") return read_vtp(path);
  if (ext == ".vtk") return read_legacy_vtk(path);
  if (ext == ".msh") return read_gmsh(path);
  fail("{}: unknown mesh format '{}' (strata reads .vtu, .pvtu, .vtp, .vtk and .msh)", path, ext);
}

void write_mesh(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options) {
  const std::string ext = extension(path);
  if (ext == ".vtu") return write_vtu(mesh, path, options);
  if (ext == ".vtp") return write_vtp(mesh, path, options);
  if (ext == ".pvtu") {
    // One process, one piece; under MPI each rank calls write_pvtu_piece itself.
    write_pvtu_piece(mesh, path, 0, options);
    return write_pvtu_index(path, {pvtu_piece_path(path, 0)}, mesh);
  }
  fail("{}: unknown output format '{}' (strata writes .vtu, .pvtu and .vtp)", path, ext);
}

}  // namespace strata::io
