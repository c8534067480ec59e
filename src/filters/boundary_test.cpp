#include "filters/boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "filters/test_surface_facts.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace boundary_test {

class BoundaryEveryShape : public ::testing::TestWithParam<mesh::BoxShape> {};

TEST_P(BoundaryEveryShape, CubeSurfaceIsClosedOutwardAndHasAreaSix) {
  mesh::BoxOptions o;
  o.shape = GetParam();
  o.n = 6;
  o.jitter = 0.2;
  const Mesh input = mesh::generate_box(o);
  const Mesh surface = boundary(input);
  const SurfaceFacts f = facts(surface);
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);
  EXPECT_NEAR(f.area, 6.0, 1e-5);
  EXPECT_GT(f.normal_alignment, 0.0);
  EXPECT_EQ(f.vertices, 6u * 6 * 6 + 2);  // the points on the cube's surface only
  // Outward: every triangle's normal points away from the centre.
  const auto& m = std::get<mesh::UnstructuredMesh>(surface.geometry());
  mesh::visit_cells(surface, [&](const auto& s) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < s.cell_count(); ++c) {
      s.get(c, ids);
      const Vec3d a = s.point(ids.ids[0]), b = s.point(ids.ids[1]), d = s.point(ids.ids[2]);
      ASSERT_GT(dot(cross(b - a, d - a), (a + b + d) / 3.0 - Vec3d{0.5, 0.5, 0.5}), 0);
    }
  });
  EXPECT_EQ(m.point_count(), surface.fields().get("gauss").data.size());
}

INSTANTIATE_TEST_SUITE_P(Shapes, BoundaryEveryShape,
                         ::testing::Values(mesh::BoxShape::Tet, mesh::BoxShape::Hex, mesh::BoxShape::Wedge,
                                           mesh::BoxShape::Pyramid, mesh::BoxShape::Mixed));

TEST(Boundary, ShellGivesTheTwoSpheres) {
  const Mesh shell = mesh::generate_shell(10, 4, 0.5, 1.0);
  const SurfaceFacts f = facts(boundary(shell));
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 4);
  EXPECT_EQ(f.triangles, 2u * 20 * 100);
  const double exact = 4 * std::numbers::pi * (1.0 + 0.25);
  EXPECT_NEAR(f.area, exact, 0.02 * exact);
}

TEST(Boundary, OfSelectedCellsAndCellFieldsFollow) {
  const Mesh spheres = mesh::generate_spheres(10);
  const auto& material = spheres.fields().get("material").data;
  std::vector<std::uint8_t> keep(spheres.cell_count());
  for (std::size_t c = 0; c < keep.size(); ++c) keep[c] = material.as_int64(c) == 2;
  const Mesh surface = boundary(spheres, {}, nullptr, keep);
  const SurfaceFacts f = facts(surface);
  EXPECT_TRUE(f.watertight);
  EXPECT_GT(f.triangles, 0u);
  const auto [lo, hi] = mesh::value_range(surface.fields().get("material").data, 0);
  EXPECT_EQ(lo, 2);
  EXPECT_EQ(hi, 2);
}

TEST(Boundary, InteriorFaceMaskHidesMarkedFaces) {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Hex;
  o.n = 3;
  const Mesh box = mesh::generate_box(o);
  // Every face of every cell marked interior: nothing is left.
  std::vector<std::uint8_t> all(box.cell_count(), 0x3f);
  BoundaryOptions options;
  options.interior_faces = all;
  EXPECT_EQ(boundary(box, options).cell_count(), 0u);
  // Only cell 0's faces marked: its three outer faces (six triangles) vanish.
  std::vector<std::uint8_t> first(box.cell_count(), 0);
  first[0] = 0x3f;
  options.interior_faces = first;
  EXPECT_EQ(boundary(box, options).cell_count(), boundary(box).cell_count() - 6);
  std::vector<std::uint8_t> short_mask(2, 0);
  options.interior_faces = short_mask;
  EXPECT_THROW(boundary(box, options), Error);
}

TEST(Boundary, SurfaceMeshGivesItsBoundaryEdges) {
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::vector<std::int32_t> conn = {0, 1, 2, 0, 2, 3};
  const Mesh square(mesh::UnstructuredMesh(DataArray::external(xyz.data(), 4, 3), mesh::CellShape::Triangle,
                                           DataArray::external(conn.data(), conn.size())));
  const Mesh edges = boundary(square);
  EXPECT_EQ(edges.cell_count(), 4u);
  EXPECT_EQ(*std::get<mesh::UnstructuredMesh>(edges.geometry()).single_shape(), mesh::CellShape::Line);
}

}  // namespace boundary_test
}  // namespace strata::filters
