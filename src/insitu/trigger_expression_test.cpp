// TriggerExpression: Ascent's condition subset, its precedence and types, errors naming the
// column, and reductions computed only when evaluation reaches them.
#include "insitu/trigger_expression.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "insitu/insitu_test_support.hpp"

namespace strata::insitu {
namespace trigger_expression_test {

using ::testing::HasSubstr;

using insitu::testing::error_of;

/// A context over fixed field statistics that records which reductions ran.
struct FakeContext {
  std::map<std::string, double> max = {{"pressure", 4.0}, {"energy", 10.0}};
  std::map<std::string, double> min = {{"pressure", -1.0}, {"energy", 2.0}};
  std::vector<std::string> calls;
  ExpressionContext context(std::int64_t cycle, double time) {
    ExpressionContext c;
    c.cycle = cycle;
    c.time = time;
    c.reduce = [this](std::string_view field, Reduction reduction) {
      const std::string name(field);
      calls.push_back(std::string(reduction_name(reduction)) + ":" + name);
      if (reduction == Reduction::Max) return max.at(name);
      if (reduction == Reduction::Min) return min.at(name);
      return (max.at(name) + min.at(name)) / 2;
    };
    return c;
  }
};

bool eval(std::string_view text, std::int64_t cycle = 0, double time = 0) {
  FakeContext fake;
  return TriggerExpression::parse(text).evaluate(fake.context(cycle, time));
}

std::string parse_error(std::string_view text) {
  return error_of([&] { (void)TriggerExpression::parse(text); });
}

TEST(TriggerExpression, CycleAndTime) {
  EXPECT_TRUE(eval("cycle() % 100 == 0", 300));
  EXPECT_FALSE(eval("cycle() % 100 == 0", 301));
  EXPECT_TRUE(eval("time() >= 0.5", 0, 0.5));
  EXPECT_FALSE(eval("time() > 0.5", 0, 0.5));
  EXPECT_TRUE(eval("cycle() != 3 and time() < 1e300", 4, 2.0));
  EXPECT_TRUE(eval("cycle() <= 3", 3));
}

TEST(TriggerExpression, ArithmeticAndPrecedence) {
  EXPECT_TRUE(eval("1 + 2 * 3 == 7"));
  EXPECT_TRUE(eval("(1 + 2) * 3 == 9"));
  EXPECT_TRUE(eval("7 / 2 == 3"));      // integers stay integers
  EXPECT_TRUE(eval("7.0 / 2 == 3.5"));  // a float makes a float
  EXPECT_TRUE(eval("-7 % 3 == -1"));
  EXPECT_TRUE(eval("- -2 == 2"));
  EXPECT_TRUE(eval("10 - 4 - 3 == 3"));  // left to right
  EXPECT_TRUE(eval(".5 + 0.25e1 == 3"));
  EXPECT_TRUE(eval("2 == 2.0"));
}

TEST(TriggerExpression, LogicUsesAscentsSpellings) {
  EXPECT_TRUE(eval("True and not False"));
  EXPECT_TRUE(eval("(1 == 1) and (3 <= 3)"));
  EXPECT_FALSE(eval("(2.3 != 2.3) or (3 > 3)"));
  EXPECT_TRUE(eval("not (55 < 59) or 1 == 1"));  // not binds tighter than or
  EXPECT_FALSE(eval("not 1 == 1 and True"));     // not applies to the comparison
  EXPECT_TRUE(eval("False and False or True"));  // and binds tighter than or
  EXPECT_TRUE(eval("(1 < 2) == True"));
}

TEST(TriggerExpression, ReductionsRunOnlyWhenReached) {
  FakeContext fake;
  const TriggerExpression e =
      TriggerExpression::parse("cycle() % 10 == 0 and max(field('pressure')) > 3 or min(field(\"energy\")) < 0");
  EXPECT_EQ(e.fields(), (std::vector<std::string>{"pressure", "energy"}));
  EXPECT_FALSE(e.evaluate(fake.context(5, 0)));  // the and fails first: only the min is asked
  EXPECT_EQ(fake.calls, (std::vector<std::string>{"min:energy"}));
  fake.calls.clear();
  EXPECT_TRUE(e.evaluate(fake.context(10, 0)));  // the and holds: the or stops there
  EXPECT_EQ(fake.calls, (std::vector<std::string>{"max:pressure"}));
  fake.calls.clear();
  EXPECT_TRUE(TriggerExpression::parse("avg(field('energy')) == 6").evaluate(fake.context(0, 0)));
  EXPECT_EQ(fake.calls, (std::vector<std::string>{"avg:energy"}));
  // Without a reduce function, reaching a reduction is an error; not reaching it is not.
  ExpressionContext bare;
  EXPECT_FALSE(TriggerExpression::parse("False and max(field('p')) > 0").evaluate(bare));
  EXPECT_THAT(error_of([&] { TriggerExpression::parse("max(field('p')) > 0").evaluate(bare); }),
              HasSubstr("condition: column 1: no field reductions here (max(field('p')))"));
}

TEST(TriggerExpression, ErrorsNameTheColumn) {
  EXPECT_EQ(parse_error("(cycle( > 3"), "condition: column 9: expected ')', got '>'");
  EXPECT_EQ(parse_error("(1 < 2"), "condition: column 7: expected ')', got the end");
  EXPECT_EQ(parse_error("cycle()"),
            "condition: column 1: the condition must be true or false, got an integer "
            "(compare it: cycle() % 10 == 0)");
  EXPECT_EQ(parse_error("max(field('p'))"),
            "condition: column 1: the condition must be true or false, got a float "
            "(compare it: cycle() % 10 == 0)");
  EXPECT_EQ(parse_error(""), "condition: column 1: the condition is empty");
  EXPECT_THAT(parse_error("cycle() > 1 && True"),
              HasSubstr("column 13: '&&' is not in Ascent's expression language: write 'and'"));
  EXPECT_THAT(parse_error("True || False"),
              HasSubstr("column 6: '||' is not in Ascent's expression language: write 'or'"));
  EXPECT_THAT(parse_error("!True"), HasSubstr("column 1: '!' is not in Ascent's expression language: write 'not'"));
  EXPECT_THAT(parse_error("cycle() = 1"), HasSubstr("column 9: '=' does not compare: write '=='"));
  EXPECT_THAT(parse_error("1 < cycle() < 3"), HasSubstr("column 13: comparisons do not chain"));
  EXPECT_THAT(parse_error("cycle() + True == 1"), HasSubstr("column 9: '+' needs numbers, got true or false"));
  EXPECT_THAT(parse_error("time() % 2 == 0"), HasSubstr("column 8: '%' needs integers, got a float"));
  EXPECT_THAT(parse_error("1 and True"),
              HasSubstr("column 3: 'and' needs true or false on both sides, got an integer"));
  EXPECT_THAT(parse_error("not 3"), HasSubstr("column 1: 'not' needs true or false on its right, got an integer"));
  EXPECT_THAT(parse_error("True < False"), HasSubstr("column 6: '<' cannot compare true or false with true or false"));
  EXPECT_THAT(parse_error("max_pressure > 3"), HasSubstr("column 1: unknown name 'max_pressure'"));
  EXPECT_THAT(parse_error("entropy(field('p')) > 3"), HasSubstr("column 1: unknown function 'entropy'"));
  EXPECT_THAT(parse_error("max(3) > 3"), HasSubstr("column 5: max() takes field('name'), got '3'"));
  EXPECT_THAT(parse_error("max(field(p)) > 3"), HasSubstr("column 11: expected a quoted field name, got 'p'"));
  EXPECT_THAT(parse_error("max(field('p) > 3"), HasSubstr("column 11: the string has no closing '"));
  EXPECT_THAT(parse_error("cycle() > 1 2"), HasSubstr("column 13: unexpected '2' after the end of the condition"));
  EXPECT_THAT(parse_error("true"), HasSubstr("column 1: write 'true' as Ascent does: True"));
  EXPECT_THAT(parse_error("cycle() > 99999999999999999999"),
              HasSubstr("column 11: 99999999999999999999 does not fit an int64"));
  EXPECT_THAT(parse_error("cycle() > 1 $"), HasSubstr("column 13: unexpected character '$'"));
  EXPECT_THAT(error_of([] { (void)TriggerExpression::parse("(", "triggers/t1/params/condition"); }),
              HasSubstr("triggers/t1/params/condition: column 2: expected a value, got the end"));
}

TEST(TriggerExpression, EvaluationErrors) {
  EXPECT_THAT(error_of([] { eval("cycle() % 0 == 0"); }), HasSubstr("condition: column 9: integer remainder by zero"));
  EXPECT_THAT(error_of([] { eval("1 / (cycle() - 1) == 0", 1); }), HasSubstr("column 3: integer division by zero"));
  EXPECT_THAT(error_of([] { eval("cycle() * 4 > 0", INT64_MAX / 2); }), HasSubstr("column 9: integer overflow"));
  EXPECT_TRUE(eval("1.0 / 0 > 1e300"));  // floats follow IEEE
}

}  // namespace trigger_expression_test
}  // namespace strata::insitu
