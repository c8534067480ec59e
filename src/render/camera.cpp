#include "render/camera.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace strata::render {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

/// Rotates `p` about the line through `center` along `axis`.
Vec3d rotate_about(const Vec3d& p, const Vec3d& center, const Vec3d& axis, double degrees) {
  return center + Mat4::rotation(axis, degrees * kDegree).transform_vector(p - center);
}

}  // namespace

Vec3d Camera::direction() const { return normalize(focal_point - position); }

void Camera::azimuth(double degrees) { position = rotate_about(position, focal_point, view_up, degrees); }

void Camera::elevation(double degrees) {
  // The camera's right axis is view_up x (-direction); rotating about its negative moves the
  // position towards view_up for a positive angle (vtkCamera uses the first row of the view
  // matrix, negated).
  const Vec3d right = normalize(cross(direction(), view_up));
  position = rotate_about(position, focal_point, -right, degrees);
}

void Camera::roll(double degrees) {
  view_up = Mat4::rotation(-direction(), degrees * kDegree).transform_vector(view_up);
}

void Camera::zoom(double factor) {
  if (!(factor > 0)) fail("camera zoom factor {} must be positive", factor);
  if (parallel)
    parallel_scale /= factor;
  else
    view_angle /= factor;
}

void Camera::dolly(double factor) {
  if (!(factor > 0)) fail("camera dolly factor {} must be positive", factor);
  position = focal_point - direction() * (distance() / factor);
}

void Camera::orthogonalize_view_up() {
  const Vec3d d = direction();
  const Vec3d right = normalize(cross(d, view_up));
  view_up = normalize(cross(right, d));
}

void Camera::fit(const Aabb& box, double aspect) {
  Aabb bounds = box;
  if (bounds.empty()) {
    bounds.add(Vec3d{-1, -1, -1});
    bounds.add(Vec3d{1, 1, 1});
  }
  const Vec3d center = bounds.center();
  const Vec3d e = bounds.extent();
  // The bounding sphere's radius; a point counts as a sphere of radius 0.5 (VTK's choice).
  double radius = dot(e, e);
  radius = std::sqrt(radius == 0 ? 1.0 : radius) * 0.5;
  // The sphere must fit the narrower of the two fields of view: the vertical angle in a wide
  // image, the horizontal one (derived from it) in a tall one.
  double angle = view_angle * kDegree;
  double scale = radius;
  if (aspect < 1) {
    angle = 2 * std::atan(std::tan(angle * 0.5) * aspect);
    scale = radius / aspect;
  }
  const double distance_to_center = radius / std::sin(angle * 0.5);
  Vec3d normal = -direction();  // towards the camera (VTK's view plane normal)
  if (!(length(focal_point - position) > 0)) normal = {0, 0, 1};
  if (std::abs(dot(normalize(view_up), normal)) > 0.999) view_up = {-view_up.z, view_up.x, view_up.y};
  focal_point = center;
  position = center + normal * distance_to_center;
  parallel_scale = scale;
  fit_clipping_range(bounds);
}

void Camera::fit_clipping_range(const Aabb& bounds) {
  if (bounds.empty()) return;
  const Vec3d d = direction();
  double lo = std::numeric_limits<double>::infinity(), hi = 1e-18;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3d p{corner & 1 ? bounds.hi.x : bounds.lo.x, corner & 2 ? bounds.hi.y : bounds.lo.y,
                  corner & 4 ? bounds.hi.z : bounds.lo.z};
    const double distance_along = dot(p - position, d);
    lo = std::min(lo, distance_along);
    hi = std::max(hi, distance_along);
  }
  // Room on both sides (half the depth of the bounds, plus 1%), then keep near in front of
  // the camera and no closer than far / 1000 so that the depth buffer keeps its precision.
  const double depth = hi - lo;
  lo = 0.99 * lo - depth * 0.5;
  hi = 1.01 * hi + depth * 0.5;
  if (lo >= hi) lo = 0.01 * hi;
  if (lo < 0.001 * hi) lo = 0.001 * hi;
  near = lo;
  far = hi;
}

void Camera::validate() const {
  for (const Vec3d& v : {position, focal_point, view_up})
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      fail("camera: position, focal point and view up must be finite");
  if (!(length(focal_point - position) > 0)) fail("camera: the position and the focal point coincide");
  if (!(length(cross(direction(), view_up)) > 1e-9 * length(view_up)))
    fail("camera: view up ({}, {}, {}) is parallel to the view direction (or zero)", view_up.x, view_up.y, view_up.z);
  if (!parallel && !(view_angle > 0 && view_angle < 180))
    fail("camera: view angle {} is not in (0, 180) degrees", view_angle);
  if (parallel && !(parallel_scale > 0)) fail("camera: parallel scale {} must be positive", parallel_scale);
  if (!(near > 0 && far > near)) fail("camera: clipping range [{}, {}] must have 0 < near < far", near, far);
}

Mat4 Camera::view_matrix() const {
  validate();
  // Rows: right, true up, and the view plane normal (pointing back at the eye), then the
  // eye moved to the origin.
  const Vec3d back = -direction();
  const Vec3d right = normalize(cross(view_up, back));
  const Vec3d up = cross(back, right);
  Mat4 m;
  const Vec3d rows[3] = {right, up, back};
  for (int r = 0; r < 3; ++r) {
    m(r, 0) = rows[r].x;
    m(r, 1) = rows[r].y;
    m(r, 2) = rows[r].z;
    m(r, 3) = -dot(rows[r], position);
  }
  return m;
}

Mat4 Camera::projection_matrix(double aspect) const {
  validate();
  if (!(aspect > 0)) fail("camera: aspect ratio {} must be positive", aspect);
  Mat4 p;
  const double n = near, f = far;
  if (parallel) {
    const double h = parallel_scale, w = parallel_scale * aspect;
    p(0, 0) = 1 / w;
    p(1, 1) = 1 / h;
    p(2, 2) = -2 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    return p;
  }
  // glFrustum with the half-height at the near plane given by the vertical view angle.
  const double t = std::tan(view_angle * kDegree * 0.5);
  p(0, 0) = 1 / (t * aspect);
  p(1, 1) = 1 / t;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2 * f * n / (f - n);
  p(3, 2) = -1;
  p(3, 3) = 0;
  return p;
}

}  // namespace strata::render
