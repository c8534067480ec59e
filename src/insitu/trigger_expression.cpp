#include "insitu/trigger_expression.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>

#include "core/error.hpp"

namespace strata::insitu {

struct TriggerExpression::Term {
  enum class Op {
    Integer,
    Float,
    Bool,
    Cycle,
    Time,
    Reduce,
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    And,
    Or,
    Not
  };
  enum class Type { Integer, Float, Bool };
  Op op = Op::Integer;
  Type type = Type::Integer;
  std::size_t column = 1;  ///< where the term (or its operator) starts, for messages
  std::int64_t integer = 0;
  double number = 0;
  bool boolean = false;
  Reduction reduction = Reduction::Max;
  std::string field;
  std::shared_ptr<const Term> left, right;  ///< operands (right only for binary operators)
};

namespace trigger_expression_detail {

using Term = TriggerExpression::Term;
using TermPtr = std::shared_ptr<const Term>;

struct Token {
  enum class Kind { Integer, Float, Name, String, Symbol, End } kind = Kind::End;
  std::string text;  ///< the name, the string's contents, the symbol, or the number as written
  std::size_t column = 1;
};

std::string_view type_name(Term::Type type) {
  switch (type) {
    case Term::Type::Integer:
      return "an integer";
    case Term::Type::Float:
      return "a float";
    case Term::Type::Bool:
      return "true or false";
  }
  return "?";
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view label) : text_(text), label_(label) { advance(); }

  TermPtr parse_condition() {
    if (token_.kind == Token::Kind::End) error(1, "the condition is empty");
    TermPtr root = parse_or();
    if (token_.kind != Token::Kind::End)
      error(token_.column, "unexpected '{}' after the end of the condition", token_.text);
    if (root->type != Term::Type::Bool)
      error(1, "the condition must be true or false, got {} (compare it: cycle() % 10 == 0)", type_name(root->type));
    return root;
  }

  std::vector<std::string> fields;

 private:
  template <class... Args>
  [[noreturn]] void error(std::size_t column, fmt::format_string<Args...> format, Args&&... args) const {
    fail("{}: column {}: {}", label_, column, fmt::format(format, std::forward<Args>(args)...));
  }

  bool is_symbol(std::string_view symbol) const { return token_.kind == Token::Kind::Symbol && token_.text == symbol; }
  bool is_name(std::string_view name) const { return token_.kind == Token::Kind::Name && token_.text == name; }
  std::string describe(const Token& token) const {
    return token.kind == Token::Kind::End ? std::string("the end") : fmt::format("'{}'", token.text);
  }
  void expect_symbol(std::string_view symbol) {
    if (!is_symbol(symbol)) error(token_.column, "expected '{}', got {}", symbol, describe(token_));
    advance();
  }

