// Geometry stage: model-view-projection of every vertex (once per vertex, in parallel),
// outcodes for trivial reject, per-vertex headlight lighting for Gouraud shading, and the
// slow paths the rasterizer's fast path leaves out — clipping in homogeneous space and
// turning line segments into screen-space quads.
//
// Clipping (Sutherland-Hodgman in clip space) cuts a triangle that crosses the near or far
// plane, or leaves the guard band, into a convex polygon drawn as a fan of 1 to 7
// triangles; each piece remembers its vertices' barycentrics in the source triangle so the
// shading of the piece is the shading of the source. An intersection on an edge is always
// computed from the edge's inside vertex, so neighbours sharing the edge get the same point
// and stay crack-free. Vertices that survive clipping keep the fixed-point coordinates of
// the vertex pass (the same bits as their unclipped neighbours use).
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.hpp"
#include "render/camera.hpp"
#include "render/raster_types.hpp"
#include "render/scene.hpp"

namespace strata::render {

/// Everything per frame that turns world space into screen space.
struct FrameTransform {
  int width = 0, height = 0;  ///< the raster's size (twice the image's with supersampling)
  Mat4 view, projection;
  float mvp[16];                    ///< projection * view, row-major, in float for the vertex pass
  float rotation[9];                ///< the view's rotation (normals to view space)
  double guard_x = 1, guard_y = 1;  ///< guard band half-widths in NDC units of w
  bool polygon_offset = false;      ///< push surfaces behind coincident lines
  double line_scale = 1;            ///< raster pixels per image pixel (2 with supersampling)

  FrameTransform(const Camera& camera, int raster_width, int raster_height);
};

/// Transforms all points of `d` into `out` (resized as needed), in parallel.
void transform_vertices(const PreparedDrawable& d, const FrameTransform& frame, ScreenVertices& out);

/// Clips triangle `local` of `d` (scene id `global`), whose vertices' outcodes OR to a
/// value with kOutClip bits, appending its screen-space pieces to `out`. Returns how many.
int clip_triangle(const PreparedDrawable& d, std::uint32_t local, std::uint32_t global, const ScreenVertices& sv,
                  const FrameTransform& frame, std::vector<ExplicitTriangle>& out);

/// Appends the two triangles of line segment `segment` of `d` (drawable index `drawable`),
/// a quad `line_width` pixels wide clipped to the near and far planes; nothing when the
/// segment is outside.
void line_quad(const PreparedDrawable& d, std::size_t segment, std::uint32_t drawable, const FrameTransform& frame,
               std::vector<ExplicitTriangle>& out);

}  // namespace strata::render
