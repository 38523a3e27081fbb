#pragma once
// The immutable ground task the planner searches and the ground SMT encoding reads. Built by
// model/grounding.hpp from a Domain and a Problem. Static fluents are replaced by their (exact) values;
// static atoms are folded away; only reachable actions remain.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/condition.hpp"
#include "model/effect.hpp"
#include "model/number.hpp"

namespace auvplan::model {

using PropositionId = int;
using VariableId = int;

// An expression over numeric variables. Constants stay exact decimals; nothing is folded arithmetically, so an
// encoding can be exact (the planner compiles these to its own fast form).
struct GroundExpression {
  enum class Kind { Constant, Variable, Arithmetic };
  Kind kind = Kind::Constant;
  Number constant;
  VariableId variable = -1;
  ArithmeticOp op = ArithmeticOp::Add;
  std::vector<GroundExpression> operands;
  friend bool operator==(const GroundExpression&, const GroundExpression&) = default;
};

// lhs <comparison> rhs.
struct NumericCondition {
  Comparison comparison = Comparison::GreaterEqual;
  GroundExpression lhs, rhs;
  friend bool operator==(const NumericCondition&, const NumericCondition&) = default;
};

// A conjunction of literals and numeric conditions.
struct GroundConjunction {
  std::vector<PropositionId> positive;
  std::vector<PropositionId> negative;
  std::vector<NumericCondition> numeric;
  friend bool operator==(const GroundConjunction&, const GroundConjunction&) = default;
};

struct NumericEffect {
  NumericOp op = NumericOp::Assign;
  VariableId target = -1;
  GroundExpression value;  // evaluated in the state before the action
  friend bool operator==(const NumericEffect&, const NumericEffect&) = default;
};

struct GroundEffects {
  std::vector<PropositionId> add;
  std::vector<PropositionId> del;
  std::vector<NumericEffect> numeric;
  friend bool operator==(const GroundEffects&, const GroundEffects&) = default;
};

struct ConditionalEffect {
  GroundConjunction condition;  // evaluated in the state before the action
  GroundEffects effects;
  friend bool operator==(const ConditionalEffect&, const ConditionalEffect&) = default;
};

struct GroundAction {
  std::string schema;                  // "survey"
  std::vector<std::string> arguments;  // {"wp0", "wp1"}
  GroundConjunction precondition;
  GroundEffects effects;
  std::vector<ConditionalEffect> conditional_effects;
  // A goal action of the grounder (model/grounding.hpp: one per alternative of a goal disjunction, "(#goal 2 1)"):
  // no step of the PDDL plan, so plan output drops it and it costs nothing.
  bool auxiliary = false;
  // "(survey wp0 wp1)", the IPC plan-file form.
  std::string to_string() const;
  friend bool operator==(const GroundAction&, const GroundAction&) = default;
};

struct GroundMetric {
  bool minimize = true;
  GroundExpression expression;
  friend bool operator==(const GroundMetric&, const GroundMetric&) = default;
};

struct GroundingStatistics {
  std::size_t facts = 0;                   // propositions kept in the task
  std::size_t numeric_variables = 0;       // non-static numeric fluents kept
  std::size_t actions = 0;                 // ground actions after pruning
  std::size_t actions_before_pruning = 0;  // type-correct instantiations of the schemas
  std::size_t static_facts = 0;            // atoms folded as static
  std::size_t static_fluents = 0;          // fluents folded as constants
  std::size_t goal_actions = 0;            // auxiliary goal actions among `actions` (GroundAction::auxiliary)
  double time_s = 0.0;
};

struct GroundTask {
  std::string domain_name;
  std::string problem_name;
  std::vector<std::string> propositions;       // "(auv_at wp0)"
  std::vector<std::string> numeric_variables;  // "(total_time)"
  std::vector<PropositionId> initial_true;
  // Initial value per numeric variable; nullopt when the problem leaves it undefined.
  std::vector<std::optional<Number>> initial_values;
  std::vector<GroundAction> actions;
  GroundConjunction goal;
  std::optional<GroundMetric> metric;
  GroundingStatistics statistics;
  // Non-empty when grounding alone proved the goal unsatisfiable (a false static atom, an undefined static fluent,
  // a false constant comparison, or a goal part that is not relaxed-reachable): the reason. The goal then holds
  // only the parts that could be represented; consumers must answer "unsolvable" without searching.
  std::string unsolvable;
};

}  // namespace auvplan::model
