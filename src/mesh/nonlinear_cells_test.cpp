#include "mesh/nonlinear_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "mesh/cell_geometry.hpp"
#include "mesh/lagrange_cells.hpp"

namespace strata::mesh {
namespace nonlinear_cells_test {

// Node positions in VTK's parametric coordinates (vtkCell::GetParametricCoords), except the
// pyramid's apex, put over the base centre so that its mid-edge nodes are true midpoints.
std::vector<Vec3d> parametric_nodes(std::uint8_t type) {
  const std::vector<Vec3d> hex20 = {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},   {0, 0, 1},
                                    {1, 0, 1},   {1, 1, 1},   {0, 1, 1},   {0.5, 0, 0}, {1, 0.5, 0},
                                    {0.5, 1, 0}, {0, 0.5, 0}, {0.5, 0, 1}, {1, 0.5, 1}, {0.5, 1, 1},
                                    {0, 0.5, 1}, {0, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0, 1, 0.5}};
  const std::vector<Vec3d> wedge12 = {{0, 0, 0},   {1, 0, 0},     {0, 1, 0},   {0, 0, 1},   {1, 0, 1},     {0, 1, 1},
                                      {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}, {0.5, 0, 1}, {0.5, 0.5, 1}, {0, 0.5, 1}};
  const std::vector<Vec3d> quad8 = {{0, 0, 0},   {1, 0, 0},   {1, 1, 0},   {0, 1, 0},
                                    {0.5, 0, 0}, {1, 0.5, 0}, {0.5, 1, 0}, {0, 0.5, 0}};
  auto plus = [](std::vector<Vec3d> a, std::vector<Vec3d> b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  switch (type) {
    case 21:
      return {{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}};
    case 22:
      return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}};
    case 34:
      return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}, {0, 0.5, 0}, {1.0 / 3, 1.0 / 3, 0}};
    case 23:
      return quad8;
    case 28:
      return plus(quad8, {{0.5, 0.5, 0}});
    case 30:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0, 0}, {0.5, 1, 0}};
    case 24:
      return {{0, 0, 0},     {1, 0, 0},   {0, 1, 0},   {0, 0, 1},     {0.5, 0, 0},
              {0.5, 0.5, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    case 25:
      return hex20;
    case 33:
      return plus(hex20, {{0, 0.5, 0.5}, {1, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 1, 0.5}});
    case 29:
      return plus(
          hex20,
          {{0, 0.5, 0.5}, {1, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 1, 0.5}, {0.5, 0.5, 0}, {0.5, 0.5, 1}, {0.5, 0.5, 0.5}});
    case 31:
      return wedge12;
    case 26:
      return plus(wedge12, {{0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}});
    case 32:
      return plus(wedge12, {{0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0.5}, {0, 0.5, 0.5}});
    case 27:
      return {{0, 0, 0},         {1, 0, 0},         {1, 1, 0},        {0, 1, 0},   {0.5, 0.5, 1},
              {0.5, 0, 0},       {1, 0.5, 0},       {0.5, 1, 0},      {0, 0.5, 0}, {0.25, 0.25, 0.5},
              {0.75, 0.25, 0.5}, {0.75, 0.75, 0.5}, {0.25, 0.75, 0.5}};
    case 15:
    case 16: {  // a regular polygon of unit radius, counter-clockwise seen from the top
      const int n = type == 15 ? 5 : 6;
      std::vector<Vec3d> p;
      for (double z : {0.0, 1.0})
        for (int k = 0; k < n; ++k) {
          const double a = 2 * std::numbers::pi * k / n;
          p.push_back({std::cos(a), std::sin(a), z});
        }
      return p;
    }
    default:
      return {};
  }
}

// A general affine map (sheared, stretched, moved): straight-sided cells stay straight.
Vec3d affine(const Vec3d& p) {
  return {1 + 2 * p.x + 0.3 * p.y + 0.1 * p.z, 2 + 0.2 * p.x + 1.5 * p.y + 0.4 * p.z,
          3 + 0.1 * p.x + 0.2 * p.y + 1.2 * p.z};
}

