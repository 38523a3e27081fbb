#pragma once
// A GroundExpression compiled to a postfix program over state slots (doubles), evaluated without allocation,
// plus its linear form when it is linear. Undefined values are NaN and propagate; callers treat a non-finite
// result as "undefined" (the action reading it is inapplicable).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "model/ground_task.hpp"
#include "planner/interval.hpp"

namespace auvplan::planner {

// The double the planner computes with for a PDDL number; throws model::InputError when it is beyond the range of a
// double (such as 1e400, which the exact validator handles but the search would silently treat as inapplicable).
double planner_value(const model::Number& n);

// sum(coefficient * variable) + constant over model variable ids.
struct LinearForm {
  double constant = 0.0;
  std::vector<std::pair<int, double>> terms;  // (variable, coefficient), variables distinct, coefficients non-zero
  double coefficient(int variable) const;
};

// The linear form of `e` over model variable ids, or nullopt if `e` is not linear (a product or quotient of variables).
std::optional<LinearForm> linear_form(const model::GroundExpression& e);
// The linear form of a numeric condition's lhs - rhs, or nullopt if it is not linear.
std::optional<LinearForm> difference_form(const model::NumericCondition& condition);
// The signs s for which the comparison implies s * (lhs - rhs) >= 0: {+1} for > and >=, {-1} for < and <=, {+1, -1}
// for =.
std::vector<double> implied_signs(model::Comparison comparison);

class CompiledExpression {
public:
  enum class Op : std::uint8_t { Constant, Load, Add, Subtract, Multiply, Divide, Negate };
  struct Instruction {
    Op op = Op::Constant;
    int slot = -1;       // Load
    double value = 0.0;  // Constant
  };
  static constexpr int kMaxDepth = 64;

  CompiledExpression() = default;  // the constant 0
  static CompiledExpression constant(double v);
  // slot_of[v] maps a model variable id to the state slot holding it; a variable mapped to -1 is an error
  // (InputError). Throws InputError when the expression nests deeper than kMaxDepth.
  static CompiledExpression compile(const model::GroundExpression& e, std::span<const int> slot_of);

  double evaluate(const double* values) const;
  Interval evaluate(const Interval* bounds) const;
  bool is_constant() const { return program_.size() == 1 && program_[0].op == Op::Constant; }
  double constant_value() const { return program_.front().value; }
  const std::vector<Instruction>& program() const { return program_; }
  // Slots read, sorted and distinct.
  std::vector<int> slots() const;

private:
  std::vector<Instruction> program_{Instruction{}};
};

}  // namespace auvplan::planner
