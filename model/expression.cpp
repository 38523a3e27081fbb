#include "model/expression.hpp"

namespace auvplan::model {

Expression Expression::number(Number n) {
  Expression e;
  e.kind = Kind::Constant;
  e.constant = std::move(n);
  return e;
}

Expression Expression::number(std::string_view text) { return number(Number::parse(text)); }

Expression Expression::of(FluentTerm f) {
  Expression e;
  e.kind = Kind::Fluent;
  e.fluent = std::move(f);
  return e;
}

Expression Expression::arithmetic(ArithmeticOp op, std::vector<Expression> operands) {
  Expression e;
  e.kind = Kind::Arithmetic;
  e.op = op;
  e.operands = std::move(operands);
  return e;
}

}  // namespace auvplan::model