double quadratic(const Vec3d& p) {
  return 1 + p.x - 2 * p.y + 3 * p.z + p.x * p.x + p.x * p.y - p.z * p.z + 0.5 * p.y * p.z;
}
double linear(const Vec3d& p) { return 1 + p.x - 2 * p.y + 3 * p.z; }

struct Resolved {
  std::vector<Vec3d> points;   // the nodes, then the added points
  std::vector<double> values;  // a field at them: the function at nodes, interpolated at added points
};

Resolved resolve(const CellSplit& split, std::span<const Vec3d> nodes, double (*f)(const Vec3d&)) {
  Resolved r{{nodes.begin(), nodes.end()}, {}};
  for (const Vec3d& p : nodes) r.values.push_back(f(p));
  for (std::size_t k = 0; k < split.added_count(); ++k) {
    Vec3d p{};
    double v = 0;
    for (auto w = split.added_begin[k]; w < split.added_begin[k + 1]; ++w) {
      p += split.weights[w] * nodes[split.nodes[w]];
      v += split.weights[w] * f(nodes[split.nodes[w]]);
    }
    r.points.push_back(p);
    r.values.push_back(v);
  }
  return r;
}

// Signed measures of the sub-cells.
std::vector<double> measures(const CellSplit& split, const Resolved& r) {
  std::vector<double> out;
  for (std::size_t c = 0; c < split.cell_count(); ++c) {
    std::vector<Vec3d> p;
    for (auto k = split.ref_begin[c]; k < split.ref_begin[c + 1]; ++k) p.push_back(r.points[split.refs[k]]);
    out.push_back(cell_measure(split.shapes[c], p));
  }
  return out;
}

double expected_measure(std::uint8_t type, std::span<const Vec3d> nodes) {
  const NonlinearType& t = *nonlinear_type(type);
  if (type == 15 || type == 16) {  // polygon area x height 1 (VTK's prisms, unlike its wedges, are positive so)
    const int n = type == 15 ? 5 : 6;
    return 0.5 * n * std::sin(2 * std::numbers::pi / n);
  }
  return cell_measure(t.corner_shape, nodes.first(static_cast<std::size_t>(vertex_count(t.corner_shape))));
}

const std::vector<std::uint8_t> kTypes = {15, 16, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34};

TEST(NonlinearCells, StraightCellsKeepTheirMeasureAndOrientationAtEveryLevel) {
  for (std::uint8_t type : kTypes) {
    for (int level : {0, 1, 2, 3}) {
      SCOPED_TRACE(::testing::Message() << "type " << int(type) << " level " << level);
      std::vector<Vec3d> nodes = parametric_nodes(type);
      ASSERT_EQ(static_cast<int>(nodes.size()), nonlinear_type(type)->nodes);
      if (type != 15 && type != 16)
        for (Vec3d& p : nodes) p = affine(p);
      CellSplit split;
      split_cell(*nonlinear_type(type), level, nodes, {}, split);
      const double expected = expected_measure(type, nodes);
      double sum = 0;
      for (double m : measures(split, resolve(split, nodes, linear))) {
        sum += m;
        EXPECT_GT(m * expected, 0) << "a sub-cell is inside out or flat";
      }
      EXPECT_NEAR(sum, expected, 1e-12 * std::abs(expected));
    }
  }
}

TEST(NonlinearCells, LevelOneSplitsAsParaViewDoes) {
  const std::map<std::uint8_t, std::size_t> cells = {{21, 2}, {22, 4},  {23, 4}, {24, 8}, {25, 8},
                                                     {26, 8}, {27, 10}, {28, 4}, {29, 8}, {30, 2},
                                                     {31, 4}, {32, 8},  {33, 8}, {34, 6}, {15, 5},
                                                     {16, 6}};
  for (const auto& [type, count] : cells) {
    CellSplit split;
    split_cell(*nonlinear_type(type), 1, parametric_nodes(type), {}, split);
    EXPECT_EQ(split.cell_count(), count) << int(type);
  }
}

