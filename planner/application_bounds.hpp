#pragma once
// Where each action can be applied: for every action a and numeric slot v, an interval containing s(v) in every
// reachable state s in which a is applicable. The relaxed bounds of the task (CompiledTask::bounds) hold over all
// reachable states; these are per action, from a fixpoint over the propositions: I_p(v) contains the defined values
// of v in every reachable state where p is true, and a applies only where all its positive preconditions hold, so
// s(v) is in the intersection of their I_p(v) (and in what a's own numeric preconditions allow).
//
// Why it is sound (an induction over the steps of any path from the initial state): the initial state puts its
// values into I_p of its true propositions. A step by action a from s (s(v) in J_a(v) by the induction hypothesis)
// to s' makes every proposition q of s' true either by adding it (then s'(v) is in a's post-image of J_a, added to
// I_q) or by keeping it true from s (q not deleted by a: the post-image of J_a is added to I_q, as J_a contains
// s(v)); untouched slots keep s(v), which is in I_q(v) already when q was true in s, or in J_a(v) otherwise. So s'(v)
// is in I_q(v) for every true q. Widening (an endpoint that still moves after a few rounds jumps to the relaxed
// bound) and intersecting with the relaxed bounds keep every set a superset.
//
// The same sets for pairs: a proposition that a quarter of the actions need (a mode: "the vehicle may transit now")
// together with each other proposition, so that the values where an action needs both are those where both hold
// (a transit from a leg end needs can_transit and the vehicle there: only after a survey ended there, so with that
// survey's uncertainty growth). h^2 (pairs of propositions never true together) drops what cannot co-occur.
//
// On the survey domain: a survey needs can_survey, which only the four transits add, so the uncertainty at a
// survey's start is at least the least uncertainty a transit leaves (a GPS fix's 1.05 m on the 16-leg bench), not 0:
// the width a survey covers (sonar range - u) is below the sonar range, and its time (l + 2u) / v above l / v.
#include <vector>

#include "planner/compiled_task.hpp"

namespace auvplan::planner {

struct ApplicationBounds {
  // per_action[a][v]; empty when the analysis was skipped (too large a task, or no fixpoint within its rounds):
  // then use CompiledTask::bounds(). An action never applicable in the analysis gets the relaxed bounds too.
  std::vector<std::vector<Interval>> per_action;
  // Intersection of per_action[a] with `bounds` slot by slot (a slot where it would be empty keeps `bounds`).
  std::vector<Interval> for_action(int a, const std::vector<Interval>& bounds) const;
  bool empty() const { return per_action.empty(); }
  // h^2 over the propositions (ignoring negative conditions and conditional deletes): false proves that p and q
  // are never true in the same reachable state. True for every pair when the analysis was skipped.
  bool compatible(int p, int q) const;
  int propositions = 0;
  std::vector<bool> pairs;  // p * propositions + q; empty: not computed
};

// The values of the slots after action a from a state within j (j itself on the slots a does not change),
// within the relaxed bounds.
std::vector<Interval> values_after(const CompiledTask& task, int a, const std::vector<Interval>& j);

// Polls `interrupt` (interrupt.hpp) and throws Interrupted when it fires. Skipped (empty result) when the
// propositions times the slots exceed max_cells.
ApplicationBounds application_bounds(const CompiledTask& task, const Interrupt& interrupt = {},
                                     std::size_t max_cells = 1'000'000);

}  // namespace auvplan::planner
