#pragma once
// The PDDL spelling of the model's operators, in one place: the writer, the ground printer and the validator's
// messages all print formulas with these.
#include "model/condition.hpp"
#include "model/effect.hpp"
#include "model/expression.hpp"

namespace auvplan::model {

const char* pddl_symbol(ArithmeticOp op);  // "+", "-" (Subtract and Negate), "*", "/"
const char* pddl_symbol(Comparison c);     // "<", "<=", "=", ">=", ">"
const char* pddl_symbol(NumericOp op);     // "assign", "increase", "decrease", "scale-up", "scale-down"
// The connective of a compound condition: "and", "or", "not", "imply", "exists", "forall"; "" for True, Atom,
// TermEqual and Compare, which have none.
const char* pddl_symbol(Condition::Kind kind);

}  // namespace auvplan::model
