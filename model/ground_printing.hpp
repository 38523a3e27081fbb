#pragma once
// Readable, PDDL-like text for ground conditions, expressions, effects and actions, with the task's names
// ("(>= (fuel plane1) (* 3 2.5))"). Used in error messages and tests.
#include <string>
#include <vector>

#include "model/ground_task.hpp"

namespace auvplan::model {

// The name tables to print with; ids outside them print as "(?proposition 17)" / "(?variable 3)".
struct GroundNames {
  const std::vector<std::string>& propositions;
  const std::vector<std::string>& numeric_variables;
  explicit GroundNames(const GroundTask& task)
      : propositions(task.propositions), numeric_variables(task.numeric_variables) {}
  GroundNames(const std::vector<std::string>& props, const std::vector<std::string>& vars)
      : propositions(props), numeric_variables(vars) {}
};

std::string to_string(Comparison comparison);  // "<=", ...
std::string to_string(NumericOp op);           // "increase", ...
std::string to_string(const GroundExpression& expression, const GroundNames& names);
std::string to_string(const NumericCondition& condition, const GroundNames& names);
// "(and)" when empty, the literal itself when alone, else "(and l1 l2 ...)"; positives, negatives, numeric.
std::string to_string(const GroundConjunction& conjunction, const GroundNames& names);
std::string to_string(const NumericEffect& effect, const GroundNames& names);
std::string to_string(const GroundEffects& effects, const GroundNames& names);
// Multi-line: the action's plan form, then ":precondition", ":effect" and one "(when ...)" line per conditional
// effect.
std::string to_string(const GroundAction& action, const GroundNames& names);

}  // namespace auvplan::model
