#pragma once
// Relaxed reachability from the initial state: delete effects and negative conditions are ignored and every
// numeric variable is over-approximated by an interval; repeated increases widen a bound to infinity. The result
// over-approximates every reachable state: facts never reached, actions never applicable and the goal never
// reachable here are unreachable for real, and the intervals bound every reachable value.
#include <vector>

#include "planner/interval.hpp"
#include "planner/interrupt.hpp"

namespace auvplan::planner {

class CompiledTask;
struct CompiledConjunction;

struct RelaxedReachability {
  std::vector<Interval> bounds;  // per slot
  std::vector<bool> facts;
  std::vector<bool> actions;
  bool goal = false;
};

// Polls `interrupt` (interrupt.hpp) every few thousand actions of every round; throws Interrupted when it fires.
RelaxedReachability relaxed_reachability(const CompiledTask& task, const Interrupt& interrupt = {});

// Whether the conjunction can hold for some values within the bounds (negative literals ignored).
bool possibly_holds(const CompiledConjunction& c, const std::vector<bool>& facts, const std::vector<Interval>& bounds);

}  // namespace auvplan::planner
