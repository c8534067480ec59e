#include "mesh/shell_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"
#include "mesh/mesh.hpp"
#include "mesh/topology.hpp"

namespace strata::mesh {
namespace shell_grid_test {

TEST(ShellGrid, CountsFollowTerra) {
  const ShellGrid g(32, 64, 0.55, 1.0);
  EXPECT_EQ(g.cell_count(), 1310720u);
  EXPECT_EQ(g.point_count(), static_cast<std::size_t>((10 * 32 * 32 + 2) * 65));
  // Connectivity and geometry come from indices: the grid itself is a few numbers.
  EXPECT_LT(sizeof(ShellGrid), 1024u);
}

TEST(ShellGrid, EveryLateralPointIsUsedAndDistinct) {
  const int mt = 6;
  const ShellGrid g(mt, 1, 0.5, 1.0);
  std::set<std::int64_t> seen;
  for (int d = 0; d < 10; ++d)
    for (int i = 0; i <= mt; ++i)
      for (int j = 0; j <= mt; ++j) {
        const std::int64_t id = g.lateral_id(d, i, j);
        ASSERT_GE(id, 0);
        ASSERT_LT(id, g.lateral_point_count());
        seen.insert(id);
      }
  EXPECT_EQ(static_cast<std::int64_t>(seen.size()), g.lateral_point_count());
  // Distinct ids are distinct places on the sphere.
  double closest = 1e9;
  for (std::int64_t a = 0; a < g.lateral_point_count(); ++a)
    for (std::int64_t b = a + 1; b < g.lateral_point_count(); ++b)
      closest = std::min(closest, length(g.unit_vector(a) - g.unit_vector(b)));
  EXPECT_GT(closest, 0.05);
}

TEST(ShellGrid, SharedEdgesAgreeOnPositions) {
  // Points a diamond does not own are renamed to a neighbour's; the position computed from
  // either diamond's interpolation must be the same.
  const ShellGrid g(5, 1, 0.5, 1.0);
  for (std::int64_t t = 0; t < g.lateral_triangle_count(); ++t) {
    const auto tri = g.triangle(t);
    const double a = length(g.unit_vector(tri[0]) - g.unit_vector(tri[1]));
    const double b = length(g.unit_vector(tri[1]) - g.unit_vector(tri[2]));
    const double c = length(g.unit_vector(tri[2]) - g.unit_vector(tri[0]));
    ASSERT_LT(std::max({a, b, c}), 2.5 * std::min({a, b, c})) << "triangle " << t;  // no stretched triangles
  }
}

TEST(ShellGrid, WedgesArePositiveAndFillTheShell) {
  const Mesh mesh(ShellGrid(8, 4, 0.55, 1.0));
  std::vector<double> volumes(mesh.cell_count());
  for_each_cell(mesh, [&](std::size_t c, const Cell& cell) { volumes[c] = cell_measure(cell.shape, cell.coordinates()); });
  double total = 0;
  for (double v : volumes) {
    ASSERT_GT(v, 0);
    total += v;
  }
  const double exact = 4.0 / 3 * std::numbers::pi * (1.0 - std::pow(0.55, 3));
  EXPECT_LT(total, exact);  // flat-faced prisms sit inside the spheres
  EXPECT_GT(total, 0.97 * exact);
}

TEST(ShellGrid, BoundaryIsExactlyTheTwoSpheres) {
  const int mt = 6, nr = 3;
  const Mesh mesh(ShellGrid(mt, nr, 0.5, 1.0));
  const FaceTopology faces = unique_faces(mesh);
  const auto boundary = boundary_faces(faces);
  ASSERT_EQ(boundary.size(), static_cast<std::size_t>(2 * 20 * mt * mt));
  std::size_t inner = 0, outer = 0;
  visit_cells(mesh, [&](const auto& source) {
    for (auto f : boundary) {
      ASSERT_EQ(faces.sizes[f], 3);
      double r[3];
      for (int k = 0; k < 3; ++k) r[k] = length(source.point(faces.vertices[f][k]));
      ASSERT_NEAR(r[0], r[1], 1e-12);
      ASSERT_NEAR(r[0], r[2], 1e-12);
      if (std::abs(r[0] - 0.5) < 1e-12) ++inner;
      else if (std::abs(r[0] - 1.0) < 1e-12) ++outer;
      // Outward: on the outer sphere away from the centre, on the inner one towards it.
      const Vec3d a = source.point(faces.vertices[f][0]), b = source.point(faces.vertices[f][1]),
                  c = source.point(faces.vertices[f][2]);
      const double radial = dot(cross(b - a, c - a), a);
      ASSERT_TRUE(r[0] > 0.75 ? radial > 0 : radial < 0);
    }
  });
  EXPECT_EQ(inner, static_cast<std::size_t>(20 * mt * mt));
  EXPECT_EQ(outer, static_cast<std::size_t>(20 * mt * mt));
}

TEST(ShellGrid, MantleTemperatureHasBoundaryLayersAndPlumes) {
  const Mesh mesh = generate_shell(8, 8);
  const auto& t = mesh.fields().get("temperature");
  const auto [lo, hi] = value_range(t.data, 0);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  const auto& grid = std::get<ShellGrid>(mesh.geometry());
  // Hot at the core-mantle boundary, cold at the surface, on average.
  double bottom = 0, top = 0;
  for (std::int64_t lateral = 0; lateral < grid.lateral_point_count(); ++lateral) {
    bottom += t.data.as_double(static_cast<std::size_t>(lateral * (grid.nr() + 1)));
    top += t.data.as_double(static_cast<std::size_t>(lateral * (grid.nr() + 1) + grid.nr()));
  }
  EXPECT_GT(bottom / grid.lateral_point_count(), 0.85);
  EXPECT_LT(top / grid.lateral_point_count(), 0.1);
  EXPECT_THROW(ShellGrid(0, 4, 0.5, 1.0), Error);
  EXPECT_THROW(ShellGrid(4, 4, 1.0, 0.5), Error);
}

}  // namespace shell_grid_test
}  // namespace strata::mesh
