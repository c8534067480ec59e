#include "filters/edges.hpp"

#include <gtest/gtest.h>

#include "filters/boundary.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"
#include "mesh/topology.hpp"

namespace strata::filters {
namespace edges_test {

using mesh::Mesh;
Mesh box(mesh::BoxShape shape, int n, double jitter = 0) {
  mesh::BoxOptions o;
  o.shape = shape;
  o.n = n;
  o.jitter = jitter;
  return mesh::generate_box(o);
}

// The lines' length, summed here rather than by the filter.
double sum_of_lengths(const Mesh& lines) {
  double sum = 0;
  mesh::for_each_cell(
      lines, [&](std::size_t, const mesh::Cell& cell) { sum += mesh::cell_measure(cell.shape, cell.coordinates()); },
      std::numeric_limits<std::size_t>::max());
  return sum;
}

double length_field(const Mesh& lines) {
  const mesh::Field* f = lines.fields().find("length", mesh::Association::Global);
  return f ? f->data.as_double(0) : -1;
}

EdgesOptions mode(EdgesOptions::Mode m, double angle = 30) { return {m, angle}; }

TEST(Edges, HexBoxAllBoundaryAndFeature) {
  const Mesh hex = box(mesh::BoxShape::Hex, 3);
  // 3 directions x 3 segments x 4 x 4 lines of the lattice, each 1/3 long.
  const Mesh all = edges(hex);
  EXPECT_EQ(all.cell_count(), 144u);
  EXPECT_NEAR(sum_of_lengths(all), 48.0, 1e-5);
  EXPECT_NEAR(length_field(all), 48.0, 1e-9);
  EXPECT_EQ(all.point_count(), 64u);
  EXPECT_EQ(all.fields().get("gauss").data.size(), 64u);
  // The surface grid: V - E + F = 2 with V = 6 n^2 + 2 = 56 and F = 6 n^2 = 54.
  const Mesh outer = edges(hex, mode(EdgesOptions::Boundary));
  EXPECT_EQ(outer.cell_count(), 108u);
  EXPECT_NEAR(length_field(outer), 36.0, 1e-9);
  EXPECT_EQ(outer.point_count(), 56u);
  // The cube's 12 edges, 3 segments each.
  const Mesh feature = edges(hex, mode(EdgesOptions::Feature));
  EXPECT_EQ(feature.cell_count(), 36u);
  EXPECT_NEAR(length_field(feature), 12.0, 1e-9);
}

class EdgesEveryShape : public ::testing::TestWithParam<mesh::BoxShape> {};

TEST_P(EdgesEveryShape, FeatureEdgesOfAJitteredBoxAreTheCubesEdges) {
  const int n = 4;
  const Mesh input = box(GetParam(), n, 0.2);
  const Mesh feature = edges(input, mode(EdgesOptions::Feature));
  EXPECT_EQ(feature.cell_count(), 12u * n);
  EXPECT_NEAR(length_field(feature), 12.0, 1e-9);
  EXPECT_EQ(edges(input).cell_count(), mesh::unique_edges(input).size());
  // Boundary edges are the edges of the triangulated boundary, less one diagonal per
  // quadrilateral face.
  std::size_t quads = 0;
  mesh::visit_cells(input, [&](const auto& s) {
    for (const mesh::CellFace& face : mesh::exposed_faces(input))
      quads += mesh::shape_info(s.shape(face.cell)).faces[face.local].count == 4;
  });
  EXPECT_EQ(edges(input, mode(EdgesOptions::Boundary)).cell_count(), edges(boundary(input)).cell_count() - quads);
}

INSTANTIATE_TEST_SUITE_P(Shapes, EdgesEveryShape,
                         ::testing::Values(mesh::BoxShape::Tet, mesh::BoxShape::Hex, mesh::BoxShape::Wedge,
                                           mesh::BoxShape::Pyramid, mesh::BoxShape::Mixed));

TEST(Edges, ShellHasNoFeaturesAtThirtyDegrees) {
  const int mt = 8;
  const Mesh shell = mesh::generate_shell(mt, 3);
  EXPECT_EQ(edges(shell, mode(EdgesOptions::Feature)).cell_count(), 0u);
  EXPECT_EQ(edges(shell, mode(EdgesOptions::Boundary)).cell_count(), 2u * 30 * mt * mt);  // two spheres
  EXPECT_EQ(edges(shell, mode(EdgesOptions::Feature, 0)).cell_count(), 2u * 30 * mt * mt);
}

TEST(Edges, UniformGridMatchesTheHexBox) {
  const Mesh grid(mesh::UniformGrid({0, 0, 0}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {4, 4, 4}));
  EXPECT_EQ(edges(grid).cell_count(), 144u);
  EXPECT_EQ(edges(grid, mode(EdgesOptions::Feature)).cell_count(), 36u);
}

TEST(Edges, SurfaceMeshBorderAndCrease) {
  // Two triangles folded 90 degrees along their shared edge (1, 2).
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 1};
  const std::vector<std::int32_t> conn = {0, 1, 2, 2, 1, 3};
  const Mesh folded(mesh::UnstructuredMesh(DataArray::external(xyz.data(), 4, 3), mesh::CellShape::Triangle,
                                           DataArray::external(conn.data(), conn.size())));
  EXPECT_EQ(edges(folded).cell_count(), 5u);
  EXPECT_EQ(edges(folded, mode(EdgesOptions::Boundary)).cell_count(), 4u);
  EXPECT_EQ(edges(folded, mode(EdgesOptions::Feature)).cell_count(), 5u);       // the crease too
  EXPECT_EQ(edges(folded, mode(EdgesOptions::Feature, 120)).cell_count(), 4u);  // the border only
}

TEST(Edges, BadAngle) {
  EXPECT_THROW(edges(box(mesh::BoxShape::Tet, 1), mode(EdgesOptions::Feature, -1)), Error);
  EXPECT_THROW(edges(box(mesh::BoxShape::Tet, 1), mode(EdgesOptions::Feature, 200)), Error);
}

}  // namespace edges_test
}  // namespace strata::filters
