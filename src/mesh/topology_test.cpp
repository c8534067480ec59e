#include "mesh/topology.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"

namespace strata::mesh {
namespace topology_test {

struct Case {
  BoxShape shape;
  int tets_per_hex;
  const char* name;
};

class BoxTopology : public ::testing::TestWithParam<Case> {};

Mesh jittered_box(const Case& c, int n) {
  BoxOptions o;
  o.shape = c.shape;
  o.tets_per_hex = c.tets_per_hex;
  o.n = n;
  o.jitter = 0.2;
  return generate_box(o);
}

TEST_P(BoxTopology, IsConformingWatertightAndFillsTheCube) {
  const int n = 6;
  const Mesh mesh = jittered_box(GetParam(), n);
  // Every cell is valid and the volumes add up to the unit cube.
  double volume = 0;
  std::vector<double> v(mesh.cell_count());
  for_each_cell(mesh, [&](std::size_t c, const Cell& cell) { v[c] = cell_measure(cell.shape, cell.coordinates()); });
  for (double x : v) {
    ASSERT_GT(x, 0);
    volume += x;
  }
  EXPECT_NEAR(volume, 1.0, 1e-9);

  // Conforming: the only boundary faces lie on the cube's surface, and cover it exactly.
  const FaceTopology faces = unique_faces(mesh);
  const auto boundary = boundary_faces(faces);
  double area = 0;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  visit_cells(mesh, [&](const auto& source) {
    for (auto f : boundary) {
      std::vector<Vec3d> p;
      for (int k = 0; k < faces.sizes[f]; ++k) p.push_back(source.point(faces.vertices[f][k]));
      int on_side = 0;
      for (int a = 0; a < 3; ++a) {
        bool all_lo = true, all_hi = true;
        for (const auto& q : p) {
          all_lo = all_lo && std::abs(q[a]) < 1e-12;
          all_hi = all_hi && std::abs(q[a] - 1) < 1e-12;
        }
        on_side += all_lo || all_hi;
      }
      ASSERT_EQ(on_side, 1) << "interior face left unmatched";
      area += cell_measure(p.size() == 3 ? CellShape::Triangle : CellShape::Quad, p);
      for (int k = 0; k < faces.sizes[f]; ++k)
        ++directed[{faces.vertices[f][k], faces.vertices[f][(k + 1) % faces.sizes[f]]}];
    }
  });
  EXPECT_NEAR(area, 6.0, 1e-9);
  // Watertight and consistently oriented: each boundary edge once in each direction.
  for (const auto& [e, count] : directed) {
    ASSERT_EQ(count, 1);
    ASSERT_EQ(directed.count({e.second, e.first}), 1u);
  }
  // Dual graph: symmetric, and interior faces appear twice.
  const DualGraph graph = dual_graph(faces, mesh.cell_count());
  EXPECT_EQ(graph.neighbors.size(), 2 * (faces.size() - boundary.size()));
}

TEST_P(BoxTopology, ExposedFacesMatchTheFaceTopology) {
  const Mesh mesh = jittered_box(GetParam(), 5);
  const FaceTopology faces = unique_faces(mesh);
  EXPECT_EQ(exposed_faces(mesh).size(), boundary_faces(faces).size());
  // Keep every third cell: exposed faces are those with exactly one kept neighbour.
  std::vector<std::uint8_t> keep(mesh.cell_count());
  for (std::size_t c = 0; c < keep.size(); ++c) keep[c] = c % 3 == 0;
  std::size_t expected = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const bool a = keep[faces.cells[f][0]];
    const bool b = !faces.is_boundary(f) && keep[faces.cells[f][1]];
    expected += a != b;
  }
  const auto exposed = exposed_faces(mesh, keep);
  EXPECT_EQ(exposed.size(), expected);
  for (const auto& face : exposed) ASSERT_TRUE(keep[face.cell]);
}

TEST_P(BoxTopology, EulerCharacteristicOfTheSolidIsOne) {
  const Mesh mesh = jittered_box(GetParam(), 4);
  const auto edges = unique_edges(mesh);
  const auto faces = unique_faces(mesh);
  const long chi = static_cast<long>(mesh.point_count()) - static_cast<long>(edges.size()) +
                   static_cast<long>(faces.size()) - static_cast<long>(mesh.cell_count());
  EXPECT_EQ(chi, 1);  // a ball
}

INSTANTIATE_TEST_SUITE_P(Shapes, BoxTopology,
                         ::testing::Values(Case{BoxShape::Tet, 5, "tet5"}, Case{BoxShape::Tet, 6, "tet6"},
                                           Case{BoxShape::Hex, 5, "hex"}, Case{BoxShape::Wedge, 5, "wedge"},
                                           Case{BoxShape::Pyramid, 5, "pyramid"},
                                           Case{BoxShape::Mixed, 5, "mixed"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Topology, HexBoxCountsAreExact) {
  BoxOptions o;
  o.shape = BoxShape::Hex;
  o.n = 5;
  const Mesh mesh = generate_box(o);
  const auto faces = unique_faces(mesh);
  EXPECT_EQ(faces.size(), 3u * 5 * 5 * 6);
  EXPECT_EQ(boundary_faces(faces).size(), 6u * 25);
  EXPECT_EQ(unique_edges(mesh).size(), 3u * 5 * 6 * 6);
}

TEST(Topology, MixedBoxHasAllFourShapes) {
  BoxOptions o;
  o.shape = BoxShape::Mixed;
  o.n = 6;
  const auto counts = generate_box(o).shape_counts();
  for (CellShape s : {CellShape::Hexahedron, CellShape::Tetra, CellShape::Pyramid, CellShape::Wedge})
    EXPECT_GT(counts[static_cast<int>(s)], 0u) << shape_info(s).name;
}

TEST(Topology, SurfaceMeshFacesAreItsEdges) {
  // Two triangles sharing an edge: 5 unique edges, 4 on the boundary.
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::vector<std::int32_t> conn = {0, 1, 2, 0, 2, 3};
  const Mesh mesh(UnstructuredMesh(DataArray::external(xyz.data(), 4, 3), CellShape::Triangle,
                                   DataArray::external(conn.data(), conn.size())));
  const auto faces = unique_faces(mesh);
  EXPECT_EQ(faces.size(), 5u);
  EXPECT_EQ(boundary_faces(faces).size(), 4u);
}

TEST(Topology, NonManifoldFaceIsAnError) {
  // Three tetrahedra on one triangle.
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 1, 1, 1};
  const std::vector<std::int32_t> conn = {0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5};
  const Mesh mesh(UnstructuredMesh(DataArray::external(xyz.data(), 6, 3), CellShape::Tetra,
                                   DataArray::external(conn.data(), conn.size())));
  EXPECT_THROW(unique_faces(mesh), Error);
}

}  // namespace topology_test
}  // namespace strata::mesh