  // --- Lexer ---------------------------------------------------------------------------
  void advance() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    token_ = Token{};
    token_.column = at_ + 1;
    if (at_ >= text_.size()) return;
    const char c = text_[at_];
    const auto next = [&](std::size_t k) { return at_ + k < text_.size() ? text_[at_ + k] : '\0'; };
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && std::isdigit(static_cast<unsigned char>(next(1))))) {
      lex_number();
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = at_;
      while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_')) ++at_;
      token_.kind = Token::Kind::Name;
      token_.text = std::string(text_.substr(start, at_ - start));
    } else if (c == '\'' || c == '"') {
      const std::size_t close = text_.find(c, at_ + 1);
      if (close == std::string_view::npos) error(token_.column, "the string has no closing {}", c);
      token_.kind = Token::Kind::String;
      token_.text = std::string(text_.substr(at_ + 1, close - at_ - 1));
      at_ = close + 1;
    } else {
      const std::string_view two = text_.substr(at_, 2);
      if (two == "&&" || two == "||")
        error(token_.column, "'{}' is not in Ascent's expression language: write '{}'", two,
              two == "&&" ? "and" : "or");
      if (two == "==" || two == "!=" || two == "<=" || two == ">=") {
        token_.kind = Token::Kind::Symbol;
        token_.text = std::string(two);
        at_ += 2;
        return;
      }
      if (c == '!') error(token_.column, "'!' is not in Ascent's expression language: write 'not'");
      if (c == '=') error(token_.column, "'=' does not compare: write '=='");
      if (std::string_view("+-*/%<>(),").find(c) == std::string_view::npos)
        error(token_.column, "unexpected character '{}'", c);
      token_.kind = Token::Kind::Symbol;
      token_.text = std::string(1, c);
      ++at_;
    }
  }

  void lex_number() {
    const std::size_t start = at_;
    const auto digits = [&] {
      while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) ++at_;
    };
    bool is_float = false;
    digits();
    if (at_ < text_.size() && text_[at_] == '.') {
      is_float = true;
      ++at_;
      digits();
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      std::size_t exponent = at_ + 1;
      if (exponent < text_.size() && (text_[exponent] == '+' || text_[exponent] == '-')) ++exponent;
      if (exponent < text_.size() && std::isdigit(static_cast<unsigned char>(text_[exponent]))) {
        is_float = true;
        at_ = exponent;
        digits();
      }
    }
    token_.kind = is_float ? Token::Kind::Float : Token::Kind::Integer;
    token_.text = std::string(text_.substr(start, at_ - start));
  }

  // --- Grammar -------------------------------------------------------------------------
  static TermPtr make(Term term) { return std::make_shared<const Term>(std::move(term)); }

  TermPtr logical(Term::Op op, std::size_t column, TermPtr left, TermPtr right, std::string_view spelling) const {
    for (const TermPtr& side : {left, right})
      if (side != nullptr && side->type != Term::Type::Bool)
        error(column, "'{}' needs true or false on {}, got {}", spelling, right ? "both sides" : "its right",
              type_name(side->type));
    Term term;
    term.op = op;
    term.type = Term::Type::Bool;
    term.column = column;
    term.left = std::move(left);
    term.right = std::move(right);
    return make(std::move(term));
  }

  TermPtr parse_or() {
    TermPtr left = parse_and();
    while (is_name("or")) {
      const std::size_t column = token_.column;
      advance();
      left = logical(Term::Op::Or, column, left, parse_and(), "or");
    }
    return left;
  }

  TermPtr parse_and() {
    TermPtr left = parse_not();
    while (is_name("and")) {
      const std::size_t column = token_.column;
      advance();
      left = logical(Term::Op::And, column, left, parse_not(), "and");
    }
    return left;
  }

  TermPtr parse_not() {
    if (is_name("not")) {
      const std::size_t column = token_.column;
      advance();
      return logical(Term::Op::Not, column, parse_not(), nullptr, "not");
    }
    return parse_comparison();
  }

  TermPtr parse_comparison() {
    TermPtr left = parse_sum();
    static constexpr std::pair<std::string_view, Term::Op> kOps[] = {{"==", Term::Op::Eq}, {"!=", Term::Op::Ne},
                                                                     {"<", Term::Op::Lt},  {"<=", Term::Op::Le},
                                                                     {">", Term::Op::Gt},  {">=", Term::Op::Ge}};
    for (const auto& [symbol, op] : kOps) {
      if (!is_symbol(symbol)) continue;
      const std::size_t column = token_.column;
      advance();
      TermPtr right = parse_sum();
      const bool equality = op == Term::Op::Eq || op == Term::Op::Ne;
      const bool left_bool = left->type == Term::Type::Bool, right_bool = right->type == Term::Type::Bool;
      if (left_bool != right_bool || (left_bool && !equality))
        error(column, "'{}' cannot compare {} with {}", symbol, type_name(left->type), type_name(right->type));
      for (const auto& [other, unused] : kOps)
        if (is_symbol(other)) error(token_.column, "comparisons do not chain: write (a < b) and (b < c)");
      Term term;
      term.op = op;
      term.type = Term::Type::Bool;
      term.column = column;
      term.left = std::move(left);
      term.right = std::move(right);
      return make(std::move(term));
    }
    return left;
  }

  TermPtr arithmetic(Term::Op op, std::size_t column, TermPtr left, TermPtr right, char symbol) const {
    for (const TermPtr& side : {left, right})
      if (side != nullptr && side->type == Term::Type::Bool)
        error(column, "'{}' needs numbers, got true or false", symbol);
    const bool integers = left->type == Term::Type::Integer && (right == nullptr || right->type == Term::Type::Integer);
    if (op == Term::Op::Mod && !integers) error(column, "'%' needs integers, got a float");
    Term term;
    term.op = op;
    term.type = integers ? Term::Type::Integer : Term::Type::Float;
    term.column = column;
    term.left = std::move(left);
    term.right = std::move(right);
    return make(std::move(term));
  }

  TermPtr parse_sum() {
    TermPtr left = parse_product();
    while (is_symbol("+") || is_symbol("-")) {
      const char symbol = token_.text[0];
      const std::size_t column = token_.column;
      advance();
      left = arithmetic(symbol == '+' ? Term::Op::Add : Term::Op::Sub, column, left, parse_product(), symbol);
    }
    return left;
  }

  TermPtr parse_product() {
    TermPtr left = parse_unary();
    while (is_symbol("*") || is_symbol("/") || is_symbol("%")) {
      const char symbol = token_.text[0];
      const std::size_t column = token_.column;
      advance();
      const Term::Op op = symbol == '*' ? Term::Op::Mul : (symbol == '/' ? Term::Op::Div : Term::Op::Mod);
      left = arithmetic(op, column, left, parse_unary(), symbol);
    }
    return left;
  }

  TermPtr parse_unary() {
    if (is_symbol("-")) {
      const std::size_t column = token_.column;
      advance();
      return arithmetic(Term::Op::Neg, column, parse_unary(), nullptr, '-');
    }
    if (is_symbol("+")) advance();
    return parse_primary();
  }

  TermPtr parse_primary() {
    Term term;
    term.column = token_.column;
    switch (token_.kind) {
      case Token::Kind::Integer: {
        char* end = nullptr;
        errno = 0;
        const long long value = std::strtoll(token_.text.c_str(), &end, 10);
        if (errno == ERANGE) error(term.column, "{} does not fit an int64", token_.text);
        term.op = Term::Op::Integer;
        term.type = Term::Type::Integer;
        term.integer = value;
        advance();
        return make(std::move(term));
      }
      case Token::Kind::Float:
        term.op = Term::Op::Float;
        term.type = Term::Type::Float;
        term.number = std::strtod(token_.text.c_str(), nullptr);
        advance();
        return make(std::move(term));
      case Token::Kind::Name:
        return parse_name();
      case Token::Kind::Symbol:
        if (is_symbol("(")) {
          advance();
          TermPtr inner = parse_or();
          expect_symbol(")");
          return inner;
        }
        error(term.column, "expected a value, got {}", describe(token_));
      case Token::Kind::String:
        error(term.column, "a string ('{}') is only a field's name: max(field('{}'))", token_.text, token_.text);
      case Token::Kind::End:
        break;
    }
    error(term.column, "expected a value, got the end");
  }

  TermPtr parse_name() {
    Term term;
    term.column = token_.column;
    const std::string name = token_.text;
    if (name == "True" || name == "False") {
      advance();
      term.op = Term::Op::Bool;
      term.type = Term::Type::Bool;
      term.boolean = name == "True";
      return make(std::move(term));
    }
    if (name == "and" || name == "or" || name == "not") error(term.column, "expected a value, got '{}'", name);
    advance();
    if (!is_symbol("(")) {
      if (name == "true" || name == "false")
        error(term.column, "write '{}' as Ascent does: {}", name, name == "true" ? "True" : "False");
      error(term.column,
            "unknown name '{}' (strata's conditions read cycle(), time() and min/max/avg(field('name')); "
            "queries are not supported)",
            name);
    }
    advance();
    if (name == "cycle" || name == "time") {
      expect_symbol(")");
      term.op = name == "cycle" ? Term::Op::Cycle : Term::Op::Time;
      term.type = name == "cycle" ? Term::Type::Integer : Term::Type::Float;
      return make(std::move(term));
    }
    if (name == "max" || name == "min" || name == "avg") {
      if (!is_name("field")) error(token_.column, "{}() takes field('name'), got {}", name, describe(token_));
      advance();
      expect_symbol("(");
      if (token_.kind != Token::Kind::String)
        error(token_.column, "expected a quoted field name, got {}", describe(token_));
      term.field = token_.text;
      if (term.field.empty()) error(token_.column, "the field name is empty");
      advance();
      expect_symbol(")");
      expect_symbol(")");
      term.op = Term::Op::Reduce;
      term.type = Term::Type::Float;
      term.reduction = name == "max" ? Reduction::Max : (name == "min" ? Reduction::Min : Reduction::Avg);
      bool known = false;
      for (const std::string& f : fields) known = known || f == term.field;
      if (!known) fields.push_back(term.field);
      return make(std::move(term));
    }
    error(term.column,
          "unknown function '{}' (strata's conditions read cycle(), time() and min/max/avg(field('name')))", name);
  }

  std::string_view text_;
  std::string_view label_;
  std::size_t at_ = 0;
  Token token_;
};

