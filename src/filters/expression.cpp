#include "filters/expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace strata::filters {

// A number, a name (with a component, or -1 for the whole input), or an operation on
// its arguments: a one-character operator, or a function's name.
struct Expression::Node {
  enum Kind { Number, Name, Operation } kind = Number;
  double number = 0;
  std::string name;  ///< the input's name, or the operation
  int component = -1;
  std::vector<std::shared_ptr<const Node>> args;
};

namespace {

using NodePtr = std::shared_ptr<const Expression::Node>;
using Node = Expression::Node;

constexpr std::string_view kUnary[] = {"sqrt", "abs",  "exp",  "log",  "log10", "sin", "cos",
                                       "tan",  "asin", "acos", "atan", "floor", "ceil"};
constexpr std::string_view kBinary[] = {"min", "max", "pow"};

bool is_one_of(std::string_view name, auto const& list) {
  for (std::string_view s : list)
    if (s == name) return true;
  return false;
}

class ExpressionParser {
 public:
  explicit ExpressionParser(std::string_view text) : text_(text) {}

  NodePtr parse() {
    NodePtr root = sum();
    skip_space();
    if (pos_ < text_.size()) error("unexpected '{}'", text_[pos_]);
    return root;
  }

 private:
  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    fail("expression '{}', at character {}: {}", text_, pos_ + 1, fmt::format(format, std::forward<Args>(args)...));
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool take(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  static NodePtr operation(std::string op, std::vector<NodePtr> args) {
    auto node = std::make_shared<Node>();
    node->kind = Node::Operation;
    node->name = std::move(op);
    node->args = std::move(args);
    return node;
  }

  NodePtr sum() {
    NodePtr left = product();
    for (;;) {
      if (take('+'))
        left = operation("+", {left, product()});
      else if (take('-'))
        left = operation("-", {left, product()});
      else
        return left;
    }
  }
  NodePtr product() {
    NodePtr left = unary();
    for (;;) {
      if (take('*'))
        left = operation("*", {left, unary()});
      else if (take('/'))
        left = operation("/", {left, unary()});
      else
        return left;
    }
  }
  NodePtr unary() {
    if (take('-')) return operation("neg", {unary()});
    if (take('+')) return unary();
    return power();
  }
  NodePtr power() {
    NodePtr base = primary();
    if (take('^')) return operation("pow", {base, unary()});
    return base;
  }
  NodePtr primary() {
    skip_space();
    if (pos_ >= text_.size()) error("an operand is missing");
    const char c = text_[pos_];
    if (take('(')) {
      NodePtr inner = sum();
      if (!take(')')) error("')' expected");
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (c == '"') return quoted_name();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return word();
    error("unexpected '{}'", c);
  }
  NodePtr number() {
    auto node = std::make_shared<Node>();
    const char* begin = text_.data() + pos_;
    const auto [end, ec] = std::from_chars(begin, text_.data() + text_.size(), node->number);
    if (ec != std::errc()) error("not a number");
    pos_ += static_cast<std::size_t>(end - begin);
    return node;
  }
  NodePtr quoted_name() {
    const std::size_t close = text_.find('"', pos_ + 1);
    if (close == std::string_view::npos) error("unterminated quoted name");
    auto node = std::make_shared<Node>();
    node->kind = Node::Name;
    node->name = std::string(text_.substr(pos_ + 1, close - pos_ - 1));
    pos_ = close + 1;
    return node;
  }
  NodePtr word() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
    const std::string name(text_.substr(start, pos_ - start));
    if (take('(')) return call(name);
    if (name == "pi") {
      auto node = std::make_shared<Node>();
      node->number = std::numbers::pi;
      return node;
    }
    auto node = std::make_shared<Node>();
    node->kind = Node::Name;
    node->name = name;
    return node;
  }
  NodePtr call(const std::string& name) {
    const bool unary = is_one_of(name, kUnary) || name == "mag";
    if (!unary && !is_one_of(name, kBinary)) error("unknown function '{}'", name);
    std::vector<NodePtr> args{sum()};
    if (!unary) {
      if (!take(',')) error("{}() takes two arguments", name);
      args.push_back(sum());
    }
    if (!take(')')) error("')' expected after the argument{} of {}()", unary ? "" : "s", name);
    return operation(name, std::move(args));
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

// The arithmetic of an operation (b is 0 for one argument), looked up once per node rather
// than once per tuple.
using Operation = double (*)(double, double);
Operation operation_of(std::string_view op) {
  struct Entry {
    std::string_view name;
    Operation f;
  };
  static constexpr Entry kOperations[] = {
      {"+", [](double a, double b) { return a + b; }},
      {"-", [](double a, double b) { return a - b; }},
      {"*", [](double a, double b) { return a * b; }},
      {"/", [](double a, double b) { return a / b; }},
      {"pow", [](double a, double b) { return std::pow(a, b); }},
      {"min", [](double a, double b) { return std::min(a, b); }},
      {"max", [](double a, double b) { return std::max(a, b); }},
      {"neg", [](double a, double) { return -a; }},
      {"sqrt", [](double a, double) { return std::sqrt(a); }},
      {"abs", [](double a, double) { return std::abs(a); }},
      {"exp", [](double a, double) { return std::exp(a); }},
      {"log", [](double a, double) { return std::log(a); }},
      {"log10", [](double a, double) { return std::log10(a); }},
      {"sin", [](double a, double) { return std::sin(a); }},
      {"cos", [](double a, double) { return std::cos(a); }},
      {"tan", [](double a, double) { return std::tan(a); }},
      {"asin", [](double a, double) { return std::asin(a); }},
      {"acos", [](double a, double) { return std::acos(a); }},
      {"atan", [](double a, double) { return std::atan(a); }},
      {"floor", [](double a, double) { return std::floor(a); }},
      {"ceil", [](double a, double) { return std::ceil(a); }},
  };
  for (const Entry& e : kOperations)
    if (e.name == op) return e.f;
  fail("expression: unknown operation '{}'", op);  // (the parser admits no other name)
}

class Evaluator {
 public:
  Evaluator(const ExpressionInputs& inputs, std::string_view text) : inputs_(inputs), text_(text) {}

  std::vector<double> operator()(const Node& node) const {
    const std::size_t n = inputs_.size();
    switch (node.kind) {
      case Node::Number:
        return std::vector<double>(n, node.number);
      case Node::Name:
        return scalar(node.name);
      case Node::Operation:
        break;
    }
    if (node.name == "mag") return magnitude(*node.args[0]);
    const Operation f = operation_of(node.name);
    std::vector<double> a = (*this)(*node.args[0]);
    const std::vector<double> b = node.args.size() > 1 ? (*this)(*node.args[1]) : std::vector<double>(n, 0.0);
    for_each(IndexRange{0, n}, [&](std::size_t i) { a[i] = f(a[i], b[i]); });
    return a;
  }

 private:
  // A one-component input, or component X, Y or Z of a vector named NAME_X ...
  std::vector<double> scalar(const std::string& name) const {
    if (const int nc = inputs_.components(name)) {
      if (nc != 1)
        fail("expression '{}': '{}' has {} components; use mag({}) or {}_X, {}_Y ...", text_, name, nc, name, name,
             name);
      return inputs_.values(name, 0);
    }
    if (name.size() > 2 && name[name.size() - 2] == '_') {
      const std::string stem = name.substr(0, name.size() - 2);
      const int component = std::string_view("XYZ").find(name.back());
      const int nc = inputs_.components(stem);
      if (component >= 0 && nc > component) return inputs_.values(stem, component);
    }
    fail("expression '{}': no field named '{}'", text_, name);
  }
  std::vector<double> magnitude(const Node& arg) const {
    if (arg.kind != Node::Name || inputs_.components(arg.name) == 0) {
      std::vector<double> v = (*this)(arg);
      for (double& x : v) x = std::abs(x);
      return v;
    }
    const int nc = inputs_.components(arg.name);
    std::vector<double> sum(inputs_.size());
    for (int c = 0; c < nc; ++c) {
      const std::vector<double> v = inputs_.values(arg.name, c);
      for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += v[i] * v[i];
    }
    for (double& x : sum) x = std::sqrt(x);
    return sum;
  }

  const ExpressionInputs& inputs_;
  std::string_view text_;
};

}  // namespace

Expression Expression::parse(std::string_view text) {
  if (text.find_first_not_of(" \t") == std::string_view::npos) fail("expression is empty");
  Expression e;
  e.text_ = std::string(text);
  e.root_ = ExpressionParser(e.text_).parse();
  return e;
}

std::vector<double> Expression::evaluate(const ExpressionInputs& inputs) const {
  return Evaluator(inputs, text_)(*root_);
}

}  // namespace strata::filters