TEST(NonlinearCells, AddedPointsInterpolateQuadraticFieldsExactly) {
  for (std::uint8_t type : {22, 23, 24, 25, 26, 27, 28, 29, 31, 32, 33}) {
    SCOPED_TRACE(::testing::Message() << "type " << int(type));
    std::vector<Vec3d> nodes = parametric_nodes(type);
    for (Vec3d& p : nodes) p = affine(p);
    CellSplit split;
    split_cell(*nonlinear_type(type), 1, nodes, {}, split);
    const Resolved r = resolve(split, nodes, quadratic);
    for (std::size_t k = nodes.size(); k < r.points.size(); ++k)
      EXPECT_NEAR(r.values[k], quadratic(r.points[k]), 1e-12);
  }
  for (std::uint8_t type : {15, 16}) {  // polygon centres: exact for linear fields
    CellSplit split;
    const auto nodes = parametric_nodes(type);
    split_cell(*nonlinear_type(type), 1, nodes, {}, split);
    const Resolved r = resolve(split, nodes, linear);
    for (std::size_t k = nodes.size(); k < r.points.size(); ++k) EXPECT_NEAR(r.values[k], linear(r.points[k]), 1e-12);
  }
}

TEST(NonlinearCells, AddedHexFaceCentresLieOnTheStraightFaces) {
  std::vector<Vec3d> nodes = parametric_nodes(25);
  CellSplit split;
  split_cell(*nonlinear_type(25), 1, nodes, {}, split);
  const Resolved r = resolve(split, nodes, linear);
  ASSERT_EQ(split.added_count(), 7u);  // six face centres and the centre
  const std::vector<Vec3d> expected = {{0, 0.5, 0.5}, {1, 0.5, 0.5}, {0.5, 0, 0.5},  {0.5, 1, 0.5},
                                       {0.5, 0.5, 0}, {0.5, 0.5, 1}, {0.5, 0.5, 0.5}};
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_LT(length(r.points[20 + k] - expected[k]), 1e-12) << k;
}

TEST(NonlinearCells, TetraCutsAlongItsShortestInnerDiagonal) {
  std::vector<Vec3d> nodes = parametric_nodes(24);
  nodes[3] = {0.9, 0.9, 1};  // the mid-edge nodes of edges 1-2 and 0-3 come close
  for (int k = 0; k < 6; ++k) {
    static constexpr int kEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    nodes[4 + k] = 0.5 * (nodes[kEdges[k][0]] + nodes[kEdges[k][1]]);
  }
  CellSplit split;
  split_cell(*nonlinear_type(24), 1, nodes, {}, split);
  int uses = 0;  // of the diagonal 5-7 by the inner tets
  for (std::size_t c = 4; c < 8; ++c) {
    const auto* v = split.refs.data() + split.ref_begin[c];
    uses += std::count(v, v + 4, 5) && std::count(v, v + 4, 7);
  }
  EXPECT_EQ(uses, 4);
}

