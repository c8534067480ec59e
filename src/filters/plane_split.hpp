// Cutting a mesh by one plane into the parts on either side: the engine of the exact clip.
//
// Cells entirely on one side are kept whole. A cell the plane crosses is split into
// tetrahedra (tetrahedralize.hpp: neighbours agree on shared faces), or triangles for 2D
// cells, and each simplex is cut into simplices on either side (a tetrahedron gives one
// or three per side; the three-tetrahedra prisms are split like any prism, by the
// smallest-id rule). A new point on a cut edge is keyed by the edge's two end points, so
// the cells around the edge share it and the pieces meet face to face: the surface of any
// union of pieces is closed. Every decision depends only on the signed distance at each
// point, so clipping by several planes, one after the other, stays consistent too.
// Points exactly on the plane count as on its positive side and are reused instead of
// duplicated, so a plane through mesh points leaves no slivers.
//
// One known mismatch remains, by design: a whole hexahedron (or prism, pyramid) next to a
// cut one has a quadrilateral where the cut cell has two triangles (split along the same
// diagonal). The mesh is still valid for VTK; surfaces built from it drop the coincident
// pair (see clip.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "filters/plane.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct PlaneSplit {
  /// UnstructuredMesh with Float64 points (the input's points first, in order) and Int32
  /// ids, carrying the input's point fields (interpolated at new points); no cell fields.
  mesh::Mesh cells;
  std::vector<std::uint32_t> origin;  ///< per cell: the cell of the original mesh it comes from
  std::vector<std::uint8_t> inside;   ///< per cell: on the positive side of every plane so far
};

/// Splits `input` by `plane`. Input cell c came from original cell origin[c] and was inside
/// when inside[c] != 0; empty spans mean "itself" and "inside". The negative side's cells
/// are kept only when `keep_negative`.
PlaneSplit split_by_plane(const mesh::Mesh& input, std::span<const std::uint32_t> origin,
                          std::span<const std::uint8_t> inside, const Plane& plane, bool keep_negative);

}  // namespace strata::filters
