#include "model/ground_printing.hpp"

#include <doctest/doctest.h>

using namespace auvplan::model;

namespace {

GroundExpression constant(const char* text) {
  GroundExpression e;
  e.constant = Number::parse(text);
  return e;
}

GroundExpression variable(VariableId v) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Variable;
  e.variable = v;
  return e;
}

GroundExpression arithmetic(ArithmeticOp op, std::vector<GroundExpression> operands) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Arithmetic;
  e.op = op;
  e.operands = std::move(operands);
  return e;
}

GroundTask names_task() {
  GroundTask t;
  t.propositions = {"(auv_at wp0)", "(auv_at wp1)", "(surveyed l0)"};
  t.numeric_variables = {"(total_time)", "(total_uncertainty)"};
  return t;
}

}  // namespace

TEST_CASE("expressions print with names and exact canonical constants") {
  const GroundTask t = names_task();
  const GroundNames names(t);
  CHECK(to_string(constant("31.080"), names) == "31.08");
  CHECK(to_string(variable(1), names) == "(total_uncertainty)");
  const auto e =
      arithmetic(ArithmeticOp::Divide,
                 {arithmetic(ArithmeticOp::Add,
                             {constant("356.27"), arithmetic(ArithmeticOp::Multiply, {constant("2"), variable(1)})}),
                  constant("1.2")});
  CHECK(to_string(e, names) == "(/ (+ 356.27 (* 2 (total_uncertainty))) 1.2)");
  CHECK(to_string(arithmetic(ArithmeticOp::Negate, {variable(0)}), names) == "(- (total_time))");
  CHECK(to_string(variable(7), names) == "(?variable 7)");  // out of range: visible, no crash
}

TEST_CASE("conjunctions, effects and actions print like PDDL") {
  const GroundTask t = names_task();
  const GroundNames names(t);
  GroundConjunction c;
  CHECK(to_string(c, names) == "(and)");
  c.positive = {0};
  CHECK(to_string(c, names) == "(auv_at wp0)");
  c.negative = {2};
  c.numeric.push_back(NumericCondition{Comparison::Less, variable(1), constant("100")});
  CHECK(to_string(c, names) == "(and (auv_at wp0) (not (surveyed l0)) (< (total_uncertainty) 100))");

  GroundAction a;
  a.schema = "survey";
  a.arguments = {"wp0", "wp1"};
  a.precondition = c;
  a.effects.add = {1, 2};
  a.effects.del = {0};
  a.effects.numeric.push_back(NumericEffect{NumericOp::Increase, 0, constant("296.89")});
  ConditionalEffect ce;
  ce.condition.positive = {2};
  ce.effects.numeric.push_back(NumericEffect{NumericOp::ScaleDown, 1, constant("2")});
  a.conditional_effects.push_back(ce);
  CHECK(to_string(a.effects, names) ==
        "(and (auv_at wp1) (surveyed l0) (not (auv_at wp0)) (increase (total_time) 296.89))");
  CHECK(to_string(a, names) ==
        "(survey wp0 wp1)\n"
        "  :precondition (and (auv_at wp0) (not (surveyed l0)) (< (total_uncertainty) 100))\n"
        "  :effect (and (auv_at wp1) (surveyed l0) (not (auv_at wp0)) (increase (total_time) 296.89))\n"
        "  (when (surveyed l0) (scale-down (total_uncertainty) 2))\n");
}

TEST_CASE("operators and comparisons have their PDDL spelling") {
  CHECK(to_string(Comparison::LessEqual) == "<=");
  CHECK(to_string(Comparison::Equal) == "=");
  CHECK(to_string(Comparison::Greater) == ">");
  CHECK(to_string(NumericOp::ScaleUp) == "scale-up");
  CHECK(to_string(NumericOp::Decrease) == "decrease");
}
