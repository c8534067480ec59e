// Clip: the part of a mesh on the kept side of one or several planes.
//
// The kept side is where plane.distance(p) >= 0 for every plane (the intersection of the
// half-spaces); with inside_out, its complement (the union of the other sides: clipping a
// box by x >= a and y >= b inside out cuts away one quarter, the classic cut-away view).
//  - Element mode (gridlib's way to look inside a grid): whole cells are kept when their
//    centroid is on the kept side; nothing is cut, and the cells show their own faces.
//  - Exact mode: cells are cut along the planes (plane_split.hpp), so the result is exactly
//    the kept region of the mesh.
// clip() returns the closed surface of the kept part of a volume mesh: the kept input
// boundary plus the caps on the planes. clip_cells() returns the kept cells themselves.
#pragma once

#include <vector>

#include "filters/filter_report.hpp"
#include "filters/plane.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct ClipOptions {
  std::vector<Plane> planes;  ///< at least one; normals need not be unit length
  enum Mode { Element, Exact } mode = Exact;
  bool inside_out = false;
  bool normals = true;  ///< per-vertex "Normals" on clip()'s surface (outward)
  /// Fill FilterReport::blend where the clip blends its input's points: a triangle surface
  /// clipped exactly by at most 8 planes (apply() with same_type gives its point fields).
  bool report_blend = false;
};

/// The surface of the kept part: triangles (Float32 points, Int32 ids) with the input's
/// point fields (interpolated on cut edges) and cell fields (from the cell each triangle
/// bounds). For a volume mesh it is closed wherever the input's boundary is. A mesh whose
/// cells are at most 2D is clipped as it is (clip_cells, quadrilaterals as triangles).
mesh::Mesh clip(const mesh::Mesh& input, const ClipOptions& options, FilterReport* report = nullptr);

/// The kept cells as an UnstructuredMesh (Float32 points, Int32 ids) with point and cell
/// fields. Element mode keeps the input's cells; exact mode keeps the whole cells inside
/// and adds the cut cells' pieces as tetrahedra (triangles, lines for 2D and 1D cells).
mesh::Mesh clip_cells(const mesh::Mesh& input, const ClipOptions& options, FilterReport* report = nullptr);

}  // namespace strata::filters
