#include "mesh/point_locator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"
#include "mesh/parametric_inverse.hpp"
#include "mesh/shell_locator.hpp"

namespace strata::mesh {
namespace point_locator_test {

double linear(const Vec3d& p) { return 1.5 + 2 * p.x - 3 * p.y + 0.5 * p.z; }

/// The linear field at every point of the mesh.
std::vector<double> linear_field(const Mesh& m) {
  std::vector<double> v(m.point_count());
  visit_cells(m, [&](const auto& s) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = linear(s.point(static_cast<std::int64_t>(i)));
  });
  return v;
}

/// Every cell's centroid locates to that cell, with weights that sum to one.
void expect_centroids_locate(const Mesh& m) {
  const PointLocator locator(m);
  Location at;
  std::size_t wrong = 0;
  visit_cells(m, [&](const auto& s) {
    Cell cell;
    for (std::size_t c = 0; c < s.cell_count(); ++c) {
      load_cell(s, c, cell);
      const Vec3d centre = cell_centroid(cell.shape, cell.coordinates());
      if (!locator.locate(centre, at) || at.cell != static_cast<std::int64_t>(c)) {
        ++wrong;
        continue;
      }
      double sum = 0;
      for (int k = 0; k < at.count; ++k) sum += at.weights[k];
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  });
  EXPECT_EQ(wrong, 0u) << m.kind_name() << " mesh of " << m.cell_count() << " cells";
}

/// A linear field interpolates exactly (1e-9 relative) at random points of `box`; returns
/// how many of them were in a cell.
std::size_t expect_linear_exact(const Mesh& m, const Aabb& box, int samples, std::uint64_t seed = 7) {
  const PointLocator locator(m);
  const auto field = linear_field(m);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Location at;
  std::size_t found = 0;
  for (int n = 0; n < samples; ++n) {
    const Vec3d e = box.extent();
    const Vec3d p{box.lo.x + e.x * u(rng), box.lo.y + e.y * u(rng), box.lo.z + e.z * u(rng)};
    if (!locator.locate(p, at)) continue;
    ++found;
    const double want = linear(p);
    EXPECT_NEAR(at.interpolate(field.data()), want, 1e-9 * std::max(1.0, std::abs(want))) << "at cell " << at.cell;
  }
  return found;
}

TEST(PointLocator, UniformGridCentroidsAndLinearField) {
  const Mesh m(UniformGrid({-1, 2, 0.5}, {0.5, 0.25, 2}, {6, 5, 4}));
  expect_centroids_locate(m);
  const Aabb b = m.bounds();
  EXPECT_EQ(expect_linear_exact(m, b, 2000), 2000u);  // the grid fills its bounds
}

TEST(PointLocator, UniformGridBoundariesAndOutside) {
  const UniformGrid g({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
  Location at;
  // On an interior plane: the cell above; on the far face: the last cell.
  ASSERT_TRUE(locate_in_uniform(g, {1.0, 0.5, 0.5}, at));
  EXPECT_EQ(at.cell, 1);
  ASSERT_TRUE(locate_in_uniform(g, {2.0, 2.0, 2.0}, at));
  EXPECT_EQ(at.cell, 7);
  EXPECT_DOUBLE_EQ(at.weights[6], 1.0);
  for (const Vec3d p : {Vec3d{-0.01, 1, 1}, Vec3d{1, 2.01, 1}, Vec3d{1, 1, 5}, Vec3d{NAN, 1, 1}}) {
    EXPECT_FALSE(locate_in_uniform(g, p, at));
    EXPECT_EQ(at.cell, -1);
  }
}

TEST(PointLocator, ShellCentroidsAndLinearField) {
  const Mesh m = generate_shell(5, 3, 0.55, 1.0);
  expect_centroids_locate(m);
  const std::size_t found = expect_linear_exact(m, m.bounds(), 4000);
  EXPECT_GT(found, 1000u);
}

TEST(PointLocator, ShellOutsideGivesNoCell) {
  const Mesh m = generate_shell(4, 2, 0.5, 1.0);
  const PointLocator locator(m);
  Location at;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  for (int n = 0; n < 500; ++n) {
    const Vec3d d = normalize(Vec3d{g(rng), g(rng), g(rng)});
    // Below the inner vertices' radius (the flat inner faces lie inside it) and beyond the outer.
    EXPECT_FALSE(locator.locate(d * 0.47, at));
    EXPECT_FALSE(locator.locate(d * 1.0001, at));
    EXPECT_TRUE(locator.locate(d * 0.75, at));
  }
  EXPECT_FALSE(locator.locate({0, 0, 0}, at));
  EXPECT_FALSE(locator.locate({0, 0, 5}, at));
}

TEST(PointLocator, ShellAgreesWithBruteForce) {
  const Mesh m = generate_shell(4, 3, 0.55, 1.0);
  const auto& grid = std::get<ShellGrid>(m.geometry());
  const PointLocator locator(m);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> radius(0.5, 1.02);
  Location at;
  int inside = 0;
  for (int n = 0; n < 400; ++n) {
    const Vec3d p = normalize(Vec3d{g(rng), g(rng), g(rng)}) * radius(rng);
    // Brute force: every cell's own wedge map inverted by Newton's method.
    std::vector<std::int64_t> holders;
    Cell cell;
    Vec3d pc;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
      load_cell(grid, c, cell);
      if (parametric_inverse(cell.shape, cell.coordinates(), p, pc, 1e-9))
        holders.push_back(static_cast<std::int64_t>(c));
    }
    const bool found = locator.locate(p, at);
    EXPECT_EQ(found, !holders.empty()) << "point " << n << " at radius " << length(p);
    if (found) {
      ++inside;
      EXPECT_NE(std::find(holders.begin(), holders.end(), at.cell), holders.end()) << "point " << n;
    }
  }
  EXPECT_GT(inside, 200);
}

class UnstructuredLocator : public ::testing::TestWithParam<BoxShape> {};

TEST_P(UnstructuredLocator, CentroidsLinearFieldAndOutside) {
  BoxOptions o;
  o.shape = GetParam();
  o.n = 5;
  o.jitter = 0.2;
  const Mesh m = generate_box(o);
  expect_centroids_locate(m);
  // The jitter moves interior points only: the cells fill the unit cube.
  const Aabb inner{{1e-6, 1e-6, 1e-6}, {1 - 1e-6, 1 - 1e-6, 1 - 1e-6}};
  EXPECT_EQ(expect_linear_exact(m, inner, 3000), 3000u);
  const PointLocator locator(m);
  Location at;
  for (const Vec3d p : {Vec3d{-0.01, 0.5, 0.5}, Vec3d{0.5, 1.01, 0.5}, Vec3d{0.5, 0.5, 2}, Vec3d{NAN, 0, 0}})
    EXPECT_FALSE(locator.locate(p, at));
}

INSTANTIATE_TEST_SUITE_P(Shapes, UnstructuredLocator,
                         ::testing::Values(BoxShape::Tet, BoxShape::Hex, BoxShape::Wedge, BoxShape::Pyramid,
                                           BoxShape::Mixed));

TEST(PointLocator, OctahedronIsLinearOnItsTetrahedra) {
  // One octahedron in the ordering of cell_shape.hpp, sheared so it is not symmetric.
  std::vector<double> pts = {1, 0, 0.1, 0, 1, 0, -1, 0, -0.1, 0, -1.2, 0, 0.1, 0, -1, 0, 0.2, 1.1};
  std::vector<std::int32_t> ids = {0, 1, 2, 3, 4, 5};
  const Mesh m(
      UnstructuredMesh(DataArray::owned(std::move(pts), 3), CellShape::Octahedron, DataArray::owned(std::move(ids))));
  expect_centroids_locate(m);
  EXPECT_GT(expect_linear_exact(m, m.bounds(), 2000), 300u);
}

TEST(PointLocator, RejectsMeshesWithoutVolume) {
  std::vector<float> pts = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<std::int32_t> ids = {0, 1, 2};
  const Mesh m(
      UnstructuredMesh(DataArray::owned(std::move(pts), 3), CellShape::Triangle, DataArray::owned(std::move(ids))));
  EXPECT_THROW(PointLocator{m}, Error);
}

}  // namespace point_locator_test
}  // namespace strata::mesh

namespace strata::mesh {
namespace point_locator_test {

TEST(PointLocator, HintIsTriedFirstButNeverChangesWhetherAPointIsFound) {
  BoxOptions o;
  o.n = 4;
  o.jitter = 0.15;
  const Mesh m = generate_box(o);
  const PointLocator locator(m);
  const auto field = linear_field(m);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  Location fresh, hinted;
  for (int n = 0; n < 500; ++n) {
    const Vec3d p{u(rng), u(rng), u(rng)};
    fresh.cell = -1;
    ASSERT_TRUE(locator.locate(p, fresh));
    // A stale hint (some other cell), one out of range, and the right one.
    for (const std::int64_t hint : {std::int64_t{n % 300}, std::int64_t{1} << 40, fresh.cell}) {
      hinted.cell = hint;
      ASSERT_TRUE(locator.locate(p, hinted));
      EXPECT_EQ(hinted.cell, fresh.cell);  // random points are never on a shared face
      EXPECT_NEAR(hinted.interpolate(field.data()), linear(p), 1e-9 * std::max(1.0, std::abs(linear(p))));
    }
    hinted.cell = fresh.cell;
    EXPECT_FALSE(locator.locate({p.x, p.y, 1.5}, hinted));
    EXPECT_EQ(hinted.cell, -1);
  }
}

}  // namespace point_locator_test
}  // namespace strata::mesh
