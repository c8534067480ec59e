// Camera: where the eye is, where it looks, and how the view is projected — with VTK's
// vtkCamera semantics, so that a camera given to strata and to VTK frames the same image.
//
// - position, focal_point and view_up define the view (a look-at); the view direction is
//   focal_point - position, and view_up is made orthogonal to it when the matrix is built.
// - Perspective: view_angle is the vertical field of view in degrees (VTK's default 30).
//   Orthographic (parallel): parallel_scale is half the height of the view in world units.
// - near and far are distances along the view direction (VTK's clipping range); fit() and
//   fit_clipping_range() set them from bounds the way vtkRenderer::ResetCameraClippingRange does.
// - Matrices follow OpenGL: view space looks down -z, clip space has -w <= x, y, z <= w, and
//   window depth (z_ndc + 1) / 2 lies in [0, 1] with smaller nearer.
#pragma once

#include "core/math.hpp"

namespace strata::render {

struct Camera {
  Vec3d position{0, 0, 1};
  Vec3d focal_point{0, 0, 0};
  Vec3d view_up{0, 1, 0};
  double view_angle = 30;     ///< degrees, vertical field of view (perspective)
  bool parallel = false;      ///< orthographic projection
  double parallel_scale = 1;  ///< half the view height in world units (orthographic)
  double near = 0.01, far = 1000.01;

  /// Unit vector from the position towards the focal point.
  Vec3d direction() const;
  double distance() const { return length(focal_point - position); }

  /// Rotates the position about view_up through the focal point (degrees; positive moves the
  /// camera to its right, as vtkCamera::Azimuth).
  void azimuth(double degrees);
  /// Rotates the position about the camera's right axis through the focal point (positive
  /// moves the camera up, as vtkCamera::Elevation); view_up is left as it was.
  void elevation(double degrees);
  /// Rotates view_up about the view direction (positive counter-clockwise on screen).
  void roll(double degrees);
  /// Narrows the view angle (perspective) or the parallel scale by `factor` (> 1 zooms in).
  void zoom(double factor);
  /// Moves the position towards the focal point, dividing the distance by `factor`.
  void dolly(double factor);
  /// Makes view_up orthogonal to the view direction (vtkCamera::OrthogonalizeViewUp).
  void orthogonalize_view_up();

  /// Keeps the view direction and view_up, and moves the focal point to the centre of
  /// `bounds` and the position back so that the bounding sphere fills the view, as
  /// vtkRenderer::ResetCamera does for an image of `aspect` = width / height; then sets the
  /// clipping range. Empty bounds count as the unit cube around the origin.
  void fit(const Aabb& bounds, double aspect);
  /// near and far enclosing `bounds` with some room (vtkRenderer::ResetCameraClippingRange).
  void fit_clipping_range(const Aabb& bounds);

  /// World to view space (OpenGL look-at); throws strata::Error for a degenerate camera
  /// (position on the focal point, or view_up parallel to the view direction).
  Mat4 view_matrix() const;
  /// View to clip space for an image of `aspect` = width / height.
  Mat4 projection_matrix(double aspect) const;

  /// Throws strata::Error naming the problem when the camera cannot make an image.
  void validate() const;
};

}  // namespace strata::render
