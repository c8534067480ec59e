// Feature normals: vertex normals split at sharp edges, as vtkPolyDataNormals does with
// splitting on (its default feature angle is 30 degrees).
//
// A triangle surface shares one normal per point, so where two faces meet at a sharp edge
// (a box's edge, a clip's rim on a shell) the averaged normal bends the shading of both:
// a cube of hexahedra looks like a pillow. Here each triangle corner takes the area-weighted
// sum of the normals of the triangles around its point whose face normal is within the
// feature angle of its own. A point whose triangles all lie within the angle of one another
// keeps the normal it had (on a distributed surface the seam-finished one, seam_normals.hpp);
// a point on a feature edge is duplicated, one copy per distinct normal, with its point
// fields copied. Triangles, cell fields and everything else stay as they are.
//
// Meant for drawing: the split points are no longer shared, so it runs after any step that
// relies on shared points (the distributed seams' normals), just before the surface is drawn.
#pragma once

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct FeatureNormalsOptions {
  /// Degrees in [0, 180]: faces meeting at a larger angle show a sharp edge. 180 splits
  /// nothing (every normal smooth).
  double feature_angle = 30;
};

/// `surface` (triangles with or without "Normals") with "Normals" split at feature edges.
/// A mesh of other cells than triangles is returned unchanged. Throws strata::Error for an
/// angle outside [0, 180].
mesh::Mesh split_feature_normals(const mesh::Mesh& surface, const FeatureNormalsOptions& options,
                                 FilterReport* report = nullptr);

}  // namespace strata::filters
