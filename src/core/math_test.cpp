#include "core/math.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace strata {
namespace math_test {

TEST(Math, VectorOps) {
  const Vec3d a{1, 0, 0}, b{0, 1, 0};
  EXPECT_EQ(cross(a, b), (Vec3d{0, 0, 1}));
  EXPECT_DOUBLE_EQ(dot(a + b, a - b), 0.0);
  EXPECT_DOUBLE_EQ(length(Vec3d{3, 4, 0}), 5.0);
  EXPECT_DOUBLE_EQ(tet_volume(Vec3d{0, 0, 0}, a, b, Vec3d{0, 0, 1}), 1.0 / 6);
}

TEST(Math, MatrixInverseAndRotation) {
  const Mat4 m = Mat4::translation({1, 2, 3}) * Mat4::rotation({0, 0, 1}, std::numbers::pi / 2) *
                 Mat4::scaling({2, 2, 2});
  const Vec3d p = m.transform_point({1, 0, 0});
  EXPECT_NEAR(p.x, 1, 1e-12);
  EXPECT_NEAR(p.y, 4, 1e-12);
  EXPECT_NEAR(p.z, 3, 1e-12);
  const Vec3d back = m.inverse().transform_point(p);
  EXPECT_NEAR(back.x, 1, 1e-12);
  EXPECT_NEAR(back.y, 0, 1e-12);
  Mat4 singular = Mat4::scaling({1, 0, 1});
  EXPECT_THROW(singular.inverse(), std::exception);
}

TEST(Math, BoxGrows) {
  Aabb box;
  EXPECT_TRUE(box.empty());
  box.add(Vec3d{1, 2, 3});
  box.add(Vec3d{-1, 0, 5});
  EXPECT_FALSE(box.empty());
  EXPECT_EQ(box.center(), (Vec3d{0, 1, 4}));
  EXPECT_TRUE(box.contains({0, 1, 4}));
}

}  // namespace math_test
}  // namespace strata