struct Value {
  Term::Type type = Term::Type::Integer;
  std::int64_t integer = 0;
  double number = 0;
  bool boolean = false;
  double as_double() const { return type == Term::Type::Integer ? static_cast<double>(integer) : number; }
};

class Evaluator {
 public:
  Evaluator(const ExpressionContext& context, const std::string& label) : context_(context), label_(label) {}

  Value operator()(const Term& term) const {
    Value out;
    out.type = term.type;
    switch (term.op) {
      case Term::Op::Integer:
        out.integer = term.integer;
        return out;
      case Term::Op::Float:
        out.number = term.number;
        return out;
      case Term::Op::Bool:
        out.boolean = term.boolean;
        return out;
      case Term::Op::Cycle:
        out.integer = context_.cycle;
        return out;
      case Term::Op::Time:
        out.number = context_.time;
        return out;
      case Term::Op::Reduce:
        if (!context_.reduce)
          error(term, "no field reductions here ({}(field('{}')))", reduction_name(term.reduction), term.field);
        out.number = context_.reduce(term.field, term.reduction);
        return out;
      case Term::Op::Not:
        out.boolean = !(*this)(*term.left).boolean;
        return out;
      case Term::Op::And:  // (short-circuit: the right side's reductions run only when needed)
        out.boolean = (*this)(*term.left).boolean && (*this)(*term.right).boolean;
        return out;
      case Term::Op::Or:
        out.boolean = (*this)(*term.left).boolean || (*this)(*term.right).boolean;
        return out;
      default:
        break;
    }
    const Value a = (*this)(*term.left);
    if (term.op == Term::Op::Neg) {
      if (term.type == Term::Type::Integer) {
        if (__builtin_sub_overflow(std::int64_t{0}, a.integer, &out.integer)) error(term, "integer overflow");
      } else {
        out.number = -a.number;
      }
      return out;
    }
    const Value b = (*this)(*term.right);
    switch (term.op) {
      case Term::Op::Eq:
      case Term::Op::Ne:
      case Term::Op::Lt:
      case Term::Op::Le:
      case Term::Op::Gt:
      case Term::Op::Ge:
        out.boolean = compare(term.op, a, b);
        return out;
      default:
        break;
    }
    if (term.type == Term::Type::Integer) {
      bool overflow = false;
      switch (term.op) {
        case Term::Op::Add:
          overflow = __builtin_add_overflow(a.integer, b.integer, &out.integer);
          break;
        case Term::Op::Sub:
          overflow = __builtin_sub_overflow(a.integer, b.integer, &out.integer);
          break;
        case Term::Op::Mul:
          overflow = __builtin_mul_overflow(a.integer, b.integer, &out.integer);
          break;
        case Term::Op::Div:
        case Term::Op::Mod:
          if (b.integer == 0) error(term, "integer {} by zero", term.op == Term::Op::Div ? "division" : "remainder");
          if (a.integer == INT64_MIN && b.integer == -1) {
            overflow = term.op == Term::Op::Div;
            out.integer = 0;
          } else {
            out.integer = term.op == Term::Op::Div ? a.integer / b.integer : a.integer % b.integer;
          }
          break;
        default:
          break;
      }
      if (overflow) error(term, "integer overflow");
      return out;
    }
    const double x = a.as_double(), y = b.as_double();
    switch (term.op) {
      case Term::Op::Add:
        out.number = x + y;
        break;
      case Term::Op::Sub:
        out.number = x - y;
        break;
      case Term::Op::Mul:
        out.number = x * y;
        break;
      case Term::Op::Div:
        out.number = x / y;
        break;
      default:
        break;
    }
    return out;
  }