// A unit cube's six faces (VTK's stream, outward), optionally reversed or with one missing.
std::vector<std::int32_t> cube_faces(bool inward, bool open = false) {
  std::vector<std::array<std::int32_t, 4>> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                    {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  if (open) faces.pop_back();
  std::vector<std::int32_t> stream = {static_cast<std::int32_t>(faces.size())};
  for (auto f : faces) {
    if (inward) std::reverse(f.begin(), f.end());
    stream.push_back(4);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  return stream;
}

const std::vector<Vec3d> kCube = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const std::vector<std::int64_t> kCubeIds = {10, 11, 12, 13, 14, 15, 16, 17};

TEST(NonlinearCells, PolyhedronBecomesPyramidsToItsCentreWhicheverWayItsFacesPoint) {
  for (bool inward : {false, true}) {
    const auto faces = cube_faces(inward);
    ASSERT_EQ(polyhedron_problem(faces, kCubeIds), "");
    CellSplit split;
    split_cell(*nonlinear_type(kVtkPolyhedron), 1, kCube, faces, split);
    EXPECT_EQ(split.cell_count(), 6u);
    double sum = 0;
    for (double m : measures(split, resolve(split, kCube, linear))) {
      EXPECT_NEAR(m, 1.0 / 6, 1e-12);
      sum += m;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(NonlinearCells, PolyhedronFacesOfMoreThanFourVerticesAreFannedFromTheirCentre) {
  // A pentagonal prism as a polyhedron: two pentagons and five quads.
  const std::vector<Vec3d> nodes = parametric_nodes(15);
  std::vector<std::int32_t> faces = {7, 5, 4, 3, 2, 1, 0, 5, 5, 6, 7, 8, 9};
  for (std::int32_t k = 0; k < 5; ++k) faces.insert(faces.end(), {4, k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k});
  const std::vector<std::int64_t> ids = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  ASSERT_EQ(polyhedron_problem(faces, ids), "");
  CellSplit split;
  split_cell(*nonlinear_type(kVtkPolyhedron), 1, nodes, faces, split);
  EXPECT_EQ(split.cell_count(), 2u * 5 + 5);  // 5 tets per pentagon, a pyramid per quad
  double sum = 0;
  for (double m : measures(split, resolve(split, nodes, linear))) sum += m;
  EXPECT_NEAR(sum, 2.5 * std::sin(2 * std::numbers::pi / 5), 1e-12);
}

TEST(NonlinearCells, OpenPolyhedraAreNamedWithTheEdgeThatIsOpen) {
  const std::string problem = polyhedron_problem(cube_faces(false, true), kCubeIds);
  EXPECT_NE(problem.find("not closed"), std::string::npos) << problem;
  EXPECT_NE(problem.find("belongs to 1 face"), std::string::npos) << problem;
  EXPECT_NE(polyhedron_problem(std::vector<std::int32_t>{4, 3, 0, 1}, kCubeIds).find("ends inside"), std::string::npos);
  EXPECT_NE(polyhedron_problem(std::vector<std::int32_t>{4, 2, 0, 1}, kCubeIds).find("3 at least"), std::string::npos);
  EXPECT_NE(polyhedron_problem(std::vector<std::int32_t>{4, 3, 0, 1, 9}, kCubeIds).find("not among"),
            std::string::npos);
}


TEST(NonlinearCells, EachLevelAboveOneHalvesTheSubCellsAgain) {
  // (cells of one type at levels 1..4: 3D 8 times more per level, 2D 4, 1D 2; the pyramid
  // has no shape functions here and stays at level 1)
  const std::map<std::uint8_t, std::size_t> growth = {{21, 2}, {22, 4}, {23, 4}, {24, 8}, {25, 8},
                                                      {26, 8}, {27, 1}, {29, 8}, {33, 8}, {34, 4}};
  for (const auto& [type, factor] : growth) {
    CellSplit split;
    split_cell(*nonlinear_type(type), 1, parametric_nodes(type), {}, split);
    std::size_t expected = split.cell_count();
    for (int level = 2; level <= kMaxSubdivision + 1; ++level) {
      split_cell(*nonlinear_type(type), level, parametric_nodes(type), {}, split);
      if (level <= kMaxSubdivision) expected *= factor;
      EXPECT_EQ(split.cell_count(), expected) << "type " << int(type) << " level " << level;
    }
  }
  // A quadratic tet at level 2: 64 tets on the 35 points of an order-4 lattice.
  CellSplit split;
  split_cell(*nonlinear_type(24), 2, parametric_nodes(24), {}, split);
  EXPECT_EQ(split.cell_count(), 64u);
  EXPECT_EQ(split.added_count() + 10, 35u);
}

TEST(NonlinearCells, PointsAddedAboveLevelOneFollowTheShapeFunctions) {
  for (std::uint8_t type : {21, 22, 23, 24, 25, 26, 28, 29, 30, 31, 32, 33, 34}) {
    SCOPED_TRACE(::testing::Message() << "type " << int(type));
    std::vector<Vec3d> nodes = parametric_nodes(type);
    for (Vec3d& p : nodes) p = affine(p);
    CellSplit split;
    split_cell(*nonlinear_type(type), 3, nodes, {}, split);
    ASSERT_EQ(split.shared.size(), split.added_count());
    const Resolved r = resolve(split, nodes, quadratic);
    for (std::size_t k = nodes.size(); k < r.points.size(); ++k) {
      double sum = 0;
      for (auto w = split.added_begin[k - nodes.size()]; w < split.added_begin[k - nodes.size() + 1]; ++w)
        sum += split.weights[w];
      EXPECT_NEAR(sum, 1, 1e-10);
      if (type != 30 && type != 31) {
        EXPECT_NEAR(r.values[k], quadratic(r.points[k]), 1e-9);
      }
    }
  }
}

// A Lagrange cell's nodes at its lattice's parametric points.
std::vector<Vec3d> lagrange_nodes(std::uint8_t type, const LagrangeDegrees& degrees) {
  std::vector<Vec3d> nodes;
  for (const LatticePoint& p : lagrange_lattice(type, degrees)) nodes.push_back(lagrange_parametric(degrees, p));
  return nodes;
}

double cubic(const Vec3d& p) { return 1 + p.x * p.x * p.x - 2 * p.x * p.y * p.y + p.z * p.z * p.z + p.x * p.y * p.z; }

TEST(NonlinearCells, LagrangeCellsSplitIntoTheLinearCellsOfTheirLattice) {
  struct Case {
    std::uint8_t type;
    LagrangeDegrees degrees;
    std::size_t cells;  // at level 1
    int growth;         // per level above
  };
  const std::vector<Case> cases = {
      {kVtkLagrangeCurve, {3, 0, 0}, 3, 2},           {kVtkLagrangeTriangle, {3, 3, 0}, 9, 4},
      {kVtkLagrangeQuadrilateral, {3, 2, 0}, 6, 4},   {kVtkLagrangeTetra, {3, 3, 3}, 27, 8},
      {kVtkLagrangeTetra, {4, 4, 4}, 64, 8},          {kVtkLagrangeHexahedron, {2, 3, 4}, 24, 8},
      {kVtkLagrangeHexahedron, {3, 3, 3}, 27, 8},     {kVtkLagrangeWedge, {3, 3, 2}, 18, 8},
      {kVtkLagrangeWedge, {2, 2, 2}, 8, 8},
  };
  for (const Case& c : cases) {
    for (int level : {0, 1, 2}) {
      SCOPED_TRACE(::testing::Message() << "type " << int(c.type) << " level " << level);
      std::vector<Vec3d> nodes = lagrange_nodes(c.type, c.degrees);
      for (Vec3d& p : nodes) p = affine(p);
      CellSplit split;
      split_cell(*nonlinear_type(c.type), level, nodes, {}, split, c.degrees);
      EXPECT_EQ(split.cell_count(), level == 0 ? 1 : level == 1 ? c.cells : c.cells * c.growth);
      if (level == 1) {
        EXPECT_EQ(split.added_count(), 0u);  // on its own nodes
      }
      const CellShape corner = nonlinear_type(c.type)->corner_shape;
      const double expected =
          cell_measure(corner, std::span<const Vec3d>(nodes).first(static_cast<std::size_t>(vertex_count(corner))));
      const Resolved r = resolve(split, nodes, cubic);
      double sum = 0;
      for (double m : measures(split, r)) {
        sum += m;
        EXPECT_GT(m * expected, 0) << "a sub-cell is inside out or flat";
      }
      EXPECT_NEAR(sum, expected, 1e-9 * std::abs(expected));
      // Order 3 and up reproduce a cubic field (in the affine image's coordinates too,
      // which are affine in the parametric ones).
      if (c.degrees[0] >= 3 && (c.type == kVtkLagrangeTetra || c.type == kVtkLagrangeTriangle)) {
        for (std::size_t k = nodes.size(); k < r.points.size(); ++k) EXPECT_NEAR(r.values[k], cubic(r.points[k]), 1e-9);
      }
    }
  }
}

}  // namespace nonlinear_cells_test
}  // namespace strata::mesh
