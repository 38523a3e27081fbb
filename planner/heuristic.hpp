#pragma once
// The heuristic interface (one narrow call) and the registry of heuristics by name.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planner/compiled_task.hpp"
#include "planner/state_registry.hpp"

namespace auvplan::planner {

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  virtual std::string_view name() const = 0;
  // h(s) never exceeds the cost of a cheapest plan from s (when action costs are monotone, see CompiledTask).
  virtual bool admissible() const = 0;
  // An estimate of the remaining metric cost; +infinity only when the goal is unreachable from s (proven dead end).
  virtual double evaluate(StateView s) = 0;
  // The same, for a caller that only needs to know whether h(s) reaches `bound`: a heuristic may stop early and
  // return any lower bound of h(s) that is >= bound (admissible ones stay admissible).
  virtual double evaluate(StateView s, double bound) {
    (void)bound;
    return evaluate(s);
  }
  // Right after evaluate(s) returned a finite value: appends to `out` the ground actions of the relaxed plan behind
  // that value (helpful actions, preferred operators; the caller keeps those applicable in s), and returns true.
  // False, `out` untouched, for a heuristic without a relaxed plan.
  virtual bool relaxed_plan_actions(std::vector<int>& out) {
    (void)out;
    return false;
  }
  // The seconds the search has left, for a heuristic whose one evaluation can outlast them (an LP): the search checks
  // the clock only between evaluations. Ignored by heuristics that evaluate quickly.
  virtual void set_time_left(std::function<double()> seconds_left) { (void)seconds_left; }
};

// "blind" (0; admissible), "hmax" (admissible numeric h-max with cost lower bounds), "hadd" (numeric h-add with
// repeated numeric effects), "hmrp" (relaxed plan with repeated numeric effects), "hadd1" / "hmrp1" (the same with
// every action's cost
// + 1, for first plans), "oc" (admissible: the larger of
// hmax and an operator-counting LP, see operator_counting.hpp). Throws model::InputError for an unknown name, and
// Interrupted when `interrupt` fires while the heuristic's tables are built (polled every few thousand items,
// interrupt.hpp; seconds on a task of millions of actions).
std::unique_ptr<Heuristic> make_heuristic(std::string_view name, const CompiledTask& task,
                                          const Interrupt& interrupt = {});
std::vector<std::string> heuristic_names();
// Whether the heuristic of that name is admissible, without building it; InputError for an unknown name.
bool heuristic_admissible(std::string_view name);

class BlindHeuristic final : public Heuristic {
 public:
  std::string_view name() const override { return "blind"; }
  bool admissible() const override { return true; }
  using Heuristic::evaluate;
  double evaluate(StateView) override { return 0.0; }
};

}  // namespace auvplan::planner
