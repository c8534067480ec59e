#include "filters/shrink.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "filters/boundary.hpp"
#include "filters/test_surface_facts.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace shrink_test {

Mesh box(mesh::BoxShape shape, double jitter) {
  mesh::BoxOptions o;
  o.shape = shape;
  o.n = 4;
  o.jitter = jitter;
  return mesh::generate_box(o);
}

double area(const Mesh& m) {
  double a = 0;
  mesh::for_each_cell(
      m,
      [&](std::size_t, const mesh::Cell& cell) {
        if (cell.shape == mesh::CellShape::Triangle) a += mesh::cell_measure(cell.shape, cell.coordinates());
      },
      std::numeric_limits<std::size_t>::max());
  return a;
}

// Volume enclosed by each input cell's triangles (divergence theorem), keyed by the cell
// field "cell" the test adds to the input.
std::map<std::int64_t, double> volumes_by_cell(const Mesh& shrunk) {
  std::map<std::int64_t, double> six;
  const auto& id = shrunk.fields().get("cell").data;
  mesh::for_each_cell(
      shrunk,
      [&](std::size_t c, const mesh::Cell& cell) {
        six[id.as_int64(c)] += dot(cell.points[0], cross(cell.points[1], cell.points[2]));
      },
      std::numeric_limits<std::size_t>::max());
  for (auto& [cell, v] : six) v /= 6;
  return six;
}

Mesh with_cell_ids(Mesh m) {
  std::vector<std::int32_t> ids(m.cell_count());
  for (std::size_t c = 0; c < ids.size(); ++c) ids[c] = static_cast<std::int32_t>(c);
  m.add_field({"cell", mesh::Association::Cell, DataArray::owned(std::move(ids))});
  return m;
}

class ShrinkEveryShape : public ::testing::TestWithParam<mesh::BoxShape> {};

TEST_P(ShrinkEveryShape, AreaScalesByTheSquareAndVolumeByTheCube) {
  const Mesh input = with_cell_ids(box(GetParam(), 0.0));
  const Mesh full = shrink(input, {.factor = 1.0});
  const Mesh half = shrink(input, {.factor = 0.5});
  EXPECT_NEAR(area(half), 0.25 * area(full), 1e-5 * area(full));
  const auto v_full = volumes_by_cell(full), v_half = volumes_by_cell(half);
  ASSERT_EQ(v_full.size(), input.cell_count());
  double total = 0;
  mesh::for_each_cell(
      input,
      [&](std::size_t c, const mesh::Cell& cell) {
        const double exact = mesh::cell_measure(cell.shape, cell.coordinates());  // planar faces: exact
        EXPECT_NEAR(v_full.at(static_cast<std::int64_t>(c)), exact, 1e-6);
        EXPECT_NEAR(v_half.at(static_cast<std::int64_t>(c)), exact / 8, 1e-6);
        total += v_full.at(static_cast<std::int64_t>(c));
      },
      std::numeric_limits<std::size_t>::max());
  EXPECT_NEAR(total, 1.0, 1e-5);
}

TEST_P(ShrinkEveryShape, EachCellIsClosedAndHasItsOwnPoints) {
  const Mesh input = box(GetParam(), 0.2);
  const Mesh shrunk = shrink(input, {.factor = 0.7});
  std::size_t points = 0;
  mesh::for_each_cell(
      input, [&](std::size_t, const mesh::Cell& cell) { points += cell.count; },
      std::numeric_limits<std::size_t>::max());
  const SurfaceFacts f = facts(shrunk);
  EXPECT_EQ(f.vertices, points);
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2 * static_cast<long>(input.cell_count()));  // one sphere per cell
  EXPECT_EQ(shrunk.fields().get("Normals").data.size(), shrunk.point_count());
  EXPECT_EQ(shrunk.fields().get("gauss").data.size(), shrunk.point_count());
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShrinkEveryShape,
                         ::testing::Values(mesh::BoxShape::Tet, mesh::BoxShape::Hex, mesh::BoxShape::Wedge,
                                           mesh::BoxShape::Pyramid, mesh::BoxShape::Mixed));

TEST(Shrink, PointAndCellFieldsAreCopied) {
  const Mesh spheres = mesh::generate_spheres(6);
  const Mesh shrunk = shrink(spheres, {.factor = 0.8});
  EXPECT_EQ(shrunk.cell_count(), 4 * spheres.cell_count());
  const auto& material = shrunk.fields().get("material").data;
  const auto& in_material = spheres.fields().get("material").data;
  for (std::size_t t = 0; t < shrunk.cell_count(); t += 13)
    EXPECT_EQ(material.as_int64(t), in_material.as_int64(t / 4));
  const auto& d = shrunk.fields().get("distance").data;
  const auto& in_d = spheres.fields().get("distance").data;
  mesh::CellIds ids;
  std::get<mesh::UnstructuredMesh>(spheres.geometry()).visit_cells([&](const auto& s) { s.get(5, ids); });
  for (int k = 0; k < 4; ++k) EXPECT_EQ(d.as_double(5 * 4 + k), in_d.as_double(static_cast<std::size_t>(ids.ids[k])));
}

TEST(Shrink, GridsAndLowerDimensionalCells) {
  const Mesh grid(mesh::UniformGrid({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  EXPECT_EQ(shrink(grid).cell_count(), 8u * 12);
  const Mesh shell = mesh::generate_shell(2, 2);
  EXPECT_EQ(shrink(shell).cell_count(), shell.cell_count() * 8);

  const Mesh surface = boundary(box(mesh::BoxShape::Hex, 0.0));
  EXPECT_NEAR(area(shrink(surface, {.factor = 0.5})), 6.0 / 4, 1e-5);

  // A triangle, a line and a vertex in one mesh.
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
  const std::vector<std::uint8_t> shapes = {5, 3, 1};
  const std::vector<std::int32_t> offsets = {0, 3, 5, 6};
  const std::vector<std::int32_t> conn = {0, 1, 2, 1, 3, 3};
  const Mesh mixed(mesh::UnstructuredMesh(DataArray::external(xyz.data(), 4, 3), DataArray::external(shapes.data(), 3),
                                          DataArray::external(offsets.data(), 4),
                                          DataArray::external(conn.data(), conn.size())));
  const Mesh out = shrink(mixed, {.factor = 0.5});
  EXPECT_EQ(out.cell_count(), 3u);
  EXPECT_EQ(out.point_count(), 6u);
  EXPECT_EQ(mixed.shape_counts(), out.shape_counts());
  const auto& p = std::get<mesh::UnstructuredMesh>(out.geometry()).points();
  EXPECT_FLOAT_EQ(p.as_double(3, 0), 1.25);  // the line (1..2) halved around 1.5
  EXPECT_FLOAT_EQ(p.as_double(5, 0), 2.0);   // a vertex stays where it is
}

TEST(Shrink, FactorOutsideTheRangeIsAnError) {
  const Mesh input = box(mesh::BoxShape::Tet, 0.0);
  for (double f : {0.0, -0.5, 1.5, std::nan("")}) EXPECT_THROW(shrink(input, {.factor = f}), Error) << f;
}

}  // namespace shrink_test
}  // namespace strata::filters
