#include "filters/slice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "filters/test_surface_facts.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace slice_test {

class SliceEveryShape : public ::testing::TestWithParam<mesh::BoxShape> {};

TEST_P(SliceEveryShape, AxisPlaneCutsTheUnitSquare) {
  mesh::BoxOptions o;
  o.shape = GetParam();
  o.n = 7;
  o.jitter = 0.2;
  Mesh input = mesh::generate_box(o);
  input.add_field({"linear", mesh::Association::Point,
                   mesh::sample_points(input, [](const Vec3d& p) { return p.x + 2 * p.y - 3 * p.z; })});
  SliceOptions s;
  s.planes = {{{0.5, 0.41, 0.5}, {0, 2, 0}}};
  const Mesh cut = slice(input, s);
  const SurfaceFacts f = facts(cut);
  EXPECT_NEAR(f.area, 1.0, 1e-6);  // a plane cuts linear cells exactly
  EXPECT_EQ(f.euler, 1);           // a disc
  // Fields are interpolated: a linear field is reproduced exactly at every vertex.
  const auto& m = std::get<mesh::UnstructuredMesh>(cut.geometry());
  const auto& linear = cut.fields().get("linear").data;
  for (std::size_t v = 0; v < m.point_count(); ++v) {
    ASSERT_NEAR(m.points().as_double(v, 1), 0.41, 1e-6);
    ASSERT_NEAR(linear.as_double(v), m.points().as_double(v, 0) + 0.82 - 3 * m.points().as_double(v, 2), 1e-5);
  }
  EXPECT_TRUE(cut.fields().find("distance", mesh::Association::Point));
  // Normals are the plane's.
  const auto& n = cut.fields().get("Normals").data;
  EXPECT_NEAR(n.as_double(0, 1), 1.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Shapes, SliceEveryShape,
                         ::testing::Values(mesh::BoxShape::Tet, mesh::BoxShape::Hex, mesh::BoxShape::Wedge,
                                           mesh::BoxShape::Pyramid, mesh::BoxShape::Mixed));

TEST(Slice, ObliquePlaneAndSeveralPlanes) {
  mesh::BoxOptions o;
  o.n = 10;
  const Mesh input = mesh::generate_box(o);
  SliceOptions s;
  // A plane through the centre with normal (1,1,0): a rectangle sqrt(2) x 1.
  s.planes = {{{0.5, 0.5, 0.5}, {1, 1, 0}}};
  EXPECT_NEAR(facts(slice(input, s)).area, std::sqrt(2.0), 1e-6);
  s.planes = {{{0.2, 0, 0}, {1, 0, 0}}, {{0, 0.7, 0}, {0, 1, 0}}, {{0, 0, 0.5}, {0, 0, -1}}};
  FilterReport report;
  const Mesh three = slice(input, s, &report);
  EXPECT_NEAR(facts(three).area, 3.0, 1e-6);
  EXPECT_EQ(report.cells_visited, 3 * input.cell_count());
}

TEST(Slice, ShellEquatorIsAnAnnulus) {
  const Mesh shell = mesh::generate_shell(16, 4, 0.5, 1.0);
  SliceOptions s;
  s.planes = {{{0, 0, 0}, {0, 0, 1}}};
  const SurfaceFacts f = facts(slice(shell, s));
  const double exact = std::numbers::pi * (1.0 - 0.25);
  EXPECT_NEAR(f.area, exact, 0.02 * exact);
  EXPECT_EQ(f.euler, 0);  // an annulus
}

TEST(Slice, CutCellsPerPlaneGiveTheSameSlices) {
  const Mesh shell = mesh::generate_shell(12, 6, 0.5, 1.0);
  SliceOptions s;
  s.planes = {{{0, 0, 0}, {0, 0, 1}}, {{0.1, 0, 0}, {1, 0, 0}}};
  s.report_cut_cells = true;
  FilterReport first;
  const Mesh full = slice(shell, s, &first);
  ASSERT_EQ(first.cut_cells.size(), 2u);
  s.cells = {first.cut_cells[0], first.cut_cells[1]};
  FilterReport again;
  const Mesh cached = slice(shell, s, &again);
  EXPECT_EQ(again.cells_visited, first.cut_cells[0].size() + first.cut_cells[1].size());
  EXPECT_LT(again.cells_visited, shell.cell_count() / 4);
  const auto& a = std::get<mesh::UnstructuredMesh>(full.geometry());
  const auto& b = std::get<mesh::UnstructuredMesh>(cached.geometry());
  EXPECT_EQ(a.connectivity().to_vector<int>(), b.connectivity().to_vector<int>());
  EXPECT_EQ(a.points().to_vector<float>(), b.points().to_vector<float>());
  EXPECT_EQ(full.fields().get("temperature").data.to_vector<float>(),
            cached.fields().get("temperature").data.to_vector<float>());
  s.cells.pop_back();  // one list for two planes
  EXPECT_THROW(slice(shell, s), Error);
}

TEST(Slice, BadPlanesAreErrors) {
  const Mesh input = mesh::generate_box({});
  SliceOptions s;
  EXPECT_THROW(slice(input, s), Error);
  s.planes = {{{0, 0, 0}, {0, 0, 0}}};
  EXPECT_THROW(slice(input, s), Error);
}

}  // namespace slice_test
}  // namespace strata::filters
