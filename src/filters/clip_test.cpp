#include "filters/clip.hpp"

#include <gtest/gtest.h>

#include "filters/boundary.hpp"
#include "filters/test_surface_facts.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace clip_test {

Mesh box(mesh::BoxShape shape, int n = 6, double jitter = 0.2) {
  mesh::BoxOptions o;
  o.shape = shape;
  o.n = n;
  o.jitter = jitter;
  return mesh::generate_box(o);
}

// Volume enclosed by a closed, outward triangle surface (divergence theorem).
double enclosed_volume(const Mesh& surface) {
  double six = 0;
  mesh::visit_cells(surface, [&](const auto& s) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < s.cell_count(); ++c) {
      s.get(c, ids);
      six += dot(s.point(ids.ids[0]), cross(s.point(ids.ids[1]), s.point(ids.ids[2])));
    }
  });
  return six / 6;
}

double total_measure(const Mesh& cells) {
  double sum = 0;
  mesh::for_each_cell(
      cells,
      [&](std::size_t, const mesh::Cell& cell) {
        const double m = mesh::cell_measure(cell.shape, cell.coordinates());
        EXPECT_GT(m, 0) << "piece of shape " << static_cast<int>(cell.shape) << " is inverted or flat";
        sum += m;
      },
      std::numeric_limits<std::size_t>::max());  // one chunk: the sum is serial
  return sum;
}

ClipOptions planes(std::vector<Plane> p, ClipOptions::Mode mode = ClipOptions::Exact, bool inside_out = false) {
  ClipOptions o;
  o.planes = std::move(p);
  o.mode = mode;
  o.inside_out = inside_out;
  return o;
}

const Plane kX{{0.37, 0, 0}, {1, 0, 0}};
const Plane kY{{0, 0.21, 0}, {0, 2, 0}};  // normals need not be unit length

struct ShapeCase {
  mesh::BoxShape shape;
  const char* name;
};

class ClipEveryShape : public ::testing::TestWithParam<ShapeCase> {};

TEST_P(ClipEveryShape, OnePlaneGivesTheClosedClippedBox) {
  const Mesh input = box(GetParam().shape);
  const Mesh surface = clip(input, planes({kX}));
  const SurfaceFacts f = facts(surface);
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);
  EXPECT_NEAR(f.area, 2 * 0.63 * 2 + 2 * 1.0, 1e-5);  // [0.37, 1] x [0, 1] x [0, 1]
  EXPECT_NEAR(enclosed_volume(surface), 0.63, 1e-5);
  EXPECT_GT(f.normal_alignment, 0.0);
}

TEST_P(ClipEveryShape, TwoPlanesAndTheirComplement) {
  const Mesh input = box(GetParam().shape);
  const double a = 0.63, b = 0.79;  // the kept box is [0.37, 1] x [0.21, 1] x [0, 1]
  const Mesh kept = clip(input, planes({kX, kY}));
  const SurfaceFacts f = facts(kept);
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);
  EXPECT_NEAR(f.area, 2 * (a * b + a + b), 1e-5);
  EXPECT_NEAR(enclosed_volume(kept), a * b, 1e-5);

  const Mesh rest = clip(input, planes({kX, kY}, ClipOptions::Exact, true));
  const SurfaceFacts g = facts(rest);
  EXPECT_TRUE(g.watertight);
  EXPECT_EQ(g.euler, 2);
  EXPECT_NEAR(g.area, 6 - 2 * a * b, 1e-5);  // the cube, less the two faces of the corner box
  EXPECT_NEAR(enclosed_volume(rest), 1 - a * b, 1e-5);
}

TEST_P(ClipEveryShape, ElementModeKeepsTheCellsWhoseCentroidIsKept) {
  const Mesh input = box(GetParam().shape);
  std::size_t expected = 0;
  mesh::for_each_cell(
      input,
      [&](std::size_t, const mesh::Cell& cell) {
        expected += kX.distance(mesh::cell_centroid(cell.shape, cell.coordinates())) >= 0;
      },
      std::numeric_limits<std::size_t>::max());
  const Mesh cells = clip_cells(input, planes({kX}, ClipOptions::Element));
  EXPECT_EQ(cells.cell_count(), expected);
  EXPECT_EQ(cells.fields().get("gauss").data.size(), cells.point_count());
  const SurfaceFacts f = facts(clip(input, planes({kX}, ClipOptions::Element)));
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);
  const Mesh complement = clip_cells(input, planes({kX}, ClipOptions::Element, true));
  EXPECT_EQ(complement.cell_count(), input.cell_count() - expected);
}

