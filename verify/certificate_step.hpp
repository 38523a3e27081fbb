#pragma once
// The certificate checker's compiled ground steps: each candidate ground action's precondition and effects, the goal
// and the metric, ground once onto the interned atom and fluent ids of verify/compact_state.hpp, so that a successor
// is computed on a CompactState without building the validator's sets of names. The semantics are the validator's
// (verify/validator.cpp: successor(), verify/evaluator.cpp), in the same exact rationals, with the same
// left-to-right short-circuit order; quantifiers are expanded over the objects at compile time in the evaluator's
// binding order.
//
// Nothing here decides alone where it might differ from the validator: every evaluation error (an undefined fluent,
// a division by zero, conflicting or oversized updates), in a precondition, an effect, the goal or the metric,
// answers Fallback, and the checker then asks the validator itself. The checker also recomputes every listed state
// with both and rejects the certificate as unsupported when they differ (optimality_certificate_check.cpp).
#include <cstdint>
#include <optional>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/compact_state.hpp"
#include "verify/evaluator.hpp"
#include "verify/rational.hpp"

namespace auvplan::verify {

// A compact state laid out for reading by id: atom_true[atom id], slot[fluent id] (its index in the compact state's
// values, -1 when the state has no such fluent). load() and unload() touch only the state's own entries.
class StateView {
 public:
  // `atoms` false: only the fluents (enough for an expression such as the metric).
  void load(const CompactStateRef& s, std::size_t atom_count, std::size_t fluent_count, bool atoms = true);
  void unload();
  bool holds(std::uint32_t atom) const { return atom_true_[atom] != 0; }
  // nullptr: undefined.
  const Rational* value(std::uint32_t fluent) const {
    const std::int32_t k = slot_[fluent];
    return k < 0 || !state_.values[static_cast<std::size_t>(k)] ? nullptr
                                                                : &*state_.values[static_cast<std::size_t>(k)];
  }
  const CompactStateRef& state() const { return state_; }

 private:
  CompactStateRef state_;
  bool atoms_loaded_ = false;
  std::vector<std::uint8_t> atom_true_;
  std::vector<std::int32_t> slot_;
};

struct CompiledExpression;
struct CompiledCondition;
struct CompiledEffect;

enum class StepOutcome { Applied, NotApplicable, Fallback };

class CompiledSteps {
 public:
  // Grounds the domain's actions under `bindings` (one per candidate; a candidate that fails to compile always
  // answers Fallback), the problem's goal and metric. Interns every non-static atom and fluent they mention.
  CompiledSteps(const model::Domain& domain, const model::Problem& problem, const Evaluator& ev,
                const std::vector<std::pair<const model::Action*, Binding>>& candidates, const State& initial,
                StateInterner& interner);
  ~CompiledSteps();
  struct Update;     // one numeric effect's evaluated value
  struct Collected;  // one step's effects
  CompiledSteps(const CompiledSteps&) = delete;
  CompiledSteps& operator=(const CompiledSteps&) = delete;

  // Applies candidate `k` in the loaded state: Applied with `next` set (canonical: ids ascending), NotApplicable when
  // the precondition is false without an evaluation error, Fallback otherwise.
  StepOutcome apply(std::size_t k, const StateView& s, CompactState& next) const;
  // The goal: 1 true, 0 false, -1 fallback.
  int goal(const StateView& s) const;
  // The metric expression's value (nullopt: fallback; unit costs and no metric are the caller's business).
  std::optional<Rational> metric(const StateView& s) const;
  // The metric's value in a state read directly, without a StateView, where the metric is one fluent alone (the
  // survey's total_time) or a constant: the same value and the same fallback (undefined, or no such fluent) as
  // metric(); nullopt in `handled` where the metric is something else (then ask metric()).
  std::optional<Rational> metric_direct(const CompactStateRef& s, bool& handled) const;

 private:
  struct Candidate;
  std::vector<Candidate> candidates_;
  std::unique_ptr<Collected> scratch_;  // apply()'s effects, reused: no allocation per step (one thread)
  std::unique_ptr<CompiledCondition> goal_;
  std::unique_ptr<CompiledExpression> metric_;
};

}  // namespace auvplan::verify
