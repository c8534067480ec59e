#include "mesh/lagrange_cells.hpp"

#include <gtest/gtest.h>

#include <set>

#include "mesh/cell_interpolation.hpp"

namespace strata::mesh {
namespace lagrange_cells_test {

struct Case {
  std::uint8_t type;
  LagrangeDegrees degrees;
};

const std::vector<Case> kCases = {
    {kVtkLagrangeCurve, {1, 0, 0}},         {kVtkLagrangeCurve, {4, 0, 0}},          {kVtkLagrangeTriangle, {1, 1, 0}},
    {kVtkLagrangeTriangle, {5, 5, 0}},      {kVtkLagrangeQuadrilateral, {3, 2, 0}}, {kVtkLagrangeTetra, {1, 1, 1}},
    {kVtkLagrangeTetra, {6, 6, 6}},         {kVtkLagrangeHexahedron, {2, 3, 4}},    {kVtkLagrangeHexahedron, {1, 1, 1}},
    {kVtkLagrangeWedge, {4, 4, 3}},         {kVtkLagrangeWedge, {1, 1, 1}},
};

bool inside(std::uint8_t type, const LagrangeDegrees& d, const LatticePoint& p) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < 0 || p[a] > d[a]) return false;
  if (type == kVtkLagrangeTriangle || type == kVtkLagrangeWedge) return p[0] + p[1] <= d[0];
  if (type == kVtkLagrangeTetra) return p[0] + p[1] + p[2] <= d[0];
  return true;
}

TEST(LagrangeCells, EveryLatticePointIsOneNodeAndTheVerticesComeFirst) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(::testing::Message() << "type " << int(c.type) << " degree " << c.degrees[0]);
    const auto lattice = lagrange_lattice(c.type, c.degrees);
    ASSERT_EQ(static_cast<std::int64_t>(lattice.size()), lagrange_node_count(c.type, c.degrees));
    const std::set<LatticePoint> distinct(lattice.begin(), lattice.end());
    EXPECT_EQ(distinct.size(), lattice.size());
    for (const LatticePoint& p : lattice) EXPECT_TRUE(inside(c.type, c.degrees, p));
    // The vertices, as the linear cell's parametric coordinates.
    const CellShape shape = c.type == kVtkLagrangeCurve          ? CellShape::Line
                            : c.type == kVtkLagrangeTriangle      ? CellShape::Triangle
                            : c.type == kVtkLagrangeQuadrilateral ? CellShape::Quad
                            : c.type == kVtkLagrangeTetra         ? CellShape::Tetra
                            : c.type == kVtkLagrangeHexahedron    ? CellShape::Hexahedron
                                                                  : CellShape::Wedge;
    for (int v = 0; v < vertex_count(shape); ++v) {
      const Vec3d p = lagrange_parametric(c.degrees, lattice[static_cast<std::size_t>(v)]);
      EXPECT_LT(length(p - shape_info(shape).parametric[static_cast<std::size_t>(v)]), 1e-12) << "vertex " << v;
    }
  }
}

