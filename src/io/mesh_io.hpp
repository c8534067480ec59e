// Reading and writing meshes by file name: the format follows the extension.
//   read:  .vtu .vtp (VTK XML), .pvtu (its pieces merged), .vti .vts .vtr and .pvti .pvts
//          .pvtr (structured grids, pieces joined by extent), .vtm (multiblock, leaves joined
//          with a block_id cell field), .pvd (one time step of a series: ReadOptions),
//          .vtk (legacy VTK: unstructured, structured points/grid, rectilinear, polydata),
//          .msh (Gmsh 4.1 and 2.2), .e .ex2 .exo .g .gen (Exodus II; also any other name whose
//          content is netCDF/HDF5)
//   write: .vtu (any mesh), .pvtu (one piece), .vtp (surfaces, lines and points)
#pragma once

#include <string>
#include <vector>

#include "io/exodus_reader.hpp"
#include "io/read_options.hpp"

#include "io/vtu_writer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

mesh::Mesh read_mesh(const std::string& path, const ReadOptions& options = {});
/// The time of each step the file holds (Exodus, .pvd); empty for a file of one state.
std::vector<double> read_times(const std::string& path);
/// The node sets and side sets the file holds (Exodus); empty for other formats.
std::vector<ExodusSet> read_sets(const std::string& path);
void write_mesh(const mesh::Mesh& mesh, const std::string& path, const VtuWriteOptions& options = {});

}  // namespace strata::io
