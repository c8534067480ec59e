// Blueprint: a solver's mesh, described as in Conduit's Mesh Blueprint, as a strata Mesh.
//
// The subset read here (docs/blueprint.md has the whole story, with an example):
//   state/cycle, state/time                       optional (0 and 0.0 when absent)
//   coordsets/<c>/type: explicit                  values/x, values/y, values/z (z optional: 2D)
//   coordsets/<c>/type: uniform                   dims/i|j|k (k optional: 2D), origin/x|y|z,
//                                                 spacing/dx|dy|dz
//   topologies/<t>/type: unstructured             coordset; elements/shape: point, line, tri,
//                                                 quad, tet, hex, wedge, pyramid (VTK node
//                                                 order), elements/connectivity; or
//                                                 shape: mixed with elements/shape_map,
//                                                 shapes, sizes, offsets (optional), connectivity
//   topologies/<t>/type: uniform                  coordset (a uniform one); hexahedra, or
//                                                 generated explicit quads in 2D
//   topologies/<t>/type: icosahedral_shell        strata's extension: mt, nr, r_inner, r_outer
//   fields/<f>/association: vertex | element      topology; values: an array, or one array per
//                                                 component (values/u, values/v, ...)
//
// Zero copy: the mesh views the solver's arrays in place — coordinates x, y, z as the
// components of one struct-of-arrays (or array-of-structs) view when they share element type
// and stride, connectivity as it is, field values likewise. What cannot be viewed is copied
// or allocated, and each such copy is listed in Published::copies: coordinates or components
// that differ in type or stride (copied to Float64), integer coordinates, the z of a 2D mesh
// (an array of zeros), and a mixed topology's shapes (translated to VTK codes) and offsets
// (strata keeps cell_count + 1 of them).
//
// Every problem is reported as a strata::Error whose message starts with the path of the
// offending node: "fields/temperature/values: 1000 values for 1331 vertices".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "insitu/node.hpp"
#include "mesh/mesh.hpp"

namespace strata::insitu {

/// One published step: the mesh with its fields, and the solver's clock.
struct Published {
  mesh::Mesh mesh;
  std::int64_t cycle = 0;
  double time = 0;
  std::string topology;  ///< the name of the topology converted
  /// What had to be copied or allocated instead of viewed, one line each, starting with the
  /// path concerned; empty when the mesh views the solver's arrays only.
  std::vector<std::string> copies;
};

/// Converts topology `topology` (default: the first one) and the fields on it; throws
/// strata::Error naming the path of the first problem. Also checks every connectivity id,
/// so the mesh needs no further verify() — unless `verify_cells` is false, for cells already
/// verified once and declared unchanged (a Session's static topology: the check is O(cells),
/// the rest of the conversion O(arrays)).
Published from_blueprint(const Node& root, std::string_view topology = {}, bool verify_cells = true);

/// Checks that `root` converts: true with a one-line summary in `report`, or false with the
/// error message (naming the path) in `report`.
bool verify_blueprint(const Node& root, std::string& report, std::string_view topology = {});

}  // namespace strata::insitu