TEST_P(ClipEveryShape, ExactCellsFillTheKeptRegion) {
  const Mesh input = box(GetParam().shape, 5, 0.0);  // planar faces: cell volumes are exact
  const Mesh cells = clip_cells(input, planes({kX, kY}));
  EXPECT_NEAR(total_measure(cells), 0.63 * 0.79, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ClipEveryShape,
                         ::testing::Values(ShapeCase{mesh::BoxShape::Tet, "tet"}, ShapeCase{mesh::BoxShape::Hex, "hex"},
                                           ShapeCase{mesh::BoxShape::Wedge, "wedge"},
                                           ShapeCase{mesh::BoxShape::Pyramid, "pyramid"},
                                           ShapeCase{mesh::BoxShape::Mixed, "mixed"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Clip, PlaneThroughMeshPointsLeavesNoSlivers) {
  const Mesh input = box(mesh::BoxShape::Hex, 4, 0.0);
  const Plane half{{0.5, 0, 0}, {1, 0, 0}};
  const SurfaceFacts exact = facts(clip(input, planes({half})));
  const SurfaceFacts element = facts(clip(input, planes({half}, ClipOptions::Element)));
  EXPECT_TRUE(exact.watertight);
  EXPECT_NEAR(exact.area, 4.0, 1e-6);
  // The plane runs along cell faces: exactly the element clip, no extra points or triangles.
  EXPECT_EQ(exact.vertices, element.vertices);
  EXPECT_EQ(exact.triangles, element.triangles);
}

TEST(Clip, FieldsAreInterpolatedOnTheCap) {
  Mesh input = box(mesh::BoxShape::Mixed, 6);
  input.add_field({"x", mesh::Association::Point, mesh::sample_points(input, [](const Vec3d& p) { return p.x; })});
  const Mesh cells = clip_cells(input, planes({kX}));
  const auto [lo, hi] = mesh::value_range(cells.fields().get("x").data, 0);
  EXPECT_NEAR(lo, 0.37, 1e-6);
  EXPECT_NEAR(hi, 1.0, 1e-6);
}

TEST(Clip, CellFieldsFollowTheirCells) {
  const Mesh spheres = mesh::generate_spheres(8);
  const Mesh surface = clip(spheres, planes({{{0.5, 0.5, 0.5}, {1, 1, 0}}}));
  EXPECT_EQ(surface.fields().get("material").data.size(), surface.cell_count());
  EXPECT_TRUE(facts(surface).watertight);
}

TEST(Clip, UniformAndShellGrids) {
  const Mesh grid(mesh::UniformGrid({0, 0, 0}, {0.25, 0.25, 0.25}, {5, 5, 5}));
  const Mesh clipped = clip(grid, planes({{{0.3, 0.6, 0.1}, {1, 2, 3}}}));
  EXPECT_TRUE(facts(clipped).watertight);
  EXPECT_EQ(facts(clipped).euler, 2);

  const Mesh shell = mesh::generate_shell(6, 3, 0.5, 1.0);
  const Mesh half = clip(shell, planes({{{0, 0, 0}, {0, 0, 1}}}));
  const SurfaceFacts f = facts(half);
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);  // half a shell is a ball
  const Mesh other = clip(shell, planes({{{0, 0, 0}, {0, 0, 1}}}, ClipOptions::Exact, true));
  const double whole = enclosed_volume(clip(shell, planes({{{0, 0, -2}, {0, 0, 1}}})));
  EXPECT_NEAR(enclosed_volume(half) + enclosed_volume(other), whole, 1e-5);
  EXPECT_NEAR(enclosed_volume(half), whole / 2, 1e-3 * whole);
}

TEST(Clip, SurfaceMeshIsClippedAsItIs) {
  const Mesh surface = boundary(box(mesh::BoxShape::Tet, 4));
  const Mesh clipped = clip(surface, planes({kX}));
  EXPECT_NEAR(facts(clipped).area, 4.52 - 1.0, 1e-5);  // the open box: no cap on a surface
}

TEST(Clip, Octahedron) {
  const auto& ref = mesh::shape_info(mesh::CellShape::Octahedron).parametric;  // |x| + |y| + |z| <= 1
  std::vector<float> xyz;
  for (const Vec3d& p : ref) xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
  const std::vector<std::int32_t> conn = {0, 1, 2, 3, 4, 5};
  const Mesh octahedron(mesh::UnstructuredMesh(DataArray::external(xyz.data(), 6, 3), mesh::CellShape::Octahedron,
                                               DataArray::external(conn.data(), conn.size())));
  const Mesh top = clip(octahedron, planes({{{0, 0, 0.3}, {0, 0, 1}}}));
  const SurfaceFacts f = facts(top);
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);
  const double s = 0.7;  // the part above z = 0.3 is the top pyramid scaled by 0.7
  EXPECT_NEAR(enclosed_volume(top), 2.0 / 3 * s * s * s, 1e-6);
  EXPECT_NEAR(f.area, 2 * s * s + 2 * std::sqrt(3.0) * s * s, 1e-6);  // the square cap and four triangles
}

TEST(Clip, SurfaceLineAndVertexCells) {
  // A unit square, a unit line along x and two vertices, clipped at x >= 0.5.
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.2f, 0, 0, 0.8f, 0, 0};
  const std::vector<std::uint8_t> shapes = {9, 3, 1, 1};
  const std::vector<std::int32_t> offsets = {0, 4, 6, 7, 8};
  const std::vector<std::int32_t> conn = {0, 1, 2, 3, 0, 1, 4, 5};
  const Mesh mixed(mesh::UnstructuredMesh(
      DataArray::external(xyz.data(), 6, 3), DataArray::external(shapes.data(), shapes.size()),
      DataArray::external(offsets.data(), offsets.size()), DataArray::external(conn.data(), conn.size())));
  const Mesh kept = clip_cells(mixed, planes({{{0.5, 0, 0}, {1, 0, 0}}}));
  double area = 0, length = 0;
  std::size_t vertices = 0;
  mesh::for_each_cell(
      kept,
      [&](std::size_t, const mesh::Cell& cell) {
        const double m = mesh::cell_measure(cell.shape, cell.coordinates());
        const int dimension = mesh::shape_info(cell.shape).dimension;
        (dimension == 2 ? area : length) += dimension > 0 ? m : 0;
        vertices += dimension == 0;
      },
      std::numeric_limits<std::size_t>::max());
  EXPECT_NEAR(area, 0.5, 1e-7);
  EXPECT_NEAR(length, 0.5, 1e-7);
  EXPECT_EQ(vertices, 1u);
}

TEST(Clip, SameResultWhateverTheThreadCount) {
  const Mesh input = box(mesh::BoxShape::Mixed, 10);
  const Mesh parallel = clip(input, planes({kX, kY}));
  Mesh serial;
  {
    ThreadLimit one(1);
    serial = clip(input, planes({kX, kY}));
  }
  const auto& a = std::get<mesh::UnstructuredMesh>(parallel.geometry());
  const auto& b = std::get<mesh::UnstructuredMesh>(serial.geometry());
  EXPECT_EQ(a.connectivity().to_vector<int>(), b.connectivity().to_vector<int>());
  EXPECT_EQ(a.points().to_vector<float>(), b.points().to_vector<float>());
}

TEST(Clip, BadInput) {
  const Mesh input = box(mesh::BoxShape::Tet, 2);
  try {
    clip(input, ClipOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no planes"), std::string::npos) << e.what();
  }
  try {
    clip(input, planes({{{0, 0, 0}, {0, 0, 0}}}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("zero length"), std::string::npos) << e.what();
  }
}

}  // namespace clip_test
}  // namespace strata::filters
