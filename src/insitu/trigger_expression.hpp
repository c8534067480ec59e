// TriggerExpression: the subset of Ascent's expression language that a trigger's condition
// may use, parsed once (when the actions are read) and evaluated at every execute.
//
//   literals        integers (42), floats (0.5, 1e300), True, False
//   state           cycle() (an integer), time() (a float)
//   reductions      max(field('name')), min(field('name')), avg(field('name')) (floats; the
//                   field name quoted with ' or ")
//   arithmetic      + - * / % and unary -; integers stay integers (/ truncates, % needs
//                   integers), a float operand makes a float
//   comparisons     == != < <= > >= (not chained: `1 < x < 2` is an error)
//   logic           and, or, not (Ascent's spellings; && || ! are refused)
//   grouping        ( )
// Precedence, lowest first: or, and, not, comparisons, + -, * / %, unary -.
//
// Types are checked when parsing: the whole condition must be true or false (`cycle()` alone
// is an error), `and`/`or`/`not` take conditions and arithmetic takes numbers. Errors name
// the column (1-based): "condition: column 7: expected ')'".
//
// Evaluation short-circuits `and` and `or`, so a field reduction is computed only when it is
// reached; ExpressionContext::reduce supplies it (the Session reduces over all ranks, so
// every rank gets the same answer and takes the same branches).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace strata::insitu {

/// A reduction of a field over the whole mesh (all ranks).
enum class Reduction { Min, Max, Avg };
/// "min", "max" or "avg".
std::string_view reduction_name(Reduction reduction);

/// What a condition reads: the step's cycle and time, and the field reductions.
struct ExpressionContext {
  std::int64_t cycle = 0;
  double time = 0;
  std::function<double(std::string_view field, Reduction reduction)> reduce;
};

class TriggerExpression {
 public:
  /// Parses and type-checks `text`; errors start with `label` ("condition: column 7: ...").
  static TriggerExpression parse(std::string_view text, std::string_view label = "condition");

  /// The condition's value. Throws strata::Error (starting with the label) on an integer
  /// division or remainder by zero, an integer overflow, or a context without `reduce` when
  /// a reduction is reached.
  bool evaluate(const ExpressionContext& context) const;

  /// The text it was parsed from.
  const std::string& text() const { return text_; }
  /// The fields it reduces, each once, in the order they appear.
  const std::vector<std::string>& fields() const { return fields_; }

  struct Term;  ///< a node of the syntax tree (trigger_expression.cpp)

 private:
  std::shared_ptr<const Term> root_;
  std::string text_;
  std::string label_;
  std::vector<std::string> fields_;
};

}  // namespace strata::insitu
