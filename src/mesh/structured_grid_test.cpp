#include "mesh/structured_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "mesh/topology.hpp"

namespace strata::mesh {
namespace structured_grid_test {

// The measure of every cell of `m`, summed.
double total_measure(const Mesh& m) {
  double sum = 0;
  visit_cells(m, [&](const auto& source) {
    Cell cell;
    for (std::size_t c = 0; c < source.cell_count(); ++c) {
      load_cell(source, c, cell);
      sum += cell_measure(cell.shape, cell.coordinates());
    }
  });
  return sum;
}

TEST(StructuredGrid, SameCellsAsTheUniformGridOfItsPoints) {
  const UniformGrid uniform({-1, 2, 0.5}, {0.5, 0.25, 2}, {4, 3, 5});
  const StructuredGrid grid = image_grid(uniform.origin(), uniform.spacing(), uniform.dims());
  ASSERT_EQ(grid.cell_count(), uniform.cell_count());
  ASSERT_EQ(grid.point_count(), uniform.point_count());
  EXPECT_EQ(grid.cell_shape(), CellShape::Hexahedron);
  grid.visit_cells([&](const auto& source) {
    CellIds a, b;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
      source.get(c, a);
      uniform.get(c, b);
      ASSERT_EQ(a.count, 8);
      for (int k = 0; k < 8; ++k) EXPECT_EQ(a.ids[k], b.ids[k]) << "cell " << c << " vertex " << k;
    }
    for (std::int64_t p = 0; p < static_cast<std::int64_t>(grid.point_count()); ++p)
      EXPECT_EQ(source.point(p), uniform.point(p));
  });
  EXPECT_NEAR(total_measure(Mesh(grid)), 1.5 * 0.5 * 8, 1e-12);
}

TEST(StructuredGrid, FlatAxesGiveQuadsLinesOrAVertex) {
  // A 2D image in the xz plane: quads ordered (0,0), (1,0), (1,1), (0,1), positive area.
  const StructuredGrid xz = image_grid({0, 0, 0}, {1, 1, 2}, {3, 1, 4});
  EXPECT_EQ(xz.cell_shape(), CellShape::Quad);
  EXPECT_EQ(xz.cell_count(), 2u * 3u);
  CellIds ids;
  xz.index().get(4, ids);  // i = 0, k = 2
  EXPECT_EQ(ids.count, 4);
  EXPECT_EQ((std::array<std::int64_t, 4>{ids.ids[0], ids.ids[1], ids.ids[2], ids.ids[3]}),
            (std::array<std::int64_t, 4>{6, 7, 10, 9}));
  EXPECT_NEAR(total_measure(Mesh(xz)), 2.0 * 6.0, 1e-12);
  const StructuredGrid line = image_grid({0, 0, 0}, {1, 1, 1}, {1, 5, 1});
  EXPECT_EQ(line.cell_shape(), CellShape::Line);
  EXPECT_EQ(line.cell_count(), 4u);
  const StructuredGrid point = image_grid({0, 0, 0}, {1, 1, 1}, {1, 1, 1});
  EXPECT_EQ(point.cell_shape(), CellShape::Vertex);
  EXPECT_EQ(point.cell_count(), 1u);
}

TEST(StructuredGrid, RectilinearAxesKeepFloat32) {
  const auto x = DataArray::owned(std::vector<float>{0, 1, 3});
  const auto y = DataArray::owned(std::vector<float>{0, 2});
  const auto z = DataArray::owned(std::vector<float>{-1, 0, 4});
  const StructuredGrid grid = rectilinear_grid(x, y, z);
  EXPECT_EQ(grid.points().dtype(), DType::Float32);
  EXPECT_NEAR(total_measure(Mesh(grid)), 3.0 * 2.0 * 5.0, 1e-12);
  const Mesh m(grid);
  EXPECT_EQ(m.kind_name(), "structured");
  EXPECT_EQ(m.shape_counts()[static_cast<int>(CellShape::Hexahedron)], 4u);
  EXPECT_EQ(m.dimension(), 3);
}

TEST(StructuredGrid, ExplicitCellsShareThePointsAndTheTopology) {
  const StructuredGrid grid = image_grid({0, 0, 0}, {1, 1, 1}, {3, 4, 2});
  const UnstructuredMesh cells = explicit_cells(grid);
  EXPECT_EQ(cells.single_shape(), CellShape::Hexahedron);
  EXPECT_EQ(cells.points().layout().base[0], grid.points().layout().base[0]);  // zero copy
  cells.verify("explicit");
  // The boundary of the grid: 2 (3-1)(4-1) + 2 (3-1)(2-1) + 2 (4-1)(2-1) faces.
  EXPECT_EQ(exposed_faces(Mesh(grid)).size(), 12u + 4u + 6u);
}

TEST(StructuredGrid, PointLocatorFindsCurvilinearCells) {
  // A sheared grid: point (i, j, k) at (i + 0.25 j, j, k).
  std::vector<double> xyz;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) xyz.insert(xyz.end(), {i + 0.25 * j, double(j), double(k)});
  const Mesh m(StructuredGrid(DataArray::owned(std::move(xyz), 3), {4, 3, 3}));
  const PointLocator locator(m);
  Location at;
  ASSERT_TRUE(locator.locate({1.5 + 0.25 * 0.5, 0.5, 0.5}, at));
  EXPECT_EQ(at.cell, 1);
  at = Location{};
  EXPECT_FALSE(locator.locate({-0.5, 1.9, 1}, at));
}

TEST(StructuredGrid, RefusesInconsistentSizes) {
  EXPECT_THROW(StructuredGrid(DataArray::owned(std::vector<double>(3 * 5), 3), {2, 2, 2}), Error);
  EXPECT_THROW(StructuredGrid(DataArray::owned(std::vector<double>(3 * 8), 3), {2, 0, 4}), Error);
  EXPECT_THROW(StructuredGrid(DataArray::owned(std::vector<std::int32_t>(3 * 8), 3), {2, 2, 2}), Error);
}

}  // namespace structured_grid_test
}  // namespace strata::mesh
