#include "model/exact_arithmetic.hpp"

#include <boost/multiprecision/cpp_int.hpp>

namespace auvplan::model {

namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;

std::optional<cpp_rational> evaluate(const GroundExpression& e) {
  switch (e.kind) {
    case GroundExpression::Kind::Constant:
      return cpp_rational(cpp_int(e.constant.numerator()), cpp_int(e.constant.denominator()));
    case GroundExpression::Kind::Variable:
      return std::nullopt;
    case GroundExpression::Kind::Arithmetic:
      break;
  }
  std::vector<cpp_rational> values;
  values.reserve(e.operands.size());
  for (const auto& operand : e.operands) {
    auto v = evaluate(operand);
    if (!v) return std::nullopt;
    values.push_back(std::move(*v));
  }
  if (values.empty()) return std::nullopt;
  cpp_rational result = values.front();
  switch (e.op) {
    case ArithmeticOp::Add:
      for (std::size_t i = 1; i < values.size(); ++i) result += values[i];
      return result;
    case ArithmeticOp::Multiply:
      for (std::size_t i = 1; i < values.size(); ++i) result *= values[i];
      return result;
    case ArithmeticOp::Subtract:
      for (std::size_t i = 1; i < values.size(); ++i) result -= values[i];
      return result;
    case ArithmeticOp::Divide:
      for (std::size_t i = 1; i < values.size(); ++i) {
        if (values[i] == 0) return std::nullopt;
        result /= values[i];
      }
      return result;
    case ArithmeticOp::Negate:
      return cpp_rational(-result);
  }
  return std::nullopt;
}

}  // namespace

bool is_constant(const GroundExpression& e) {
  if (e.kind == GroundExpression::Kind::Variable) return false;
  for (const auto& operand : e.operands)
    if (!is_constant(operand)) return false;
  return true;
}

std::optional<bool> compare_exactly(Comparison comparison, const GroundExpression& lhs, const GroundExpression& rhs) {
  const auto a = evaluate(lhs);
  if (!a) return std::nullopt;
  const auto b = evaluate(rhs);
  if (!b) return std::nullopt;
  switch (comparison) {
    case Comparison::Less:
      return *a < *b;
    case Comparison::LessEqual:
      return *a <= *b;
    case Comparison::Equal:
      return *a == *b;
    case Comparison::GreaterEqual:
      return *a >= *b;
    case Comparison::Greater:
      return *a > *b;
  }
  return std::nullopt;
}

}  // namespace auvplan::model
