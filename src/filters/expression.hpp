// Arithmetic expressions over fields and coordinates, as ParaView's Calculator writes them:
//   sqrt(coordsX^2 + coordsY^2), mag(velocity), velocity_X * 2, max(T, 0.5), -p / 1e5
// Operators + - * / ^ (right-associative, above unary minus: -x^2 is -(x^2)); functions
// sqrt abs exp log log10 sin cos tan asin acos atan floor ceil, min max pow (two arguments)
// and mag (a vector's length); the constant pi; names of fields (in double quotes when
// they hold other characters than letters, digits and _), a component as NAME_X, NAME_Y,
// NAME_Z, and the coordinates coordsX, coordsY, coordsZ.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace strata::filters {

/// Values of the names an expression uses, one tuple per point or cell.
class ExpressionInputs {
 public:
  virtual ~ExpressionInputs() = default;
  virtual std::size_t size() const = 0;
  /// Components of the named input, or 0 when there is none of that name.
  virtual int components(std::string_view name) const = 0;
  /// Component c of every tuple of the named input.
  virtual std::vector<double> values(std::string_view name, int component) const = 0;
};

class Expression {
 public:
  /// Parses `text`; a syntax error is a strata::Error naming the position.
  static Expression parse(std::string_view text);
  /// The value at every tuple of `inputs` (Float64). Unknown names and vectors used as
  /// numbers are errors naming them.
  std::vector<double> evaluate(const ExpressionInputs& inputs) const;

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::string text_;
};

}  // namespace strata::filters
