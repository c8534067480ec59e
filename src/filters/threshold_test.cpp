#include "filters/threshold.hpp"

#include <gtest/gtest.h>

#include "filters/test_surface_facts.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace threshold_test {

ThresholdOptions range(std::string field, double lo, double hi,
                       ThresholdOptions::Criterion criterion = ThresholdOptions::AllPoints) {
  ThresholdOptions o;
  o.field = std::move(field);
  o.lo = lo;
  o.hi = hi;
  o.criterion = criterion;
  return o;
}

// The reference: cells counted one by one, with the criterion written out plainly.
std::size_t brute_force(const Mesh& input, const std::string& name, double lo, double hi,
                        ThresholdOptions::Criterion criterion) {
  const mesh::Field& field = input.fields().get(name);
  std::size_t count = 0;
  mesh::visit_cells(input, [&](const auto& s) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < s.cell_count(); ++c) {
      if (field.association == mesh::Association::Cell) {
        const double v = field.data.as_double(c);
        count += v >= lo && v <= hi;
        continue;
      }
      s.get(c, ids);
      int in = 0;
      double sum = 0;
      for (int k = 0; k < ids.count; ++k) {
        const double v = field.data.as_double(static_cast<std::size_t>(ids.ids[k]));
        in += v >= lo && v <= hi;
        sum += v;
      }
      const double mean = sum / ids.count;
      count += criterion == ThresholdOptions::AllPoints  ? in == ids.count
               : criterion == ThresholdOptions::AnyPoint ? in > 0
                                                         : (mean >= lo && mean <= hi);
    }
  });
  return count;
}

TEST(Threshold, CellFieldSelectsOneMaterial) {
  const Mesh spheres = mesh::generate_spheres(12);
  const Mesh cells = threshold_cells(spheres, range("material", 1, 1));
  EXPECT_EQ(cells.cell_count(), brute_force(spheres, "material", 1, 1, ThresholdOptions::AllPoints));
  EXPECT_GT(cells.cell_count(), 0u);
  const auto [lo, hi] = mesh::value_range(cells.fields().get("material").data, 0);
  EXPECT_EQ(lo, 1);
  EXPECT_EQ(hi, 1);
  EXPECT_EQ(cells.fields().get("distance").data.size(), cells.point_count());

  const Mesh surface = threshold(spheres, range("material", 1, 1));
  EXPECT_TRUE(facts(surface).watertight);
  EXPECT_EQ(surface.fields().get("material").data.size(), surface.cell_count());
}

class ThresholdCriterion : public ::testing::TestWithParam<ThresholdOptions::Criterion> {};

TEST_P(ThresholdCriterion, PointFieldCountsMatchTheBruteForce) {
  const Mesh spheres = mesh::generate_spheres(12);
  const std::size_t expected = brute_force(spheres, "distance", -0.05, 0.02, GetParam());
  EXPECT_EQ(threshold_cells(spheres, range("distance", -0.05, 0.02, GetParam())).cell_count(), expected);
  EXPECT_GT(expected, 0u);
}

INSTANTIATE_TEST_SUITE_P(Criteria, ThresholdCriterion,
                         ::testing::Values(ThresholdOptions::AllPoints, ThresholdOptions::AnyPoint,
                                           ThresholdOptions::CellAverage));

TEST(Threshold, CriteriaNestAllInsideAverageInsideAny) {
  const Mesh spheres = mesh::generate_spheres(10);
  auto count = [&](ThresholdOptions::Criterion c) {
    return threshold_cells(spheres, range("distance", -1, 0, c)).cell_count();
  };
  EXPECT_LE(count(ThresholdOptions::AllPoints), count(ThresholdOptions::CellAverage));
  EXPECT_LE(count(ThresholdOptions::CellAverage), count(ThresholdOptions::AnyPoint));
}

TEST(Threshold, VectorMagnitudeAndComponent) {
  Mesh grid(mesh::UniformGrid({-1, -1, -1}, {0.25, 0.25, 0.25}, {9, 9, 9}));
  std::vector<float> v;
  mesh::visit_cells(grid, [&](const auto& s) {
    for (std::size_t p = 0; p < s.point_count(); ++p) {
      const Vec3d q = s.point(static_cast<std::int64_t>(p));
      v.insert(v.end(), {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)});
    }
  });
  grid.add_field({"position", mesh::Association::Point, DataArray::owned(std::move(v), 3)});
  ThresholdOptions o = range("position", 0, 0.5);
  o.component = -1;  // |p| <= 0.5: the 2 x 2 x 2 cells around the origin
  EXPECT_EQ(threshold_cells(grid, o).cell_count(), 8u);
  o = range("position", 0.5, 1);
  o.component = 2;  // z in [0.5, 1]: two layers of 8 x 8 cells
  const Mesh top = threshold(grid, o);
  EXPECT_EQ(threshold_cells(grid, o).cell_count(), 128u);
  EXPECT_TRUE(facts(top).watertight);
  EXPECT_NEAR(facts(top).area, 2 * (4 + 2 * 2 * 0.5), 1e-5);
}

TEST(Threshold, ShellGridAndSurfaceMeshes) {
  const Mesh shell = mesh::generate_shell(8, 4);
  const auto [lo, hi] = mesh::value_range(shell.fields().get("temperature").data, 0);
  const double mid = 0.5 * (lo + hi);
  const std::size_t expected = brute_force(shell, "temperature", mid, hi, ThresholdOptions::CellAverage);
  EXPECT_EQ(threshold_cells(shell, range("temperature", mid, hi, ThresholdOptions::CellAverage)).cell_count(),
            expected);
  const Mesh hot = threshold(shell, range("temperature", mid, hi, ThresholdOptions::CellAverage));
  EXPECT_GT(hot.cell_count(), 0u);
}

TEST(Threshold, BadInput) {
  const Mesh spheres = mesh::generate_spheres(4);
  try {
    threshold(spheres, range("pressure", 0, 1));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("material (cell)"), std::string::npos) << e.what();
  }
  ThresholdOptions o = range("distance", 0, 1);
  o.component = 1;
  EXPECT_THROW(threshold(spheres, o), Error);
  EXPECT_THROW(threshold(spheres, range("distance", 1, 0)), Error);
}

}  // namespace threshold_test
}  // namespace strata::filters
