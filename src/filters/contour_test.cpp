#include "filters/contour.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"
#include "filters/test_surface_facts.hpp"

namespace strata::filters {
namespace contour_test {

using mesh::Mesh;

Mesh box(mesh::BoxShape shape, int n, double jitter = 0.2) {
  mesh::BoxOptions o;
  o.shape = shape;
  o.n = n;
  o.jitter = jitter;
  return mesh::generate_box(o);
}

struct ShapeCase {
  mesh::BoxShape shape;
  const char* name;
};

class ContourEveryShape : public ::testing::TestWithParam<ShapeCase> {};

TEST_P(ContourEveryShape, SphereIsWatertightWithTheRightArea) {
  const Mesh input = box(GetParam().shape, 24);
  ContourOptions o;
  o.field = "distance";
  o.values = {0.3};
  const Mesh surface = contour(input, o);
  const SurfaceFacts f = facts(surface);
  EXPECT_TRUE(f.watertight) << GetParam().name;
  EXPECT_EQ(f.euler, 2) << GetParam().name;
  EXPECT_NEAR(f.area, 4 * std::numbers::pi * 0.09, 0.01 * 4 * std::numbers::pi * 0.09) << GetParam().name;
  EXPECT_GT(f.normal_alignment, 0.5) << "normals disagree with the winding";
  // Normals point to increasing distance: outwards.
  const auto& m = std::get<mesh::UnstructuredMesh>(surface.geometry());
  const auto& normals = surface.fields().get("Normals").data;
  for (std::size_t v = 0; v < m.point_count(); v += 7) {
    const Vec3d p{m.points().as_double(v, 0) - 0.5, m.points().as_double(v, 1) - 0.5, m.points().as_double(v, 2) - 0.5};
    ASSERT_GT(p.x * normals.as_double(v, 0) + p.y * normals.as_double(v, 1) + p.z * normals.as_double(v, 2), 0);
  }
  // The contoured field is carried, and equals the isovalue on the surface.
  const auto [lo, hi] = mesh::value_range(surface.fields().get("distance").data, 0);
  EXPECT_NEAR(lo, 0.3, 1e-5);
  EXPECT_NEAR(hi, 0.3, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ContourEveryShape,
                         ::testing::Values(ShapeCase{mesh::BoxShape::Tet, "tet"}, ShapeCase{mesh::BoxShape::Hex, "hex"},
                                           ShapeCase{mesh::BoxShape::Wedge, "wedge"},
                                           ShapeCase{mesh::BoxShape::Pyramid, "pyramid"},
                                           ShapeCase{mesh::BoxShape::Mixed, "mixed"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Contour, ShellGridSphereAndTwoValuesInOnePass) {
  Mesh shell(mesh::ShellGrid(12, 6, 0.5, 1.0));
  shell.add_field({"radius", mesh::Association::Point, mesh::sample_points(shell, [](const Vec3d& p) { return length(p); })});
  ContourOptions o;
  o.field = "radius";
  o.values = {0.62, 0.88};
  const SurfaceFacts f = facts(contour(shell, o));
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 4);  // two spheres
  const double exact = 4 * std::numbers::pi * (0.62 * 0.62 + 0.88 * 0.88);
  EXPECT_NEAR(f.area, exact, 0.02 * exact);  // polyhedral shell: a little less than the spheres
}

TEST(Contour, UniformGrid) {
  Mesh grid(mesh::UniformGrid({0, 0, 0}, {0.05, 0.05, 0.05}, {21, 21, 21}));
  grid.add_field({"d", mesh::Association::Point, mesh::sample_points(grid, [](const Vec3d& p) {
                    return mesh::distance_field(p);
                  })});
  ContourOptions o;
  o.field = "d";
  o.values = {0.35};
  const SurfaceFacts f = facts(contour(grid, o));
  EXPECT_TRUE(f.watertight);
  EXPECT_EQ(f.euler, 2);
  EXPECT_NEAR(f.area, 4 * std::numbers::pi * 0.35 * 0.35, 0.01 * 4 * std::numbers::pi * 0.35 * 0.35);
}

TEST(Contour, ValuesOutsideTheRangeWarnAndGiveNothing) {
  ContourOptions o;
  o.field = "gauss";
  o.values = {5.0};
  FilterReport report;
  const Mesh out = contour(box(mesh::BoxShape::Tet, 4), o, &report);
  EXPECT_EQ(out.cell_count(), 0u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("outside the range"), std::string::npos);
}

TEST(Contour, MissingFieldListsTheFieldsPresent) {
  ContourOptions o;
  o.field = "pressure";
  o.values = {1};
  try {
    contour(box(mesh::BoxShape::Tet, 2), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gauss (point)"), std::string::npos) << e.what();
  }
}

TEST(Contour, SameTrianglesWhateverTheThreadCount) {
  const Mesh input = box(mesh::BoxShape::Mixed, 20);
  ContourOptions o;
  o.field = "gauss";
  o.values = {0.3, 0.6};
  const Mesh parallel = contour(input, o);
  Mesh serial;
  {
    ThreadLimit one(1);
    serial = contour(input, o);
  }
  const auto& a = std::get<mesh::UnstructuredMesh>(parallel.geometry());
  const auto& b = std::get<mesh::UnstructuredMesh>(serial.geometry());
  ASSERT_EQ(a.connectivity().size(), b.connectivity().size());
  EXPECT_EQ(a.connectivity().to_vector<int>(), b.connectivity().to_vector<int>());
  EXPECT_EQ(a.points().to_vector<float>(), b.points().to_vector<float>());
}

void expect_same_surface(const Mesh& a, const Mesh& b) {
  const auto& ma = std::get<mesh::UnstructuredMesh>(a.geometry());
  const auto& mb = std::get<mesh::UnstructuredMesh>(b.geometry());
  EXPECT_EQ(ma.connectivity().to_vector<int>(), mb.connectivity().to_vector<int>());
  EXPECT_EQ(ma.points().to_vector<float>(), mb.points().to_vector<float>());
  ASSERT_EQ(a.fields().all().size(), b.fields().all().size());
  for (const auto& f : a.fields().all())
    EXPECT_EQ(f.data.to_vector<double>(), b.fields().get(f.name).data.to_vector<double>()) << f.name;
}

TEST(Contour, CutCellsOfOneRunGiveTheNextTheSameSurface) {
  // What a Session does between steps: the cells a contour crossed, given back while the
  // field keeps its values, are all the next contour visits.
  for (const Mesh& input : {box(mesh::BoxShape::Mixed, 16), mesh::generate_shell(12, 6, 0.5, 1.0)}) {
    ContourOptions o;
    o.field = input.fields().find("gauss") ? "gauss" : "radius";
    o.values = {0.62, 0.8};
    o.report_cut_cells = true;
    FilterReport first;
    const Mesh full = contour(input, o, &first);
    ASSERT_EQ(first.cut_cells.size(), 1u);
    const std::vector<std::uint32_t> cut = first.cut_cells[0];
    ASSERT_FALSE(cut.empty());
    EXPECT_LT(cut.size(), input.cell_count() / 2);
    EXPECT_TRUE(std::is_sorted(cut.begin(), cut.end()));
    EXPECT_EQ(first.cells_visited, input.cell_count());

    o.cells = std::span<const std::uint32_t>(cut);
    FilterReport again;
    expect_same_surface(full, contour(input, o, &again));
    EXPECT_EQ(again.cells_visited, cut.size());
    EXPECT_EQ(again.cut_cells.at(0), cut);
    // Every listed cell counts: without one of them the surface has a hole.
    const std::vector<std::uint32_t> fewer(cut.begin() + 1, cut.end());
    o.cells = std::span<const std::uint32_t>(fewer);
    const Mesh holed = contour(input, o);
    EXPECT_LT(holed.cell_count(), full.cell_count());
  }
}

}  // namespace contour_test
}  // namespace strata::filters
