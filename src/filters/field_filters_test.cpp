// The field filters: recentering, warp, and the calculator's expressions.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "filters/calculator.hpp"
#include "filters/expression.hpp"
#include "filters/recenter.hpp"
#include "filters/warp.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace field_filters_test {

using mesh::Association;

// Two tetrahedra sharing the face (1, 2, 3), with cell values 1 and 3 and point values
// 0, 10, 20, 30, 40.
mesh::Mesh two_tets() {
  mesh::Mesh m(mesh::UnstructuredMesh(DataArray::owned(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}, 3),
                                      mesh::CellShape::Tetra, DataArray::owned(std::vector<std::int32_t>{0, 1, 2, 3, 1, 2, 3, 4})));
  m.add_field({"c", Association::Cell, DataArray::owned(std::vector<std::int32_t>{1, 3})});
  m.add_field({"p", Association::Point, DataArray::owned(std::vector<double>{0, 10, 20, 30, 40})});
  return m;
}

TEST(Recenter, PointsTakeTheAverageOfTheirCells) {
  const mesh::Mesh out = cell_to_point(two_tets());
  const mesh::Field* c = out.fields().find("c", Association::Point);
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(out.fields().find("c", Association::Cell));  // moved, not copied
  EXPECT_EQ(c->data.dtype(), DType::Float32);              // an integer material becomes fractions
  EXPECT_EQ(c->data.to_vector<double>(), (std::vector<double>{1, 2, 2, 2, 3}));
  EXPECT_TRUE(out.fields().find("p", Association::Point));  // other fields go through
}

TEST(Recenter, CellsTakeTheAverageOfTheirPointsAndKeepWhenAsked) {
  const mesh::Mesh out = point_to_cell(two_tets(), {{"p"}, true});
  const mesh::Field* p = out.fields().find("p", Association::Cell);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->data.dtype(), DType::Float64);
  EXPECT_EQ(p->data.to_vector<double>(), (std::vector<double>{15, 25}));
  EXPECT_TRUE(out.fields().find("p", Association::Point));  // --keep
}

