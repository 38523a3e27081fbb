#pragma once
// The GroundTask compiled for search: propositions as a packed bitset, numeric state variables (all but the
// projected cost variables, see cost_model.hpp) as doubles, NaN for "undefined". Conditions and effects are
// compiled expressions; effects read the state before the action. An action whose effect or cost reads an
// undefined value (or divides by zero) is inapplicable; a comparison with an undefined side (a division by zero
// included: NaN, not an infinity) is false.
#include <cstdint>
#include <vector>

#include "model/ground_task.hpp"
#include "planner/compiled_expression.hpp"
#include "planner/cost_model.hpp"
#include "planner/interrupt.hpp"
#include "planner/interval.hpp"

namespace auvplan::planner {

using Word = std::uint64_t;

inline bool test_bit(const Word* bits, int p) { return (bits[p >> 6] >> (p & 63)) & 1U; }
inline void set_bit(Word* bits, int p) { bits[p >> 6] |= Word{1} << (p & 63); }
inline void clear_bit(Word* bits, int p) { bits[p >> 6] &= ~(Word{1} << (p & 63)); }

struct CompiledCondition {
  model::Comparison comparison = model::Comparison::GreaterEqual;
  CompiledExpression lhs, rhs;
  double tolerance = 0.0;  // relative: sides within it compare as equal (CompileOptions::comparison_tolerance)
  bool holds(const double* values) const;  // false when a side is undefined
};

struct CompileOptions {
  // Numeric comparisons take sides within this relative distance as equal, so that doubles that differ from the
  // exact values only by rounding (0.1 added three times is 0.30000000000000004) compare as the exact validator
  // does. 0: plain double comparisons. auvplan solve and the planning system's Task Planner use 1e-9 (their plans are
  // checked by the exact validator, and a plan that holds only by rounding would be rejected there). Sides closer
  // than that which really differ can still decide otherwise than exactly: the validator has the last word.
  double comparison_tolerance = 0.0;
  // Polled while the actions are compiled, during the relaxed reachability analysis and while the successor index
  // is built (every few thousand actions, interrupt.hpp): when it returns true the constructor throws Interrupted.
  // auvplan solve passes its --time-limit / --memory-limit check. Empty: never interrupted.
  Interrupt interrupt = {};
};

struct CompiledConjunction {
  std::vector<int> positive, negative;
  std::vector<CompiledCondition> numeric;
  bool holds(const Word* bits, const double* values) const;
};

struct CompiledNumericEffect {
  model::NumericOp op = model::NumericOp::Assign;
  int slot = -1;
  CompiledExpression value;
};

struct CompiledEffects {
  std::vector<int> add, del;
  std::vector<CompiledNumericEffect> numeric;
};

struct CompiledConditionalEffect {
  CompiledConjunction condition;
  CompiledEffects effects;
  CompiledExpression cost;  // change of the metric when it fires
};

struct CompiledAction {
  CompiledConjunction precondition;
  CompiledEffects effects;
  std::vector<CompiledConditionalEffect> conditional;
  CompiledExpression cost;  // change of the (minimised) metric by the unconditional effects
  double cost_lower_bound = 0.0;  // over every reachable state (relaxed bounds); -inf if unknown
  bool reachable = true;          // in the relaxation from the initial state
};

// Reusable buffers for CompiledTask::apply (no allocation per call once warm).
struct ApplyScratch {
  std::vector<int> fired;
  std::vector<std::pair<int, double>> updates;
};

class CompiledTask {
public:
  // Keeps a reference to the task (names, lifted conditions for the heuristics): it must outlive this object.
  // Throws Interrupted when options.interrupt fires.
  explicit CompiledTask(const model::GroundTask& task, const CompileOptions& options = {});
  explicit CompiledTask(model::GroundTask&&, const CompileOptions& = {}) = delete;

  const model::GroundTask& ground() const { return *ground_; }
  int proposition_count() const { return propositions_; }
  int words() const { return words_; }
  int slots() const { return slots_; }
  int slot_of(int variable) const { return slot_of_[variable]; }
  int variable_of(int slot) const { return variable_of_[slot]; }
  const std::vector<Word>& initial_bits() const { return initial_bits_; }
  const std::vector<double>& initial_values() const { return initial_values_; }
  const std::vector<CompiledAction>& actions() const { return actions_; }
  const CompiledConjunction& goal() const { return goal_; }
  const CostModel& cost_model() const { return cost_model_; }
  // Relaxed bounds of every slot over all states reachable from the initial state.
  const std::vector<Interval>& bounds() const { return bounds_; }
  bool goal_relaxed_reachable() const { return goal_relaxed_reachable_; }
  // Every action's change of the minimised metric is >= 0 in every reachable state: g only grows, so bound pruning
  // and optimality proofs are sound.
  bool monotone_cost() const { return monotone_; }

  bool is_goal(const Word* bits, const double* values) const { return goal_.holds(bits, values); }
  bool applicable(int action, const Word* bits, const double* values) const {
    return actions_[action].precondition.holds(bits, values);
  }
  // Applies an applicable action: writes the successor and the cost (change of the minimised metric); returns false
  // when an effect or the cost is undefined (the action is then inapplicable).
  bool apply(int action, const Word* bits, const double* values, Word* out_bits, double* out_values, double& cost,
             ApplyScratch& scratch) const;
  // Ids of the actions applicable in the state, appended to out (cleared first).
  void applicable_actions(const Word* bits, const double* values, std::vector<int>& out) const;

  // The metric value of a plan whose accumulated cost is g (plan length without metric).
  double metric_value(double g) const;
  // Nonlinear metrics only: M(s) on a search state.
  double nonlinear_metric(const double* values) const { return nonlinear_metric_.evaluate(values); }

private:
  void build(const model::GroundTask& task, const CompileOptions& options);
  CompiledConjunction compile(const model::GroundConjunction& c) const;
  CompiledEffects compile(const model::GroundEffects& e) const;
  void build_successor_index(const Interrupt& interrupt);
  void analyse(const Interrupt& interrupt);

  const model::GroundTask* ground_;
  CostModel cost_model_;
  double tolerance_ = 0.0;  // CompileOptions::comparison_tolerance
  int propositions_ = 0, words_ = 0, slots_ = 0;
  std::vector<int> slot_of_, variable_of_;
  std::vector<Word> initial_bits_;
  std::vector<double> initial_values_;
  std::vector<CompiledAction> actions_;
  CompiledConjunction goal_;
  CompiledExpression nonlinear_metric_;
  double initial_metric_ = 0.0;
  std::vector<Interval> bounds_;
  bool goal_relaxed_reachable_ = true;
  bool monotone_ = true;
  std::vector<std::vector<int>> actions_by_fact_;
  std::vector<int> actions_without_positive_;
};

}  // namespace auvplan::planner
