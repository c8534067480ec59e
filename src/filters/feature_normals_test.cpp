#include "filters/feature_normals.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "filters/boundary.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace feature_normals_test {

mesh::Mesh hex_box_boundary(int n) {
  mesh::BoxOptions box;
  box.shape = mesh::BoxShape::Hex;
  box.n = n;
  return boundary(mesh::generate_box(box));
}

TEST(FeatureNormals, BoxFacesGetTheirOwnNormals) {
  const mesh::Mesh surface = hex_box_boundary(4);
  const mesh::Mesh split = split_feature_normals(surface, {});
  // Each of the 6 faces keeps its own (n + 1)^2 points: edges twice, corners three times.
  EXPECT_EQ(split.point_count(), 6u * 5 * 5);
  EXPECT_EQ(split.cell_count(), surface.cell_count());
  const mesh::Field* n = split.fields().find("Normals", mesh::Association::Point);
  ASSERT_NE(n, nullptr);
  // Every normal is an axis, pointing out of the box (the unit cube).
  const mesh::Field* gauss = split.fields().find("gauss", mesh::Association::Point);
  ASSERT_NE(gauss, nullptr);  // point fields travel with the copies
  const auto& u = std::get<mesh::UnstructuredMesh>(split.geometry());
  for (std::size_t p = 0; p < split.point_count(); ++p) {
    int axes = 0;
    for (int c = 0; c < 3; ++c) {
      const double v = n->data.as_double(p, c);
      if (std::abs(std::abs(v) - 1) < 1e-6) {
        ++axes;
        const double x = u.points().as_double(p, c);
        EXPECT_NEAR(x, v > 0 ? 1.0 : 0.0, 1e-6) << "point " << p;
      } else {
        EXPECT_NEAR(v, 0, 1e-6) << "point " << p;
      }
    }
    EXPECT_EQ(axes, 1) << "point " << p;
  }
}

TEST(FeatureNormals, SmoothSurfacesAndALargeAngleSplitNothing) {
  const mesh::Mesh surface = hex_box_boundary(3);
  EXPECT_EQ(split_feature_normals(surface, {.feature_angle = 180}).point_count(), surface.point_count());
  // 90-degree edges are below a 95-degree feature angle: nothing splits, but the normals
  // are (re)computed and kept one per point.
  EXPECT_EQ(split_feature_normals(surface, {.feature_angle = 95}).point_count(), surface.point_count());
  EXPECT_THROW(split_feature_normals(surface, {.feature_angle = -1}), Error);
}

}  // namespace feature_normals_test
}  // namespace strata::filters