TEST(Recenter, UnknownFieldIsAnErrorNamingIt) {
  EXPECT_THROW(
      {
        try {
          cell_to_point(two_tets(), {{"nope"}, false});
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("no cell field named 'nope'"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
}

TEST(Warp, MovesPointsByScaledVectorsOfAnImplicitGridToo) {
  mesh::Mesh shell = mesh::generate_shell(2, 2);
  std::vector<float> d(3 * shell.point_count(), 0.f);
  for (std::size_t i = 0; i < shell.point_count(); ++i) d[3 * i + 2] = 0.5f;
  shell.add_field({"d", Association::Point, DataArray::owned(std::move(d), 3)});
  const mesh::Mesh out = warp_by_vector(shell, {"d", 2.0});
  EXPECT_EQ(out.cell_count(), shell.cell_count());
  const Aabb before = shell.bounds(), after = out.bounds();
  EXPECT_NEAR(after.lo.z, before.lo.z + 1.0, 1e-6);
  EXPECT_NEAR(after.hi.z, before.hi.z + 1.0, 1e-6);
  EXPECT_NEAR(after.lo.x, before.lo.x, 1e-6);
  EXPECT_THROW(warp_by_vector(shell, {"temperature", 1.0}), Error);  // one component
}

// Values of named inputs for the expression tests: a = 1..4, v = (i, 2i, 3i).
class TableInputs final : public ExpressionInputs {
 public:
  std::size_t size() const override { return 4; }
  int components(std::string_view name) const override { return name == "a" ? 1 : name == "v" ? 3 : 0; }
  std::vector<double> values(std::string_view name, int c) const override {
    std::vector<double> out;
    for (int i = 1; i <= 4; ++i) out.push_back(name == "a" ? i : i * (c + 1));
    return out;
  }
};

double first(const std::string& text) { return Expression::parse(text).evaluate(TableInputs())[0]; }

TEST(Expression, PrecedenceAndFunctions) {
  EXPECT_DOUBLE_EQ(first("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(first("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(first("-2^2"), -4);     // as in ParaView: unary minus below ^
  EXPECT_DOUBLE_EQ(first("2^3^2"), 512);   // right-associative
  EXPECT_DOUBLE_EQ(first("2^-1"), 0.5);
  EXPECT_DOUBLE_EQ(first("10 - 4 - 3"), 3);
  EXPECT_DOUBLE_EQ(first("8 / 4 / 2"), 1);
  EXPECT_DOUBLE_EQ(first("sqrt(16) + abs(-2) + max(1, 5) + min(1, 5) + pow(2, 4)"), 4 + 2 + 5 + 1 + 16);
  EXPECT_DOUBLE_EQ(first("floor(2.7) + ceil(2.2) + log10(1000)"), 2 + 3 + 3);
  EXPECT_NEAR(first("cos(pi)"), -1, 1e-15);
  EXPECT_DOUBLE_EQ(first("1.5e2"), 150);
  EXPECT_DOUBLE_EQ(first(".5"), 0.5);
}

TEST(Expression, NamesComponentsAndMagnitudes) {
  const auto values = Expression::parse("a * 10 + v_Y").evaluate(TableInputs());
  EXPECT_EQ(values, (std::vector<double>{12, 24, 36, 48}));
  EXPECT_DOUBLE_EQ(first("mag(v)"), std::sqrt(1 + 4 + 9));
  EXPECT_DOUBLE_EQ(first("\"a\" + 1"), 2);
}

TEST(Expression, ErrorsNameWhatAndWhere) {
  auto message = [](const std::string& text) -> std::string {
    try {
      Expression::parse(text).evaluate(TableInputs());
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message("1 +").find("at character 4: an operand is missing"), std::string::npos) << message("1 +");
  EXPECT_NE(message("(1 + 2").find("')' expected"), std::string::npos);
  EXPECT_NE(message("1 2").find("unexpected '2'"), std::string::npos);
  EXPECT_NE(message("nope(1)").find("unknown function 'nope'"), std::string::npos);
  EXPECT_NE(message("max(1)").find("max() takes two arguments"), std::string::npos);
  EXPECT_NE(message("b + 1").find("no field named 'b'"), std::string::npos);
  EXPECT_NE(message("v + 1").find("'v' has 3 components; use mag(v)"), std::string::npos);
  EXPECT_NE(message("   ").find("expression is empty"), std::string::npos);
}

TEST(Calculator, AddsAFloat64FieldOverPointsOrCells) {
  const mesh::Mesh out = calculate(two_tets(), {{"p / 10 + coordsX"}, "r", Association::Point});
  EXPECT_EQ(out.fields().get("r").data.to_vector<double>(), (std::vector<double>{0, 2, 2, 3, 5}));
  const mesh::Mesh vector = calculate(two_tets(), {{"coordsX", "0", "p"}, "v", Association::Point});
  const DataArray& v = vector.fields().get("v").data;
  ASSERT_EQ(v.components(), 3);
  EXPECT_EQ(v.as_double(4, 0), 1);
  EXPECT_EQ(v.as_double(4, 1), 0);
  EXPECT_EQ(v.as_double(4, 2), 40);
  EXPECT_THROW(calculate(two_tets(), {{}, "v", Association::Point}), Error);
  const mesh::Mesh cells = calculate(two_tets(), {{"c * 2 + coordsZ"}, "r", Association::Cell});
  const auto r = cells.fields().find("r", Association::Cell)->data.to_vector<double>();
  EXPECT_DOUBLE_EQ(r[0], 2 + 0.25);
  EXPECT_DOUBLE_EQ(r[1], 6 + 0.5);
}

}  // namespace field_filters_test
}  // namespace strata::filters
