#include "io/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "io/exodus_reader.hpp"
#include "io/gmsh_reader.hpp"
#include "io/legacy_vtk_reader.hpp"
#include "io/pvtu.hpp"
#include "io/vtk_collection.hpp"
#include "io/vtk_structured_reader.hpp"
#include "io/vtp_writer.hpp"
#include "io/vtu_reader.hpp"

namespace strata::io {
namespace {

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_known_extension(const std::string& ext) {
  for (const char* known : {".vtu", ".pvtu", ".vtp", ".vtk", ".msh", ".vti", ".vts", ".vtr", ".pvti", ".pvts", ".pvtr", ".vtm", ".pvd"})
    if (ext == known) return true;
  return false;
}

// Exodus by extension, or by content for a name no reader claims.
bool is_exodus_file(const std::string& path, const std::string& ext) {
  return is_exodus_extension(ext) || (!is_known_extension(ext) && has_netcdf_signature(path));
}

}  // namespace

void report_warning(const ReadOptions& options, const std::string& message) {
  if (options.warn) return options.warn(message);
  fmt::print(stderr, "strata: warning: {}\n", message);
}

mesh::Mesh read_mesh(const std::string& path, const ReadOptions& options) {
  const std::string ext = extension(path);
  if (is_exodus_file(path, ext))
    return read_exodus(path, options);
  if (options.node_sets || options.side_sets)
    fail("{}: node sets and side sets are Exodus II's; a {} file has none", path, ext);
  if (ext == ".pvd") return read_pvd(path, options);
  if (options.step.value_or(0) != 0 || options.time)
    fail("{}: a {} file holds one state: no time step or time can be chosen", path, ext);
  if (ext == ".vtu") return read_vtu(path, options);
  if (ext == ".pvtu") return read_pvtu(path, options);
  if (ext == ".vtp") return read_vtp(path);
  if (ext == ".vtk") return read_legacy_vtk(path, options);
  if (ext == ".msh") return read_gmsh(path);
  if (ext == ".vti") return read_structured(path, StructuredKind::Image);
  if (ext == ".vts") return read_structured(path, StructuredKind::Curvilinear);
  if (ext == ".vtr") return read_structured(path, StructuredKind::Rectilinear);
  if (ext == ".pvti") return read_pstructured(path, StructuredKind::Image);
  if (ext == ".pvts") return read_pstructured(path, StructuredKind::Curvilinear);
  if (ext == ".pvtr") return read_pstructured(path, StructuredKind::Rectilinear);
  if (ext == ".vtm") return read_vtm(path, options);
  fail("{}: unknown mesh format '{}' (strata reads .vtu, .pvtu, .vtp, .vti, .pvti, .vts, .pvts, .vtr, .pvtr, .vtk, "
       ".vtm, .pvd, .msh and Exodus II .e .ex2 .exo .g .gen)",
       path, ext);
}

std::vector<double> read_times(const std::string& path) {
  const std::string ext = extension(path);
  if (is_exodus_file(path, ext)) return exodus_times(path);
  if (ext == ".pvd") return pvd_times(path);
  return {};
}

std::vector<ExodusSet> read_sets(const std::string& path) {
  const std::string ext = extension(path);
  if (is_exodus_file(path, ext)) return exodus_sets(path);
  return {};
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
