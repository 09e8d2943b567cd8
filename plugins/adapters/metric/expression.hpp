#pragma once
// A function of x and y written as text, for the stages that adapt to or sample a field:
// "10*x^3 + y^3 + atan2(0.01, sin(5*y) - 2*x)". Numbers, x, y, pi, + - * / ^ (right-associative),
// unary minus, parentheses, and sin cos tan asin acos atan exp log sqrt abs tanh sinh cosh, atan2,
// min, max, pow. Parsed once into a small stack program; evaluating it allocates nothing.
#include <string>
#include <vector>

namespace basinmesh::adaptation {

class Expression {
 public:
  // Throws std::invalid_argument "expression: at character N of 'TEXT': what was expected".
  explicit Expression(const std::string& text);
  [[nodiscard]] double operator()(double x, double y) const;
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  enum class Op : unsigned char { number, x, y, add, sub, mul, div, pow, neg, call1, call2 };
  struct Step {
    Op op;
    double value = 0;                // for number
    double (*f1)(double) = nullptr;  // for call1
    double (*f2)(double, double) = nullptr;
  };
  std::string text_;
  std::vector<Step> program_;
  std::size_t depth_ = 0;  // the evaluation stack's largest size
  friend class ExpressionParser;
};

}  // namespace basinmesh::adaptation