 private:
  static bool compare(Term::Op op, const Value& a, const Value& b) {
    if (a.type == Term::Type::Bool) return op == Term::Op::Eq ? a.boolean == b.boolean : a.boolean != b.boolean;
    if (a.type == Term::Type::Integer && b.type == Term::Type::Integer) return order(op, a.integer, b.integer);
    return order(op, a.as_double(), b.as_double());
  }
  template <class T>
  static bool order(Term::Op op, T x, T y) {
    switch (op) {
      case Term::Op::Eq:
        return x == y;
      case Term::Op::Ne:
        return x != y;
      case Term::Op::Lt:
        return x < y;
      case Term::Op::Le:
        return x <= y;
      case Term::Op::Gt:
        return x > y;
      default:
        return x >= y;
    }
  }
  template <class... Args>
  [[noreturn]] void error(const Term& term, fmt::format_string<Args...> format, Args&&... args) const {
    fail("{}: column {}: {}", label_, term.column, fmt::format(format, std::forward<Args>(args)...));
  }

  const ExpressionContext& context_;
  const std::string& label_;
};

}  // namespace trigger_expression_detail

std::string_view reduction_name(Reduction reduction) {
  switch (reduction) {
    case Reduction::Min:
      return "min";
    case Reduction::Max:
      return "max";
    case Reduction::Avg:
      return "avg";
  }
  return "?";
}

TriggerExpression TriggerExpression::parse(std::string_view text, std::string_view label) {
  trigger_expression_detail::Parser parser(text, label);
  TriggerExpression expression;
  expression.root_ = parser.parse_condition();
  expression.text_ = std::string(text);
  expression.label_ = std::string(label);
  expression.fields_ = std::move(parser.fields);
  return expression;
}

bool TriggerExpression::evaluate(const ExpressionContext& context) const {
  if (root_ == nullptr) fail("{}: the condition is empty", label_.empty() ? "condition" : label_);
  return trigger_expression_detail::Evaluator(context, label_)(*root_).boolean;
}

}  // namespace strata::insitu
