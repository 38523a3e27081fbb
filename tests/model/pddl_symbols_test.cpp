#include "model/pddl_symbols.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace auvplan::model;

TEST_CASE("pddl_symbol spells every operator as PDDL 2.1 does") {
  CHECK(std::string(pddl_symbol(ArithmeticOp::Add)) == "+");
  CHECK(std::string(pddl_symbol(ArithmeticOp::Subtract)) == "-");
  CHECK(std::string(pddl_symbol(ArithmeticOp::Negate)) == "-");
  CHECK(std::string(pddl_symbol(ArithmeticOp::Multiply)) == "*");
  CHECK(std::string(pddl_symbol(ArithmeticOp::Divide)) == "/");
  CHECK(std::string(pddl_symbol(Comparison::Less)) == "<");
  CHECK(std::string(pddl_symbol(Comparison::LessEqual)) == "<=");
  CHECK(std::string(pddl_symbol(Comparison::Equal)) == "=");
  CHECK(std::string(pddl_symbol(Comparison::GreaterEqual)) == ">=");
  CHECK(std::string(pddl_symbol(Comparison::Greater)) == ">");
  CHECK(std::string(pddl_symbol(NumericOp::Assign)) == "assign");
  CHECK(std::string(pddl_symbol(NumericOp::Increase)) == "increase");
  CHECK(std::string(pddl_symbol(NumericOp::Decrease)) == "decrease");
  CHECK(std::string(pddl_symbol(NumericOp::ScaleUp)) == "scale-up");
  CHECK(std::string(pddl_symbol(NumericOp::ScaleDown)) == "scale-down");
  CHECK(std::string(pddl_symbol(Condition::Kind::And)) == "and");
  CHECK(std::string(pddl_symbol(Condition::Kind::Or)) == "or");
  CHECK(std::string(pddl_symbol(Condition::Kind::Not)) == "not");
  CHECK(std::string(pddl_symbol(Condition::Kind::Imply)) == "imply");
  CHECK(std::string(pddl_symbol(Condition::Kind::Exists)) == "exists");
  CHECK(std::string(pddl_symbol(Condition::Kind::Forall)) == "forall");
  // Kinds without a connective.
  for (const auto k : {Condition::Kind::True, Condition::Kind::Atom, Condition::Kind::TermEqual, Condition::Kind::Compare})
    CHECK(std::string(pddl_symbol(k)).empty());
}
