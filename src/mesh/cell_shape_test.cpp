#include "mesh/cell_shape.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "mesh/cell_geometry.hpp"

namespace strata::mesh {
namespace cell_shape_test {

// Reference cells in world space with positive volume under VTK's ordering.
std::vector<Vec3d> reference_points(CellShape shape) {
  const ShapeInfo& info = shape_info(shape);
  std::vector<Vec3d> p(info.parametric.begin(), info.parametric.begin() + info.vertex_count);
  if (shape == CellShape::Wedge) {  // VTK's wedge is the mirror image of its parametric cell
    for (auto& q : p) std::swap(q.x, q.y);
  }
  return p;
}

double expected_measure(CellShape shape) {
  switch (shape) {
    case CellShape::Vertex: return 0;
    case CellShape::Line: return 1;
    case CellShape::Triangle: return 0.5;
    case CellShape::Quad: return 1;
    case CellShape::Tetra: return 1.0 / 6;
    case CellShape::Hexahedron: return 1;
    case CellShape::Wedge: return 0.5;
    case CellShape::Pyramid: return 1.0 / 3;
    case CellShape::Octahedron: return 4.0 / 3;
  }
  return -1;
}

class EveryShape : public ::testing::TestWithParam<CellShape> {};

TEST_P(EveryShape, MeasureOfReferenceCell) {
  const auto p = reference_points(GetParam());
  EXPECT_NEAR(cell_measure(GetParam(), p), expected_measure(GetParam()), 1e-12) << shape_info(GetParam()).name;
}

TEST_P(EveryShape, WeightsAreAPartitionOfUnityAndInterpolateVertices) {
  const ShapeInfo& info = shape_info(GetParam());
  double w[kMaxCellVertices];
  for (int v = 0; v < info.vertex_count; ++v) {
    interpolation_weights(GetParam(), info.parametric[v], w);
    for (int k = 0; k < info.vertex_count; ++k) EXPECT_NEAR(w[k], k == v ? 1.0 : 0.0, 1e-12) << info.name << " " << v;
  }
  interpolation_weights(GetParam(), parametric_center(GetParam()), w);
  double sum = 0;
  for (int k = 0; k < info.vertex_count; ++k) {
    EXPECT_GE(w[k], 0.0);
    sum += w[k];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST_P(EveryShape, FacesAreClosedAndConsistentlyOriented) {
  const ShapeInfo& info = shape_info(GetParam());
  if (info.dimension < 3) GTEST_SKIP();
  // Every edge is used by exactly two faces, once in each direction.
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < info.face_count; ++f) {
    const auto& face = info.faces[f];
    for (int k = 0; k < face.count; ++k) ++directed[{face.vertices[k], face.vertices[(k + 1) % face.count]}];
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << info.name;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << info.name;
  }
  EXPECT_EQ(static_cast<int>(directed.size()), 2 * info.edge_count);
  // Euler: V - E + F = 2 for a closed polyhedron.
  EXPECT_EQ(info.vertex_count - info.edge_count + info.face_count, 2) << info.name;
  // Outward: each face normal points away from the centroid.
  const auto p = reference_points(GetParam());
  const Vec3d c = cell_centroid(GetParam(), p);
  for (int f = 0; f < info.face_count; ++f) {
    const auto& face = info.faces[f];
    const Vec3d n = cross(p[face.vertices[1]] - p[face.vertices[0]], p[face.vertices[2]] - p[face.vertices[0]]);
    EXPECT_GT(dot(n, p[face.vertices[0]] - c), 0) << info.name << " face " << f;
  }
}

TEST_P(EveryShape, EdgesAreUnique) {
  const ShapeInfo& info = shape_info(GetParam());
  std::set<std::pair<int, int>> edges;
  for (int e = 0; e < info.edge_count; ++e)
    edges.insert({std::min(info.edges[e][0], info.edges[e][1]), std::max(info.edges[e][0], info.edges[e][1])});
  EXPECT_EQ(static_cast<int>(edges.size()), info.edge_count);
}

INSTANTIATE_TEST_SUITE_P(Shapes, EveryShape, ::testing::ValuesIn(all_shapes()),
                         [](const auto& param) { return std::string(shape_info(param.param).name); });

TEST(CellShape, NamesAndCodes) {
  EXPECT_EQ(shape_from_name("wedge"), CellShape::Wedge);
  EXPECT_FALSE(shape_from_name("polyhedron"));
  EXPECT_TRUE(is_valid_shape(12));
  EXPECT_FALSE(is_valid_shape(42));
  EXPECT_EQ(static_cast<int>(CellShape::Tetra), 10);  // VTK_TETRA
}

TEST(CellShape, OctahedronTetrahedraFillIt) {
  const auto p = reference_points(CellShape::Octahedron);
  double total = 0;
  for (const auto& t : octahedron_tetrahedra) {
    const double v = tet_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    EXPECT_GT(v, 0);
    total += v;
  }
  EXPECT_NEAR(total, 4.0 / 3, 1e-12);
}

TEST(CellGeometry, HexWithTwistedFacesHasExactTrilinearVolume) {
  // Move one corner: faces become bilinear (non-planar); the volume of the trilinear cell
  // is the integral of det J, computed here with 2x2x2 Gauss points (exact for trilinear).
  auto p = reference_points(CellShape::Hexahedron);
  p[6] = {1.3, 1.2, 1.4};
  double gauss = 0;
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  for (double r : g)
    for (double s : g)
      for (double t : g) {
        const double h = 1e-6;
        auto at = [&](double a, double b, double c) { return parametric_to_world(CellShape::Hexahedron, p, {a, b, c}); };
        const Vec3d dr = (at(r + h, s, t) - at(r - h, s, t)) / (2 * h);
        const Vec3d ds = (at(r, s + h, t) - at(r, s - h, t)) / (2 * h);
        const Vec3d dt = (at(r, s, t + h) - at(r, s, t - h)) / (2 * h);
        gauss += dot(cross(dr, ds), dt) / 8;
      }
  EXPECT_NEAR(cell_measure(CellShape::Hexahedron, p), gauss, 1e-8);
}

}  // namespace cell_shape_test
}  // namespace strata::mesh
