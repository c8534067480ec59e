// Shrink: every cell scaled toward its centroid, so that each stands apart from its
// neighbours (the classic way to see the cells of a mesh, gridlib's "exploded" view).
//
// The output has its own copy of each cell's points, placed at c + f (p - c) for the cell's
// centroid c (the average of its vertices). A 3D cell gives all of its faces, as triangles
// (quadrilaterals split along the diagonal through their smallest input id), wound
// outward for cells in VTK's ordering; a 2D cell gives itself as triangles, a line a line,
// a vertex a vertex. Point fields are copied to each copy of a point, cell fields to every
// output cell made from the cell.
#pragma once

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct ShrinkOptions {
  double factor = 0.5;  ///< in (0, 1]; 1 keeps the cells at full size
  bool normals = true;  ///< per-vertex "Normals": averaged over the faces at each corner of a cell
};

mesh::Mesh shrink(const mesh::Mesh& input, const ShrinkOptions& options = {}, FilterReport* report = nullptr);

}  // namespace strata::filters
