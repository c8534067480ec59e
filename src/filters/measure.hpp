// Measures of filter output, as the command line reports them.
#pragma once

#include "mesh/mesh.hpp"

namespace strata::filters {

/// Total area of the 2D cells of a mesh (triangles, quads).
double surface_area(const mesh::Mesh& surface);
/// Total length of the 1D cells of a mesh.
double total_length(const mesh::Mesh& lines);

}  // namespace strata::filters
