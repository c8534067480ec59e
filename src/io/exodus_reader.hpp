// Reader for Exodus II files (.e .ex2 .exo .g .gen), through Sandia's Exodus library over
// netCDF (classic or netCDF-4/HDF5 files alike).
//
// What a file becomes (as ParaView's vtkExodusIIReader shows it):
//   nodes          the points; a 2D file's get z = 0
//   element blocks all in one UnstructuredMesh, in block order; Exodus' node order is VTK's
//                  for every linear shape strata has. Quadratic blocks (TETRA10, HEX20, HEX27,
//                  WEDGE15, TRI6, QUAD8/9, BAR3, SHELL8/9, ...) become their corner cells, with
//                  one warning per block (the mesh model has only linear cells).
//   ObjectId       Int32 cell field: the id of the element's block
//   GlobalNodeId,  Int64 point/cell fields: the file's node and element id maps, when they
//   GlobalElementId  are not the identity (the library cannot tell an absent map from 1..n)
//   variables      nodal -> point fields, element -> cell fields (NaN in the blocks where the
//                  truth table leaves the variable out), global -> Global fields; names ending
//                  x/y/z (`_x`, `X`, ...) of one stem, in that order, become one vector of the
//                  mesh's dimension named for the stem ("vel_x" -> "vel_", ParaView's rule). Values of one time step: ReadOptions.
//   node sets,     when ReadOptions asks (node_sets, side_sets): cells after the blocks' (vertices
//   side sets      on a node set's nodes, the faces or edges a side set names; io/exodus_sets.hpp),
//                  ObjectId their set's id, and an Int32 cell field ObjectType, Exodus' entity
//                  code: 1 element block, 2 node set, 3 side set. Element variables are NaN there.
// Attributes and polyhedral (NSIDED/NFACED) blocks are not read.
// Bad input (truncated or corrupt files, node ids out of range, zero-sized dimensions,
// unknown element types) throws one strata::Error naming the file, the block and the element.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/read_options.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

/// False when strata was built without Exodus support (STRATA_EXODUS=OFF).
bool exodus_supported();

mesh::Mesh read_exodus(const std::string& path, const ReadOptions& options = {});
/// The time of each step, in file order (empty for a file without time steps).
std::vector<double> exodus_times(const std::string& path);

/// A node set or side set of a file, as `strata info` lists them.
struct ExodusSet {
  std::string kind;  ///< "node set" or "side set"
  std::int64_t id = 0;
  std::string name;          ///< empty when the file names none
  std::int64_t entries = 0;  ///< nodes, or element sides
};
/// The file's node sets, then its side sets, each in file order.
std::vector<ExodusSet> exodus_sets(const std::string& path);

/// True when `path` is an Exodus extension (.e .ex2 .exo .g .gen, any case).
bool is_exodus_extension(const std::string& extension);
/// True when the file starts with netCDF's ("CDF\x01", "CDF\x02", "CDF\x05") or HDF5's
/// signature, the containers Exodus files use.
bool has_netcdf_signature(const std::string& path);

}  // namespace strata::io
