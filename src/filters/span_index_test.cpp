#include "filters/span_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "filters/contour.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace span_index_test {

using mesh::Mesh;

Mesh box(mesh::BoxShape shape, int n, double jitter = 0.2) {
  mesh::BoxOptions o;
  o.shape = shape;
  o.n = n;
  o.jitter = jitter;
  return mesh::generate_box(o);
}

// The reference: every cell's range from its vertices, with iso_surface.cpp's rule.
std::vector<std::uint32_t> brute_force(const Mesh& m, const std::string& field, std::span<const double> values) {
  const DataArray& data = m.fields().get(field).data;
  std::vector<std::uint32_t> out;
  mesh::visit_cells(m, [&](const auto& cells) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < cells.cell_count(); ++c) {
      cells.get(c, ids);
      double lo = INFINITY, hi = -INFINITY;
      for (int k = 0; k < ids.count; ++k) {
        lo = std::min(lo, data.as_double(static_cast<std::size_t>(ids.ids[k])));
        hi = std::max(hi, data.as_double(static_cast<std::size_t>(ids.ids[k])));
      }
      for (double v : values)
        if (lo <= v && v < hi) {
          out.push_back(static_cast<std::uint32_t>(c));
          break;
        }
    }
  });
  return out;
}

std::vector<std::uint32_t> brute_force(const Mesh& m, const std::string& field, double value) {
  return brute_force(m, field, std::span<const double>(&value, 1));
}

// Isovalues across the field's range and past it, plus values that equal point values
// exactly (where min <= v < max decides).
std::vector<double> sweep(const Mesh& m, const std::string& field, int steps = 24) {
  const DataArray& data = m.fields().get(field).data;
  const auto [lo, hi] = mesh::value_range(data, 0);
  std::vector<double> values;
  for (int i = 0; i <= steps; ++i) values.push_back(lo - 0.05 * (hi - lo) + 1.1 * (hi - lo) * i / steps);
  for (std::size_t p = 0; p < data.size(); p += data.size() / 7 + 1) values.push_back(data.as_double(p));
  values.push_back(lo);
  values.push_back(hi);
  return values;
}

struct Variant {
  SpanIndexKind kind;
  bool cache;
  const char* name;
};

const Variant kVariants[] = {{SpanIndexKind::KdTree, true, "kd+cache"},
                             {SpanIndexKind::KdTree, false, "kd"},
                             {SpanIndexKind::IntervalTree, true, "interval+cache"},
                             {SpanIndexKind::IntervalTree, false, "interval"}};

void expect_same_sets(const Mesh& m, const std::string& field, const std::string& what) {
  const std::vector<double> values = sweep(m, field);
  for (const Variant& variant : kVariants) {
    const SpanIndex index = SpanIndex::build(m, field, variant.kind, variant.cache);
    for (double v : values) {
      const auto expected = brute_force(m, field, v);
      std::vector<std::uint32_t> got;
      index.query(v, got);
      ASSERT_EQ(got, expected) << what << " " << field << " " << variant.name << " v=" << v;
      ASSERT_EQ(index.count(v), expected.size()) << what << " " << variant.name << " v=" << v;
    }
  }
}

struct ShapeCase {
  mesh::BoxShape shape;
  const char* name;
};

class SpanIndexEveryShape : public ::testing::TestWithParam<ShapeCase> {};

