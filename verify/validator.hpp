#pragma once
// The exact plan validator (VAL-equivalent for sequential plans): replays a plan on the LIFTED domain and problem
// with exact rational arithmetic and reports either "valid, metric = X" or the first failure with the values of
// the terms involved. Independent of grounding, so grounding bugs are caught.
//
// Semantics (PDDL 2.1, as VAL): preconditions and every effect's condition and value are evaluated in the state
// before the action; deletes are applied before adds, so an atom both deleted and added stays true (reported as a
// note, not a failure); several increase/decrease effects on one fluent add up, as do several scale-ups/downs
// (multiplicatively); two assigns of the same value are accepted; any other combination of updates of one fluent
// is a failure (their result would depend on an order PDDL does not define). Reading an undefined fluent is a
// failure, as is a division by zero. The metric's `total-time`, when the domain declares no such fluent, is the
// number of steps (each step takes one time unit, as VAL counts untimed plans).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/evaluator.hpp"
#include "verify/plan_file.hpp"
#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

struct ValidationFailure {
  enum class Kind {
    UnknownAction,
    WrongArity,
    UnknownObject,
    WrongType,
    PreconditionFalse,
    UndefinedFluent,
    DivisionByZero,
    ConflictingEffects,
    GoalFalse,
    MetricUndefined,
    NumberTooLarge,  // a fluent's new value beyond kMaxNumberBits
  };
  Kind kind = Kind::PreconditionFalse;
  std::size_t step = 0;  // 1-based; 0 for the goal and the metric
  std::string action;    // "(survey wp3 wp2)"; empty for the goal and the metric
  int line = 0;          // the step's line in the plan file (0 when unknown)
  std::string detail;    // "(> (sonar_range) (total_uncertainty)) is false: 100 > 104.2"
  // "step 7 (survey wp3 wp2): DETAIL", or "goal: DETAIL" / "metric: DETAIL".
  std::string message() const;
};

struct ValidationResult {
  bool valid = false;
  std::optional<ValidationFailure> failure;  // set exactly when !valid
  // The metric's value in the final state (valid plans of problems with a metric).
  std::optional<Rational> metric;
  bool minimize = true;
  // trace[0] is the initial state, trace[i] the state after step i; on a failure at step k it ends at k - 1.
  // Without ValidationOptions::keep_trace: the initial state and the last state reached (one if the plan is empty).
  std::vector<State> trace;
  // Things worth knowing that are not failures, e.g. "step 3 (a x): (p x) is both deleted and added; delete
  // then add: it stays true".
  std::vector<std::string> notes;

  std::optional<double> metric_value() const;
  // "valid, metric = 1504.25" / "valid" (no metric) / the failure's message().
  std::string summary() const;
};

// The size bound of exact numbers (issue 7): a step that would give a fluent a value whose numerator or denominator
// has more than this many bits (2^33,220 is about 10^10,000: 10,000 decimal digits) fails with NumberTooLarge, naming
// the step, the fluent and the effect; repeated squaring would otherwise grow without bound.
inline constexpr std::size_t kMaxNumberBits = 33220;
inline constexpr std::size_t kMaxNumberDigits = 10000;

struct ValidationOptions {
  // Keep every intermediate state in ValidationResult::trace. Its memory grows with steps x state size (a 466-step
  // plan of a 224-leg survey: about 30 MiB); without it the validator holds two states at a time.
  bool keep_trace = true;
  // Called with each state as it is reached: (0, the initial state), then (i, the state after step i).
  std::function<void(std::size_t, const State&)> on_state;
};

ValidationResult validate(const model::Domain& domain, const model::Problem& problem,
                          const std::vector<PlanStep>& plan, const ValidationOptions& options = {});

// One step with the validator's semantics: the state after `action` under `binding` (types already checked), or
// nullopt where validate() would fail the step (a false precondition, an undefined fluent, a division by zero,
// conflicting effects, a number beyond kMaxNumberBits). What the optimality certificate checker expands states with.
std::optional<State> successor(const Evaluator& ev, const model::Action& action, const Binding& binding,
                               const State& before);

// The step's arguments bound to the action's parameters, as validate() binds them (arity, objects and types checked),
// or nullopt where validate() would fail the step for them.
std::optional<Binding> bind_step(const Evaluator& ev, const model::Action& action, const PlanStep& step);

// The problem's initial state (atoms and fluent values of :init); fluents not given there are undefined. With the
// domain, the atoms and fluents no action changes go to State::statics.
State initial_state(const model::Problem& problem);
State initial_state(const model::Domain& domain, const model::Problem& problem);

}  // namespace auvplan::verify
