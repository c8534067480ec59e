// Texture-mapped slices (TERRA): a slice plane drawn without extracting its geometry.
//
// The plane is clipped to the source mesh's bounding box, which gives a convex polygon of 3
// to 6 vertices; the polygon goes through the ordinary pipeline as a small triangle fan, so
// it is depth-tested against everything else in the scene. For every pixel it covers, the
// rasterizer maps the pixel centre back to the world — the view ray through it, inverted
// from the frame's view-projection matrix and cut with the plane — locates that point in
// the mesh (mesh/point_locator.hpp: O(1) on uniform and shell grids, a bin grid on
// unstructured meshes), interpolates the point field there and keeps the value with the
// pixel's depth. A pixel whose point is in no cell (a hole in the mesh, the shell's core,
// the corners of the box outside a sphere) is not drawn at all: what lies behind shows.
// Shading then colour-maps the kept value through the drawable's LUT, per pixel, and lights
// the pixel flat with the plane's normal, as the geometric slice is lit.
//
// Changing the plane costs no preprocessing: the locator is built once per source mesh and
// may be shared by many slices (TextureSlice::locator).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "mesh/point_locator.hpp"

namespace strata::render {

struct PreparedDrawable;
struct FrameTransform;

/// A plane to draw by texture mapping, as part of a Drawable: the Drawable's color_by names
/// a point field of `source` (required), and its component, color_map and range apply.
struct TextureSlice {
  Vec3d origin{0, 0, 0};
  Vec3d normal{0, 0, 1};                     ///< need not be unit length; must not be zero
  std::shared_ptr<const mesh::Mesh> source;  ///< the volume mesh to sample
  /// Optional: a locator already built for `source` (shared between slices); built if null.
  std::shared_ptr<const mesh::PointLocator> locator{};
};

/// What Scene::add prepares for a texture slice once.
struct TextureSliceData {
  Vec3d origin, normal;  ///< normal of unit length
  std::shared_ptr<const mesh::Mesh> source;
  std::shared_ptr<const mesh::PointLocator> locator;
  std::vector<float> values;  ///< the colouring point field (chosen component or magnitude)
};

/// One frame's pixel -> plane map for one texture slice.
class TextureSliceFrame {
 public:
  TextureSliceFrame() = default;
  TextureSliceFrame(const TextureSliceData& data, const FrameTransform& frame);

  /// The field at the plane point seen through the centre of raster pixel (px, py); false
  /// when that point lies in no cell (or the plane is seen edge-on). `at` carries the last
  /// location from pixel to pixel (PointLocator's hint).
  bool sample(int px, int py, float& value, mesh::Location& at) const {
    const double x = (px + 0.5) * sx_ - 1, y = 1 - (py + 0.5) * sy_;
    const Vec3d near = inverse_.transform_point({x, y, -1}), far = inverse_.transform_point({x, y, 1});
    const Vec3d ray = far - near;
    const double denom = dot(data_->normal, ray);
    if (!(std::abs(denom) > 0)) return false;
    const Vec3d p = near + ray * (dot(data_->normal, data_->origin - near) / denom);
    if (!data_->locator->locate(p, at)) return false;
    value = static_cast<float>(at.interpolate(data_->values.data()));
    return true;
  }

 private:
  const TextureSliceData* data_ = nullptr;
  Mat4 inverse_;  ///< NDC -> world
  double sx_ = 1, sy_ = 1;
};

/// The convex polygon where the plane cuts the box, ordered counter-clockwise around the
/// normal; empty when they do not meet in an area.
std::vector<Vec3d> plane_box_polygon(const Vec3d& origin, const Vec3d& normal, const Aabb& box);

/// Scene::add's step for a drawable with a texture slice: checks it (errors name the field),
/// builds the data above, replaces the drawable's mesh by the polygon's triangle fan and
/// sets the colour LUT from the field's range (or the drawable's).
void prepare_texture_slice(PreparedDrawable& d);

}  // namespace strata::render
