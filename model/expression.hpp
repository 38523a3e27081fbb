#pragma once
// Numeric expressions of PDDL 2.1: constants, fluent terms, + - * / and unary minus.
#include <string>
#include <vector>

#include "model/number.hpp"
#include "model/term.hpp"

namespace auvplan::model {

enum class ArithmeticOp { Add, Subtract, Multiply, Divide, Negate };

// A fluent applied to terms, e.g. (time_transit ?from ?to); also used for ground heads.
struct FluentTerm {
  std::string function;
  std::vector<Term> arguments;
  friend bool operator==(const FluentTerm&, const FluentTerm&) = default;
};

// A value type (deep copies). Add and Multiply are n-ary (>= 2 operands), Subtract and Divide binary, Negate unary.
struct Expression {
  enum class Kind { Constant, Fluent, Arithmetic };
  Kind kind = Kind::Constant;
  Number constant;                  // Kind::Constant
  FluentTerm fluent;                // Kind::Fluent
  ArithmeticOp op = ArithmeticOp::Add;  // Kind::Arithmetic
  std::vector<Expression> operands;     // Kind::Arithmetic

  static Expression number(Number n);
  static Expression number(std::string_view text);
  static Expression of(FluentTerm f);
  static Expression arithmetic(ArithmeticOp op, std::vector<Expression> operands);

  friend bool operator==(const Expression&, const Expression&) = default;
};

}  // namespace auvplan::model
