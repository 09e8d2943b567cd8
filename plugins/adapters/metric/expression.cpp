#include "expression.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace basinmesh::adaptation {

// Recursive descent: sum := product (('+'|'-') product)*; product := unary (('*'|'/') unary)*;
// unary := '-' unary | power; power := atom ('^' unary)?; atom := number | name | name '(' args ')' | '(' sum ')'.
class ExpressionParser {
 public:
  ExpressionParser(Expression& e, const std::string& text) : e_(e), s_(text) {}

  void parse() {
    sum();
    skip();
    if (at_ < s_.size()) fail("an operator or the end");
    // The stack depth the program needs, so evaluation can use a fixed array.
    std::size_t depth = 0;
    for (const auto& step : e_.program_) {
      switch (step.op) {
        case Expression::Op::number:
        case Expression::Op::x:
        case Expression::Op::y:
          ++depth;
          break;
        case Expression::Op::neg:
        case Expression::Op::call1:
          break;
        default:
          --depth;
      }
      e_.depth_ = std::max(e_.depth_, depth);
    }
    if (e_.depth_ > 64) fail("an expression nested less deeply (at most 64 values pending)");
  }

 private:
  void skip() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_])) != 0) ++at_;
  }
  bool accept(char c) {
    skip();
    if (at_ < s_.size() && s_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw std::invalid_argument("expression: at character " + std::to_string(at_ + 1) + " of '" + std::string(s_) +
                                "': expected " + expected);
  }
  void emit(Expression::Op op) { e_.program_.push_back({op}); }

  // One level of left-associative operators: operand (op operand)*.
  template <class Operand>
  void level(char first, Expression::Op first_op, char second, Expression::Op second_op, Operand operand) {
    (this->*operand)();
    for (;;) {
      const bool is_first = accept(first);
      if (!is_first && !accept(second)) return;
      (this->*operand)();
      emit(is_first ? first_op : second_op);
    }
  }
  void sum() { level('+', Expression::Op::add, '-', Expression::Op::sub, &ExpressionParser::product); }
  void product() { level('*', Expression::Op::mul, '/', Expression::Op::div, &ExpressionParser::unary); }
  void unary() {
    if (accept('-')) {
      unary();
      emit(Expression::Op::neg);
      return;
    }
    accept('+');
    power();
  }
  void power() {
    atom();
    if (accept('^')) {
      unary();
      emit(Expression::Op::pow);
    }
  }
  void atom() {
    skip();
    if (at_ >= s_.size()) fail("a number, x, y, a function or '('");
    if (accept('(')) {
      sum();
      if (!accept(')')) fail("')'");
      return;
    }
    const char c = s_[at_];
    if ((std::isdigit(static_cast<unsigned char>(c)) != 0) || c == '.') {
      const char* start = s_.data() + at_;
      char* end = nullptr;
      const double v = std::strtod(start, &end);
      if (end == start) fail("a number");
      at_ += static_cast<std::size_t>(end - start);
      e_.program_.push_back({Expression::Op::number, v});
      return;
    }
    const std::size_t begin = at_;
    while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) != 0 || s_[at_] == '_')) ++at_;
    const std::string_view name = s_.substr(begin, at_ - begin);
    if (name.empty()) fail("a number, x, y, a function or '('");
    if (name == "x") return emit(Expression::Op::x);
    if (name == "y") return emit(Expression::Op::y);
    if (name == "pi") return e_.program_.push_back({Expression::Op::number, std::numbers::pi});
    using F1 = double (*)(double);
    using F2 = double (*)(double, double);
    static const std::array<std::pair<std::string_view, F1>, 14> one{
        {{"sin", [](double v) { return std::sin(v); }},
         {"cos", [](double v) { return std::cos(v); }},
         {"tan", [](double v) { return std::tan(v); }},
         {"asin", [](double v) { return std::asin(v); }},
         {"acos", [](double v) { return std::acos(v); }},
         {"atan", [](double v) { return std::atan(v); }},
         {"exp", [](double v) { return std::exp(v); }},
         {"log", [](double v) { return std::log(v); }},
         {"sqrt", [](double v) { return std::sqrt(v); }},
         {"abs", [](double v) { return std::abs(v); }},
         {"tanh", [](double v) { return std::tanh(v); }},
         {"sinh", [](double v) { return std::sinh(v); }},
         {"cosh", [](double v) { return std::cosh(v); }},
         {"floor", [](double v) { return std::floor(v); }}}};
    static const std::array<std::pair<std::string_view, F2>, 4> two{
        {{"atan2", [](double a, double b) { return std::atan2(a, b); }},
         {"pow", [](double a, double b) { return std::pow(a, b); }},
         {"min", [](double a, double b) { return std::min(a, b); }},
         {"max", [](double a, double b) { return std::max(a, b); }}}};
    for (const auto& [n, f] : one)
      if (n == name) {
        if (!accept('(')) fail("'(' after " + std::string(name));
        sum();
        if (!accept(')')) fail("')' after the argument of " + std::string(name));
        e_.program_.push_back({Expression::Op::call1, 0, f});
        return;
      }
    for (const auto& [n, f] : two)
      if (n == name) {
        if (!accept('(')) fail("'(' after " + std::string(name));
        sum();
        if (!accept(',')) fail("',' between the two arguments of " + std::string(name));
        sum();
        if (!accept(')')) fail("')' after the arguments of " + std::string(name));
        e_.program_.push_back({Expression::Op::call2, 0, nullptr, f});
        return;
      }
    at_ = begin;
    fail("x, y, pi or a known function (not '" + std::string(name) + "')");
  }

  Expression& e_;
  std::string_view s_;
  std::size_t at_ = 0;
};

Expression::Expression(const std::string& text) : text_(text) { ExpressionParser(*this, text_).parse(); }

double Expression::operator()(double x, double y) const {
  std::array<double, 64> stack{};
  std::size_t top = 0;
  for (const auto& step : program_) {
    switch (step.op) {
      case Op::number:
        stack[top++] = step.value;
        break;
      case Op::x:
        stack[top++] = x;
        break;
      case Op::y:
        stack[top++] = y;
        break;
      case Op::add:
        --top;
        stack[top - 1] += stack[top];
        break;
      case Op::sub:
        --top;
        stack[top - 1] -= stack[top];
        break;
      case Op::mul:
        --top;
        stack[top - 1] *= stack[top];
        break;
      case Op::div:
        --top;
        stack[top - 1] /= stack[top];
        break;
      case Op::pow:
        --top;
        stack[top - 1] = std::pow(stack[top - 1], stack[top]);
        break;
      case Op::neg:
        stack[top - 1] = -stack[top - 1];
        break;
      case Op::call1:
        stack[top - 1] = step.f1(stack[top - 1]);
        break;
      case Op::call2:
        --top;
        stack[top - 1] = step.f2(stack[top - 1], stack[top]);
        break;
    }
  }
  return stack[0];
}

}  // namespace basinmesh::adaptation
