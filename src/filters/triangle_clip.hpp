// Clipping a triangle surface by planes in one pass, touching only the triangles a plane
// crosses: what the scene's clipped isosurfaces and slices need every frame. (The general
// path, plane_split.hpp, rebuilds the whole mesh once per plane, which for a surface that
// only a thin band of triangles straddles costs far more than the cutting.)
//
// Each triangle is classified against every plane first: kept whole, dropped whole, or cut.
// A cut triangle is clipped as a convex polygon (Sutherland-Hodgman), plane after plane, and
// fanned into triangles. A new point on an input edge is named by the edge and the plane and
// placed from the edge's own endpoints, so the two triangles that share the edge share the
// point (the result is as watertight as the input); a point inside a triangle (where a later
// plane crosses an earlier one's cut) belongs to that triangle alone.
#pragma once

#include <vector>

#include "filters/plane.hpp"
#include "filters/point_blend.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

/// True when `surface` is an UnstructuredMesh of triangles only (what clip_triangles takes).
bool is_triangle_surface(const mesh::Mesh& surface);

/// The part of a triangle surface where every plane's distance is >= 0 (with inside_out,
/// its complement), as clip_cells' exact mode returns it: Float32 points (the used input
/// points in input order, then the new ones), Int32 triangles, the input's point fields
/// interpolated and its cell fields copied from each triangle's parent. `planes` are unit.
/// With `blend`, also how the point fields were made (apply() with same_type gives them).
mesh::Mesh clip_triangles(const mesh::Mesh& surface, const std::vector<Plane>& planes, bool inside_out,
                          PointBlend* blend = nullptr);

}  // namespace strata::filters
