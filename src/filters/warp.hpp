// Warp by vector: every point moved by a vector field times a scale, as ParaView's "Warp By
// Vector" (vtkWarpVector) does with FEM displacements. Cells and fields are the input's.
#pragma once

#include <string>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct WarpOptions {
  std::string vector;  ///< a point field of 3 components (2: z is not moved)
  double scale = 1.0;
};

/// The input with points p + scale * v(p): an UnstructuredMesh whose points keep the input's
/// coordinate type (implicit grids become explicit, Float32). An unknown field, a cell field
/// or one of other than 2 or 3 components is an error naming it.
mesh::Mesh warp_by_vector(const mesh::Mesh& input, const WarpOptions& options, FilterReport* report = nullptr);

}  // namespace strata::filters
