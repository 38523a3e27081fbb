#include "model/pddl_symbols.hpp"

namespace auvplan::model {

const char* pddl_symbol(ArithmeticOp op) {
  switch (op) {
    case ArithmeticOp::Add:
      return "+";
    case ArithmeticOp::Subtract:
    case ArithmeticOp::Negate:
      return "-";
    case ArithmeticOp::Multiply:
      return "*";
    case ArithmeticOp::Divide:
      return "/";
  }
  return "?";
}

const char* pddl_symbol(Comparison c) {
  switch (c) {
    case Comparison::Less:
      return "<";
    case Comparison::LessEqual:
      return "<=";
    case Comparison::Equal:
      return "=";
    case Comparison::GreaterEqual:
      return ">=";
    case Comparison::Greater:
      return ">";
  }
  return "?";
}

const char* pddl_symbol(NumericOp op) {
  switch (op) {
    case NumericOp::Assign:
      return "assign";
    case NumericOp::Increase:
      return "increase";
    case NumericOp::Decrease:
      return "decrease";
    case NumericOp::ScaleUp:
      return "scale-up";
    case NumericOp::ScaleDown:
      return "scale-down";
  }
  return "?";
}

const char* pddl_symbol(Condition::Kind kind) {
  switch (kind) {
    case Condition::Kind::And:
      return "and";
    case Condition::Kind::Or:
      return "or";
    case Condition::Kind::Not:
      return "not";
    case Condition::Kind::Imply:
      return "imply";
    case Condition::Kind::Exists:
      return "exists";
    case Condition::Kind::Forall:
      return "forall";
    case Condition::Kind::True:
    case Condition::Kind::Atom:
    case Condition::Kind::TermEqual:
    case Condition::Kind::Compare:
      break;
  }
  return "";
}

}  // namespace auvplan::model
