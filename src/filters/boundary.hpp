// Boundary: the faces that belong to exactly one cell, as an outward-facing triangle mesh.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"
#include "mesh/topology.hpp"

namespace strata::filters {

struct BoundaryOptions {
  bool normals = true;  ///< per-vertex "Normals" (area-weighted, outward)
  /// Faces to treat as interior although no other cell of this mesh has them: bit f of
  /// entry c for face f (of the cell's shape table) of cell c. A rank's piece of a
  /// distributed mesh passes its partition-interface faces here, so that the union of the
  /// ranks' boundaries is the true boundary. Empty (the default): no mask, no extra work.
  std::span<const std::uint8_t> interior_faces = {};
  /// The faces to draw, found before on the same cells (boundary_faces below, with the same
  /// interior_faces): a caller whose cells do not change keeps them, and boundary() then
  /// skips the face matching, most of its time. Empty: found here.
  std::span<const mesh::CellFace> faces = {};
};

/// The faces boundary() draws for `input` (its exposed faces without the interior ones).
std::vector<mesh::CellFace> boundary_faces(const mesh::Mesh& input, const BoundaryOptions& options = {},
                                           std::span<const std::uint8_t> keep = {});

/// The boundary of the whole mesh, or of the cells with keep[c] != 0. Quadrilateral faces
/// are split into two triangles along the diagonal through their smallest point id. Only
/// the points the surface uses are kept (renumbered, in first-use order); point fields are
/// copied for them and cell fields copied to the triangles of each cell's faces. A surface
/// mesh (2D cells) gives its boundary edges as lines.
mesh::Mesh boundary(const mesh::Mesh& input, const BoundaryOptions& options = {}, FilterReport* report = nullptr,
                    std::span<const std::uint8_t> keep = {});

}  // namespace strata::filters
