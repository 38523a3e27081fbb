#pragma once
// Plan-space local search on a complete plan (generic: it knows only actions, states and costs). Moves, each
// evaluated by replaying the changed plan from the state where the change starts:
//   - greedy action elimination: delete one step and every later step that is then no longer applicable;
//   - delete one step, or two consecutive steps;
//   - replace one step by another action applicable in the state before it;
//   - replace two consecutive steps by two other actions (the first applicable before, the second after it);
// a move is taken when the replayed plan still reaches the goal and is cheaper (first improvement, the single-step
// moves before the pairs). It stops at a local optimum or when the budget's time runs out. Every returned plan was
// replayed on the task; it never changes whether a plan is optimal (search phases still prove that).
#include "planner/plan.hpp"

namespace auvplan::planner {

struct PlanImprovementStats {
  std::uint64_t evaluated = 0;  // candidate plans replayed (partly: a replay stops once it is not cheaper)
  int improvements = 0;
};

// Returns a plan at most as costly as `plan` (`plan` itself when no move improves it); calls on_plan for every
// strictly cheaper plan found. `plan` must be a valid plan of the task.
Plan improve_plan(const CompiledTask& task, const Plan& plan, const Budget& budget, const PlanCallback& on_plan,
                  PlanImprovementStats* stats = nullptr);

}  // namespace auvplan::planner