TEST_P(SpanIndexEveryShape, SameActiveCellsAsBruteForce) {
  const Mesh m = box(GetParam().shape, 9);
  expect_same_sets(m, "gauss", GetParam().name);
  expect_same_sets(m, "distance", GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Shapes, SpanIndexEveryShape,
                         ::testing::Values(ShapeCase{mesh::BoxShape::Tet, "tet"}, ShapeCase{mesh::BoxShape::Hex, "hex"},
                                           ShapeCase{mesh::BoxShape::Wedge, "wedge"},
                                           ShapeCase{mesh::BoxShape::Pyramid, "pyramid"},
                                           ShapeCase{mesh::BoxShape::Mixed, "mixed"}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(SpanIndex, SameActiveCellsAsBruteForceOnTheShell) {
  expect_same_sets(mesh::generate_shell(6, 5), "temperature", "shell");
}

TEST(SpanIndex, UnjitteredGridWithTiesAndFlatCells) {
  // Without jitter many cells share values, and the distance field is flat on some.
  expect_same_sets(box(mesh::BoxShape::Hex, 6, 0.0), "distance", "hex, no jitter");
  Mesh flat = box(mesh::BoxShape::Tet, 3);
  flat.add_field({"one", mesh::Association::Point, DataArray::owned(std::vector<float>(flat.point_count(), 1.0f))});
  const SpanIndex index = SpanIndex::build(flat, "one", SpanIndexKind::KdTree);
  EXPECT_EQ(index.indexed_cell_count(), 0u);
  EXPECT_EQ(index.count(1.0), 0u);
}

// Float64 and integer fields: ranges are not exact floats, so candidates are re-checked.
TEST(SpanIndex, ExactForFieldsThatAreNotFloats) {
  Mesh m = box(mesh::BoxShape::Mixed, 7);
  const DataArray& gauss = m.fields().get("gauss").data;
  std::vector<double> fine(m.point_count());
  std::vector<std::int32_t> ints(m.point_count());
  for (std::size_t p = 0; p < fine.size(); ++p) {
    fine[p] = gauss.as_double(p) + 1e-12 * static_cast<double>(p % 5);  // values between floats
    ints[p] = static_cast<std::int32_t>(std::lround(gauss.as_double(p) * 1e8)) + (1 << 26);
  }
  m.add_field({"fine", mesh::Association::Point, DataArray::owned(std::move(fine))});
  m.add_field({"ints", mesh::Association::Point, DataArray::owned(std::move(ints))});
  expect_same_sets(m, "fine", "Float64");
  expect_same_sets(m, "ints", "Int32 beyond float precision");
}

TEST(SpanIndex, ContourWithAnIndexGivesIdenticalTriangles) {
  struct Case {
    Mesh mesh;
    std::string field;
    std::vector<double> values;
  };
  Case cases[] = {{box(mesh::BoxShape::Mixed, 14), "gauss", {0.3, 0.6}},
                  {box(mesh::BoxShape::Tet, 12), "distance", {0.3}},
                  {mesh::generate_shell(8, 6), "temperature", {0.2, 0.5, 0.8}}};
  for (const Case& c : cases) {
    ContourOptions o;
    o.field = c.field;
    o.values = c.values;
    FilterReport brute_report;
    const Mesh brute = contour(c.mesh, o, &brute_report);
    const auto& b = std::get<mesh::UnstructuredMesh>(brute.geometry());
    ASSERT_GT(b.cell_count(), 0u);
    EXPECT_EQ(brute_report.cells_visited, c.mesh.cell_count());
    for (const Variant& variant : kVariants) {
      const SpanIndex index = SpanIndex::build(c.mesh, c.field, variant.kind, variant.cache);
      FilterReport report;
      const Mesh fast = contour(c.mesh, o, &report, &index);
      const auto& f = std::get<mesh::UnstructuredMesh>(fast.geometry());
      EXPECT_EQ(f.connectivity().to_vector<int>(), b.connectivity().to_vector<int>()) << variant.name;
      EXPECT_EQ(f.points().to_vector<float>(), b.points().to_vector<float>()) << variant.name;
      ASSERT_EQ(fast.fields().size(), brute.fields().size());
      for (std::size_t i = 0; i < fast.fields().size(); ++i)
        EXPECT_EQ(fast.fields().all()[i].data.to_vector<float>(), brute.fields().all()[i].data.to_vector<float>())
            << variant.name << " " << fast.fields().all()[i].name;
      EXPECT_EQ(report.cells_visited, brute_force(c.mesh, c.field, c.values).size()) << variant.name;
      EXPECT_LT(report.cells_visited, c.mesh.cell_count()) << variant.name;
      EXPECT_GT(report.cells_tested, 0u) << variant.name;
    }
  }
}

TEST(SpanIndex, MemoryIsFourBytesPerCellPlusEightWithTheCache) {
  const Mesh m = box(mesh::BoxShape::Tet, 10);
  const std::size_t n = m.cell_count();
  const SpanIndex plain = SpanIndex::build(m, "gauss", SpanIndexKind::KdTree, false);
  const SpanIndex cached = SpanIndex::build(m, "gauss", SpanIndexKind::KdTree, true);
  ASSERT_EQ(plain.indexed_cell_count(), n);
  EXPECT_EQ(plain.memory_bytes(), 4 * n);
  EXPECT_EQ(cached.memory_bytes(), 12 * n);
  // The interval tree keeps each cell twice, plus its nodes.
  const SpanIndex interval = SpanIndex::build(m, "gauss", SpanIndexKind::IntervalTree, false);
  const SpanIndex interval_cached = SpanIndex::build(m, "gauss", SpanIndexKind::IntervalTree, true);
  EXPECT_GE(interval.memory_bytes(), 8 * n);
  EXPECT_LE(interval.memory_bytes(), 12 * n);
  EXPECT_EQ(interval_cached.memory_bytes(), interval.memory_bytes() + 8 * n);
  EXPECT_EQ(plain.kind(), SpanIndexKind::KdTree);
  EXPECT_EQ(plain.field(), "gauss");
  EXPECT_EQ(plain.cell_count(), n);
  EXPECT_FALSE(plain.caches_min_max());
}

TEST(SpanIndex, ValuesOutsideTheRangeFindNothing) {
  const Mesh m = box(mesh::BoxShape::Wedge, 6);
  const auto [lo, hi] = mesh::value_range(m.fields().get("gauss").data, 0);
  for (const Variant& variant : kVariants) {
    const SpanIndex index = SpanIndex::build(m, "gauss", variant.kind, variant.cache);
    for (double v : {lo - 1, hi, hi + 1, double(NAN), double(INFINITY), -double(INFINITY)}) {
      EXPECT_EQ(index.count(v), 0u) << variant.name << " " << v;
      std::vector<std::uint32_t> out;
      index.query(v, out);
      EXPECT_TRUE(out.empty()) << variant.name << " " << v;
    }
  }
}

TEST(SpanIndex, UnionOfSeveralValuesHasNoDuplicates) {
  const Mesh m = box(mesh::BoxShape::Hex, 12);
  const std::vector<double> values = {0.2, 0.21, 0.5, 0.2, 0.9};
  const auto expected = brute_force(m, "gauss", values);
  for (const Variant& variant : kVariants) {
    const SpanIndex index = SpanIndex::build(m, "gauss", variant.kind, variant.cache);
    std::vector<std::uint32_t> out = {7};  // appended to, not replaced
    QueryStats stats;
    index.query(values, out, &stats);
    ASSERT_EQ(out.front(), 7u);
    out.erase(out.begin());
    EXPECT_EQ(out, expected) << variant.name;
    EXPECT_TRUE(std::adjacent_find(out.begin(), out.end(), std::greater_equal<>()) == out.end());
    EXPECT_EQ(index.count(values), expected.size()) << variant.name;
    EXPECT_GT(stats.cells_active, expected.size()) << "0.2 twice and 0.21 share cells";
  }
}

TEST(SpanIndex, ContourRefusesAnIndexOfAnotherFieldOrMesh) {
  const Mesh m = box(mesh::BoxShape::Tet, 5);
  const Mesh other = box(mesh::BoxShape::Tet, 6);
  const Mesh same_size = box(mesh::BoxShape::Tet, 5);
  const SpanIndex index = SpanIndex::build(m, "gauss", SpanIndexKind::KdTree);
  ContourOptions o;
  o.field = "distance";
  o.values = {0.3};
  auto message = [&](const Mesh& input) {
    try {
      contour(input, o, nullptr, &index);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(m).find("built for field 'gauss'"), std::string::npos) << message(m);
  o.field = "gauss";
  EXPECT_NE(message(other).find("cells"), std::string::npos) << message(other);
  EXPECT_NE(message(same_size).find("rebuild"), std::string::npos) << message(same_size);
  EXPECT_EQ(message(m), "no error");
}

TEST(SpanIndex, BuildRejectsBadFields) {
  Mesh m = box(mesh::BoxShape::Tet, 3);
  m.add_field({"material", mesh::Association::Cell, DataArray::owned(std::vector<float>(m.cell_count(), 1.0f))});
  EXPECT_THROW(SpanIndex::build(m, "pressure", SpanIndexKind::KdTree), Error);
  EXPECT_THROW(SpanIndex::build(m, "material", SpanIndexKind::KdTree), Error);
  EXPECT_THROW(SpanIndex::build(m, "gauss", SpanIndexKind::KdTree, true, 1), Error);
  EXPECT_EQ(span_index_kind_from_name("interval"), SpanIndexKind::IntervalTree);
  EXPECT_EQ(span_index_kind_name(SpanIndexKind::KdTree), "kd");
  EXPECT_FALSE(span_index_kind_from_name("octree"));
}

// Per query, the work beyond the answer grows like sqrt(N) for the kd-tree (like log N
// for the interval tree). work = nodes visited + cells visited (tested, or taken untested
// inside a subtree that lies in the query), k = active cells; (work - k) / sqrt(N) must
// stay below a constant over grid sizes and isovalues. Measured with 16-cell leaves
// (RelWithDebInfo, n = 16..48, 39 values): at most 9.2 for the kd-tree, with the least
// squares fit work = 1.01 k + 6.4 sqrt(N); at most 0.26 for the interval tree. Asserted
// with margin below 15.
TEST(SpanIndex, QueryWorkGrowsLikeKPlusSqrtN) {
  constexpr double kBound = 15;
  for (const Variant& variant : {kVariants[0], kVariants[2]}) {
    double worst = 0;
    double skk = 0, sks = 0, sss = 0, skw = 0, ssw = 0;  // least squares work ≈ a k + b sqrt(N)
    for (int n : {16, 24, 32, 48}) {
      mesh::BoxOptions options;
      options.n = n;
      options.jitter = 0.2;
      const Mesh m = mesh::generate_box(options);
      const SpanIndex index = SpanIndex::build(m, "gauss", variant.kind, variant.cache);
      const double root = std::sqrt(static_cast<double>(m.cell_count()));
      double worst_here = 0;
      for (int i = 1; i < 40; ++i) {
        QueryStats s;
        index.count(1.1 * i / 40, &s);
        const double k = static_cast<double>(s.cells_active);
        const double work = static_cast<double>(s.nodes_visited + s.cells_visited);
        worst_here = std::max(worst_here, (work - k) / root);
        skk += k * k, sks += k * root, sss += root * root, skw += k * work, ssw += root * work;
      }
      std::printf("%s: N = %zu, max (work - k) / sqrt(N) = %.2f\n", variant.name, m.cell_count(), worst_here);
      worst = std::max(worst, worst_here);
    }
    const double det = skk * sss - sks * sks;
    std::printf("%s: work = %.3f k + %.3f sqrt(N) (least squares); bound %.0f, measured %.2f\n", variant.name,
                (skw * sss - ssw * sks) / det, (skk * ssw - sks * skw) / det, kBound, worst);
    EXPECT_LT(worst, kBound) << variant.name;
  }
}

}  // namespace span_index_test
}  // namespace strata::filters
