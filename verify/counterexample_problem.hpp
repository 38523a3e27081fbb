#pragma once
// A lifted counterexample turned back into an ordinary problem (its elements become objects, its "before" values
// the initial state) and a one-step plan (the action with its arguments), so it can be replayed by the validator,
// independently of Z3.
#include <optional>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/obligation.hpp"
#include "verify/plan_file.hpp"

namespace auvplan::verify {

struct CounterexampleReplay {
  model::Problem problem;  // goal true, no metric
  std::optional<PlanStep> step;  // absent for an initialisation counterexample
};

// Throws InputError when a value is not a finite decimal (e.g. 1/3), which a PDDL problem cannot state.
CounterexampleReplay counterexample_problem(const model::Domain& domain, const Counterexample& cx,
                                            const std::string& action = "");

// "7/2" -> 3.5; nullopt when the denominator has a prime factor other than 2 and 5 or the value is too long.
std::optional<model::Number> decimal_of(const std::string& rational);

}  // namespace auvplan::verify
