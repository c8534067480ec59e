// VTK's collection files, which name other VTK XML files rather than hold data:
//   .vtm  vtkMultiBlockDataSet: nested <Block>s and <Piece>s whose <DataSet file="...">
//         leaves (.vtu .vtp .vti .vts .vtr, relative to the .vtm) are joined into one
//         unstructured mesh with a cell field `block_id` (block_join.hpp);
//   .pvd  ParaView's series: <DataSet timestep="t" part="p" file="..."/> entries; one step
//         (ReadOptions: the first by default, as ParaView opens it) is read, its parts
//         joined like a .vtm's blocks when there are several.
// A missing file, a collection without DataSets and bad timesteps throw strata::Error
// naming the collection, the line of the entry and the file it names.
#pragma once

#include <string>
#include <vector>

#include "io/read_options.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

mesh::Mesh read_vtm(const std::string& path, const ReadOptions& options = {});
mesh::Mesh read_pvd(const std::string& path, const ReadOptions& options = {});
/// The distinct times of a .pvd's DataSets, ascending.
std::vector<double> pvd_times(const std::string& path);

}  // namespace strata::io