// Nodes in VTK 9.1's order (vtkLagrange*::GetParametricCoords, times the order).
TEST(LagrangeCells, NodesComeInVtksOrder) {
  const auto tetra = lagrange_lattice(kVtkLagrangeTetra, {3, 3, 3});
  const std::vector<LatticePoint> tetra_tail = {{1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {1, 1, 0}};  // its 4 face points
  EXPECT_EQ(std::vector<LatticePoint>(tetra.begin() + 16, tetra.end()), tetra_tail);
  EXPECT_EQ(tetra[6], (LatticePoint{2, 1, 0}));   // edge 1-2 from vertex 1
  EXPECT_EQ(tetra[13], (LatticePoint{1, 0, 2}));  // edge 1-3 from vertex 1
  const auto tetra4 = lagrange_lattice(kVtkLagrangeTetra, {4, 4, 4});
  // face (2, 3, 1)'s three points, as a triangle on those vertices, then the centre
  EXPECT_EQ(tetra4[25], (LatticePoint{1, 2, 1}));
  EXPECT_EQ(tetra4[26], (LatticePoint{1, 1, 2}));
  EXPECT_EQ(tetra4[27], (LatticePoint{2, 1, 1}));
  EXPECT_EQ(tetra4.back(), (LatticePoint{1, 1, 1}));
  const auto hex = lagrange_lattice(kVtkLagrangeHexahedron, {2, 2, 2});
  // vertical edges (0,4), (1,5), (2,6), (3,7); then faces -i, +i, -j, +j, -k, +k; centre
  const std::vector<LatticePoint> hex_tail = {{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}, {0, 1, 1}, {2, 1, 1},
                                              {1, 0, 1}, {1, 2, 1}, {1, 1, 0}, {1, 1, 2}, {1, 1, 1}};
  EXPECT_EQ(std::vector<LatticePoint>(hex.begin() + 16, hex.end()), hex_tail);
  const auto wedge = lagrange_lattice(kVtkLagrangeWedge, {3, 3, 3});
  // the quad face i = 0 runs from vertex 2 to vertex 0
  EXPECT_EQ(wedge[34], (LatticePoint{0, 2, 1}));
  EXPECT_EQ(wedge[35], (LatticePoint{0, 1, 1}));
  const auto quad = lagrange_lattice(kVtkLagrangeQuadrilateral, {3, 3, 0});
  EXPECT_EQ(quad[8], (LatticePoint{1, 3, 0}));  // edge 2 along +i
  EXPECT_EQ(quad[10], (LatticePoint{0, 1, 0}));
}

TEST(LagrangeCells, ShapeFunctionsAreOneAtTheirNodeAndSumToOne) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(::testing::Message() << "type " << int(c.type) << " degree " << c.degrees[0]);
    const CellInterpolation* interpolation = CellInterpolation::of(c.type, c.degrees);
    ASSERT_NE(interpolation, nullptr);
    const auto nodes = interpolation->nodes();
    std::vector<double> w(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      interpolation->weights(nodes[k], w);
      for (std::size_t j = 0; j < nodes.size(); ++j) EXPECT_NEAR(w[j], j == k ? 1 : 0, 1e-9);
    }
    interpolation->weights({0.15, 0.2, 0.3}, w);
    double sum = 0;
    for (double v : w) sum += v;
    EXPECT_NEAR(sum, 1, 1e-9);
  }
}

TEST(LagrangeCells, DegreesComeFromTheCountOrTheFile) {
  LagrangeDegrees d{};
  EXPECT_EQ(lagrange_degrees(kVtkLagrangeHexahedron, 64, nullptr, d), "");
  EXPECT_EQ(d, (LagrangeDegrees{3, 3, 3}));
  EXPECT_EQ(lagrange_degrees(kVtkLagrangeTetra, 35, nullptr, d), "");
  EXPECT_EQ(d[0], 4);
  EXPECT_EQ(lagrange_degrees(kVtkLagrangeWedge, 40, nullptr, d), "");
  EXPECT_EQ(d, (LagrangeDegrees{3, 3, 3}));
  const double given[3] = {2, 3, 1};
  EXPECT_EQ(lagrange_degrees(kVtkLagrangeHexahedron, 24, given, d), "");
  EXPECT_EQ(d, (LagrangeDegrees{2, 3, 1}));
  EXPECT_NE(lagrange_degrees(kVtkLagrangeHexahedron, 26, nullptr, d).find("it has 26 points, which no order gives"),
            std::string::npos);
  EXPECT_NE(lagrange_degrees(kVtkLagrangeHexahedron, 27, given, d).find("HigherOrderDegrees (2, 3, 1) make"),
            std::string::npos);
  const double zero[3] = {0, 2, 2};
  EXPECT_NE(lagrange_degrees(kVtkLagrangeQuadrilateral, 3, zero, d).find("whole degrees of 1 or more"),
            std::string::npos);
  EXPECT_NE(lagrange_degrees(kVtkLagrangeTriangle, 7, nullptr, d).find("no order gives"), std::string::npos);
  const double uneven[3] = {2, 3, 1};
  EXPECT_NE(lagrange_degrees(kVtkLagrangeWedge, 12, uneven, d).find("a Lagrange wedge's triangles have one order"),
            std::string::npos);
}

}  // namespace lagrange_cells_test
}  // namespace strata::mesh
