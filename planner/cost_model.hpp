#pragma once
// How the plan metric becomes search costs. The metric is turned into "minimise M" (M = -expr for maximize; without
// a metric M is the plan length, in which the grounder's auxiliary goal actions do not count). Variables that occur
// in M only linearly with a non-zero coefficient, are changed only by increase/decrease effects and are read nowhere
// else ("cost variables", e.g. total_time, total-cost, or the (total-time) plan-length counter of the grounder) are
// projected out of the search state: each action then carries the cost expression sum(coef * +-value), evaluated on
// the state before the action, so g(s) = M(s) - M(s0) and states that differ only in accumulated cost coincide.
// The rest of M (its residual over state variables) contributes its change per action.
#include <optional>
#include <vector>

#include "model/ground_task.hpp"
#include "planner/interrupt.hpp"

namespace auvplan::planner {

struct CostModel {
  bool has_metric = false;
  bool minimize = true;
  model::GroundExpression min_form;   // M over model variables (unit cost: the constant 0)
  std::vector<bool> projected;        // per model variable
  // Per action: the change of M caused by its unconditional effects, as an expression of the state before the
  // action (the constant 1 without metric); per conditional effect, the change it adds when it fires.
  std::vector<model::GroundExpression> action_cost;
  std::vector<std::vector<model::GroundExpression>> conditional_cost;
  // Set when M is not linear: then its change is computed as M(s') - M(s) on the states, and actions that touch a
  // variable of M are flagged (their cost has no static lower bound).
  bool nonlinear = false;
  std::vector<bool> touches_nonlinear_metric;
};

// Polls `interrupt` every few thousand actions (interrupt.hpp); throws Interrupted when it fires.
CostModel analyse_metric(const model::GroundTask& task, const Interrupt& interrupt = {});

}  // namespace auvplan::planner
