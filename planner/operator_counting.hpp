#pragma once
// "oc": an admissible operator-counting heuristic (numeric state equation, in the spirit of Piacentini et al. 2018),
// combined with hmax by taking the larger value. One LP variable x_a >= 0 per reachable action counts how often a
// is applied from the state s; the LP minimises sum(cost_lb(a) * x_a), cost_lb a sound lower bound of a's cost over
// every reachable state (relaxed bounds, see CompiledTask). Its constraints hold for every plan from s:
// - propositions: the value of p after the plan is s(p) + sum over actions of their change of p, each change known
//   to lie in [lo_a, hi_a] from the action's precondition and effects (a requirer and deleter changes p by exactly
//   -1, an adder by 0 or +1); the final value is in [0, 1] and equals 1 (0) for a positive (negative) goal;
// - numeric variables: likewise with each action's change of v bounded over the relaxed bounds of the task (state-
//   dependent effects soundly), and the final value within the relaxed bounds of v (an upper bound tightened by the
//   preconditions of the actions that increase v, e.g. "data + d < threshold" before "data += d");
// - linear numeric goals c + sum w v >= 0: L(s) + sum x_a * max change of L by a >= 0, plus the Chvatal-Gomory
//   rounding of that row (action counts are integers): sum ceil(k_a / k_max) x_a >= ceil(gap / k_max).
// Every cost lower bound and change above is taken over the values of the variables where the action applies
// (application_bounds.hpp): the survey's width per leg is then below the sonar range, since no transit leaves the
// uncertainty at 0, and the rounding may need one more leg.
// An infeasible LP proves the state a dead end. GLPK stays inside operator_counting.cpp.
#include <functional>
#include <limits>
#include <memory>

#include "planner/heuristic.hpp"

namespace auvplan::planner {

class OperatorCountingHeuristic final : public Heuristic {
 public:
  // Building the LP (and its hmax) polls `interrupt` every few thousand items (interrupt.hpp) and throws Interrupted
  // when it fires. application_bounds: bound each action's cost and changes over the values where it applies
  // (application_bounds.hpp) rather than over all reachable states; producer_contexts: count consumers per producer
  // (producer_contexts.hpp, needs the application bounds). Off only to measure what they add.
  explicit OperatorCountingHeuristic(const CompiledTask& task, const Interrupt& interrupt = {},
                                     bool application_bounds = true, bool producer_contexts = true);
  ~OperatorCountingHeuristic() override;
  OperatorCountingHeuristic(const OperatorCountingHeuristic&) = delete;
  OperatorCountingHeuristic& operator=(const OperatorCountingHeuristic&) = delete;

  std::string_view name() const override { return "oc"; }
  bool admissible() const override { return true; }
  double evaluate(StateView s) override;
  // Skips the LP when hmax already reaches `bound`, and stops the dual simplex once its objective (a lower bound of
  // the LP optimum) reaches it.
  double evaluate(StateView s, double bound) override;
  // Bounds each LP's simplex by the seconds `seconds_left` reports (GLPK's tm_lim), so a search's time limit holds
  // while one LP is solved (45,300 actions: the root's LP alone took 1.3 s); an LP stopped so bounds nothing beyond
  // hmax (still admissible). Unset: no limit.
  void set_time_left(std::function<double()> seconds_left) override;
  // The LP bound alone (without the hmax part); +infinity when the LP is infeasible.
  double lp_bound(StateView s, double bound = std::numeric_limits<double>::infinity());
  int rows() const;
  int columns() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// GLPK keeps an environment per thread (thread-local storage) that it never frees by itself: a thread that built
// an oc heuristic calls this before it ends, when it holds no heuristic any more (the planning system's workers).
void release_thread_lp_environment();

}  // namespace auvplan::planner
