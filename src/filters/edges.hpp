// Edges: a mesh's unique edges as lines (a wireframe), optionally only those of its
// boundary or only its feature edges.
//
// The "surface" here is the boundary of a volume mesh (faces of 3D cells used once,
// outward) or, for a mesh of 2D cells, the cells themselves.
//  - All:      every edge of every cell, once (mesh::unique_edges).
//  - Boundary: the edges of the boundary faces of a volume mesh; the border of a surface
//              mesh (edges used by one of its cells).
//  - Feature:  surface edges where the normals of the two polygons that meet there differ
//              by more than feature_angle (VTK's vtkFeatureEdges criterion), plus the
//              surface's border and any edge shared by more than two polygons. Polygon
//              normals are Newell normals; a surface mesh must be consistently wound.
// A mesh of lines and vertices only gives its edges in every mode.
#pragma once

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct EdgesOptions {
  enum Mode { All, Boundary, Feature } mode = All;
  double feature_angle = 30;  ///< degrees, in [0, 180]
};

/// Line cells (Float32 points, Int32 ids) over the points the edges use, renumbered in
/// increasing input order, with the input's point fields and the global field "length"
/// (one Float64: the total length, as measure.hpp's total_length gives it).
mesh::Mesh edges(const mesh::Mesh& input, const EdgesOptions& options = {}, FilterReport* report = nullptr);

}  // namespace strata::filters
