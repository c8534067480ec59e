#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/camera.hpp"

namespace strata::render {
namespace camera_test {

void expect_near(const Vec3d& a, const Vec3d& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Camera, AzimuthTurnsAboutViewUpToTheRight) {
  Camera c;  // at (0, 0, 1) looking at the origin, y up
  c.azimuth(90);
  expect_near(c.position, {1, 0, 0});
  c.azimuth(90);
  expect_near(c.position, {0, 0, -1});
  expect_near(c.view_up, {0, 1, 0});
}

TEST(Camera, ElevationMovesUpAndKeepsViewUp) {
  Camera c;
  c.position = {0, 0, 2};
  c.elevation(30);
  expect_near(c.position, {0, 2 * std::sin(M_PI / 6), 2 * std::cos(M_PI / 6)});
  expect_near(c.view_up, {0, 1, 0});
  c.orthogonalize_view_up();
  expect_near(c.view_up, {0, std::cos(M_PI / 6), -std::sin(M_PI / 6)});
  EXPECT_NEAR(c.distance(), 2, 1e-12);
}

TEST(Camera, AzimuthThenElevationAboutAnOffsetFocalPoint) {
  Camera c;
  c.focal_point = {1, 2, 3};
  c.position = {1, 2, 13};
  c.azimuth(45);
  c.elevation(45);
  const double r = 10, a = M_PI / 4;
  expect_near(c.position, {1 + r * std::cos(a) * std::sin(a), 2 + r * std::sin(a), 3 + r * std::cos(a) * std::cos(a)});
}

TEST(Camera, ZoomNarrowsTheViewAngleOrScale) {
  Camera c;
  c.zoom(2);
  EXPECT_DOUBLE_EQ(c.view_angle, 15);
  c.parallel = true;
  c.parallel_scale = 4;
  c.zoom(2);
  EXPECT_DOUBLE_EQ(c.parallel_scale, 2);
  EXPECT_THROW(c.zoom(0), Error);
  Camera d;
  d.position = {0, 0, 8};
  d.dolly(2);
  expect_near(d.position, {0, 0, 4});
}

TEST(Camera, FitPlacesTheBoundingSphereInTheView) {
  Aabb box;
  box.add({0, 0, 0});
  box.add({2, 2, 2});
  Camera c;
  c.fit(box, 1.25);
  const double radius = std::sqrt(12.0) / 2;
  expect_near(c.focal_point, {1, 1, 1});
  expect_near(c.position, {1, 1, 1 + radius / std::sin(15 * M_PI / 180)});
  EXPECT_DOUBLE_EQ(c.parallel_scale, radius);
  EXPECT_GT(c.near, 0);
  EXPECT_LT(c.near, c.position.z - 2);  // in front of the box
  EXPECT_GT(c.far, c.position.z);       // behind it
  // A tall image fits the narrower horizontal angle: the camera moves back.
  Camera tall;
  tall.fit(box, 0.5);
  EXPECT_GT(tall.distance(), c.distance());
}

TEST(Camera, ViewMatrixLooksDownMinusZ) {
  Camera c;
  c.position = {3, 0, 0};
  c.focal_point = {0, 0, 0};
  c.view_up = {0, 0, 1};
  const Mat4 v = c.view_matrix();
  expect_near(v.transform_point({0, 0, 0}), {0, 0, -3});
  expect_near(v.transform_point({0, 0, 1}), {0, 1, -3});  // up is +y
  expect_near(v.transform_point({0, 1, 0}), {1, 0, -3});  // right (direction x up) is +x
}

TEST(Camera, PerspectiveMapsNearAndFarToMinusOneAndOne) {
  Camera c;
  c.near = 2;
  c.far = 10;
  const Mat4 p = c.projection_matrix(2.0);
  expect_near(p.transform_point({0, 0, -2}), {0, 0, -1});
  expect_near(p.transform_point({0, 0, -10}), {0, 0, 1});
  // The top of the view at the near plane is tan(15 deg) * near.
  const double t = std::tan(15 * M_PI / 180) * 2;
  expect_near(p.transform_point({0, t, -2}), {0, 1, -1});
  expect_near(p.transform_point({2 * t, 0, -2}), {1, 0, -1});
}

TEST(Camera, DegenerateCamerasAreErrors) {
  Camera c;
  c.position = c.focal_point;
  EXPECT_THROW(c.view_matrix(), Error);
  Camera d;
  d.view_up = {0, 0, 1};
  EXPECT_THROW(d.view_matrix(), Error);
  Camera e;
  e.view_angle = 0;
  EXPECT_THROW(e.projection_matrix(1), Error);
  Camera f;
  f.near = 0;
  EXPECT_THROW(f.projection_matrix(1), Error);
}

}  // namespace camera_test
}  // namespace strata::render
