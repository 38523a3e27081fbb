#pragma once
// "goalrate" (admissible): for each numeric goal condition linear in one variable (c * v + d >= 0), the least cost
// per unit of growth of c * v over the actions that can grow it (CompiledAction::cost_lower_bound against the most
// growth over the task's relaxed bounds) times the shortfall; where every growing action requires and deletes a
// proposition q that none of them adds, each growing step but the first (the first too unless q holds) needs a step
// adding q, so the rate includes the least cost of those. A cheap A* order for the bounding search
// (PlannerOptions::bound_search_heuristic): it estimates what the certificate checker's own goal bound
// (verify/certificate_goal_bound.hpp) will find, so that the frontier the search leaves is the one the checker rates
// highest. The two share no code; the checker does not trust this one.
#include <vector>

#include "planner/heuristic.hpp"

namespace auvplan::planner {

class GoalRateHeuristic final : public Heuristic {
 public:
  explicit GoalRateHeuristic(const CompiledTask& task);
  std::string_view name() const override { return "goalrate"; }
  bool admissible() const override { return true; }
  using Heuristic::evaluate;
  double evaluate(StateView s) override;

 private:
  struct Term {
    int slot = -1;
    double c = 0.0, d = 0.0, rate = 0.0;
    int turn_proposition = -1;  // q, or -1
    double turn_rate = 0.0, turn_cost = 0.0;
  };
  std::vector<Term> terms_;
};

}  // namespace auvplan::planner
