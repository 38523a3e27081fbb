#pragma once
// Numeric relaxation heuristics estimating the metric (not the action count). Delete effects and negative
// conditions are ignored; every numeric condition is a pseudo-fact, achieved by the actions that can move its linear
// form towards satisfaction (static upper bound of the contribution over the relaxed bounds of the task > 0).
// - hmax (admissible): costs are sound lower bounds of each action's cost over all reachable states; a numeric
//   condition with gap d costs at least max(cheapest achiever, d * min over achievers of cost / max contribution).
// - hadd: costs evaluated in the current state; an achiever is repeated ceil(d / contribution) times (h-add with
//   repeated numeric effects, in the spirit of ENHSP's h-add / h-mrp).
// - hmrp: the relaxed plan of the hadd best supporters, each action counted once with its largest repetition.
// - hadd1, hmrp1: the same with every action's cost + 1 (for first-plan searches, see cost_offset).
#include <limits>
#include <string>
#include <vector>

#include "planner/heuristic.hpp"

namespace auvplan::planner {

// The change of a numeric effect's target over the variable bounds b (shared by the relaxation and LP heuristics).
Interval effect_change(const CompiledNumericEffect& e, const std::vector<Interval>& b);

class RelaxationHeuristic final : public Heuristic {
public:
  enum class Kind { Max, Add, RelaxedPlan };
  // cost_offset > 0 (hadd and hmrp only): every action costs its cost + cost_offset in the relaxation, as LAMA's
  // "plus one" costs: zero-cost actions (compiled goal disjunctions, free moves) then still count, so that the
  // estimate guides a first-plan search across them. Building the tables polls `interrupt` every few thousand items
  // (interrupt.hpp) and throws Interrupted when it fires.
  RelaxationHeuristic(const CompiledTask& task, Kind kind, double cost_offset = 0.0, const Interrupt& interrupt = {});

  std::string_view name() const override;
  bool admissible() const override { return kind_ == Kind::Max; }
  using Heuristic::evaluate;
  double evaluate(StateView s) override;
  // hadd and hmrp: the actions of the relaxed plan of the best supporters (hmax has none).
  bool relaxed_plan_actions(std::vector<int>& out) override;

private:
  struct NumericFact {
    CompiledCondition test;                      // exact satisfaction test
    bool linear = false;                         // L(s) = constant + sum w * value >= 0 (or > 0)
    std::vector<std::pair<int, double>> terms;   // (slot, w)
    double constant = 0.0;
    double ratio = 0.0;                          // min over achievers of cost lower bound / max contribution
  };
  struct Contribution {
    std::vector<std::pair<const CompiledNumericEffect*, double>> effects;  // effect on a slot of L, weight of slot
    double upper = std::numeric_limits<double>::infinity();
    bool constant = false;  // every effect increases or decreases by a constant: the change is `value` everywhere
    double value = 0.0;
  };
  struct RelaxedAction {
    int action = -1;
    int group = 0;  // 0: unconditional effects; k > 0: conditional effect k-1 (its condition added to pre)
    std::vector<int> pre;
    std::vector<int> add;
    std::vector<std::pair<int, int>> numeric;  // (numeric fact node, contribution index)
    double cost_lower_bound = 0.0;
    bool constant_cost = false;  // state_cost is `cost` in every state (hadd, hmrp)
    double cost = 0.0;
  };

  double state_cost(const RelaxedAction& r, const double* values) const;
  double gap(int node, const double* values) const;
  double contribution(const Contribution& c, const double* values) const;
  // Marks the relaxed plan of the best supporters of the last evaluation: plan_reps_ > 0 on the relaxed actions in
  // plan_, each with its largest repetition.
  void mark_relaxed_plan();

  const CompiledTask& task_;
  Kind kind_;
  double cost_offset_ = 0.0;
  int facts_ = 0;
  std::vector<NumericFact> numeric_;
  std::vector<Contribution> contributions_;
  std::vector<RelaxedAction> actions_;
  std::vector<std::vector<int>> consumers_;  // node -> relaxed actions with it in pre
  std::vector<int> goal_;
  std::vector<char> is_goal_;  // node -> in goal_
  // Per-evaluation buffers.
  std::vector<double> cost_;
  std::vector<double> gap_;  // numeric node - facts_ -> its gap in the evaluated state (unsatisfied linear ones)
  std::vector<int> unsatisfied_;
  std::vector<double> accumulated_;
  std::vector<int> supporter_;
  std::vector<double> support_reps_;
  // Dijkstra's queue: an indexed binary min-heap of nodes by (cost_, node), each node at most once (decrease-key);
  // pos_[node] is its index, -1 when not queued. The same pop order as a heap of (cost, node) pairs with stale
  // entries, with fewer and smaller entries.
  std::vector<int> heap_;
  std::vector<int> pos_;
  bool heap_less(int a, int b) const { return cost_[a] < cost_[b] || (cost_[a] == cost_[b] && a < b); }
  void sift_up(int i);
  void sift_down(int i);
  std::vector<double> plan_reps_;
  std::vector<int> stack_;
  std::vector<bool> seen_;
  std::vector<int> plan_;        // relaxed actions marked by mark_relaxed_plan
  std::vector<int> seen_list_;   // nodes marked seen_ by it (reset lazily)
  bool plan_marked_ = false;     // plan_ belongs to the last evaluation
};

}  // namespace auvplan::planner
