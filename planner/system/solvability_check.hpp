#pragma once
// Does a generated problem have a plan? `auvplan generate` asks the Task Planner (the one `plan` uses) under a short
// limit before the user hands the problem to another planner: a problem proven unsolvable is an error there, not a
// surprise later (issue 21: every mission with a data hand-over was unsolvable under has_survey).
#include <string>

#include "generator/problem_generator.hpp"
#include "planner/system/task_planning.hpp"

namespace auvplan::system {

struct SolvabilityCheck {
  enum class Result { Solvable, Unsolvable, Undecided, Skipped };
  Result result = Result::Skipped;
  double limit_s = 0.0;
  double time_s = 0.0;
  double cost = 0.0;      // Solvable: the metric of the plan found (validated by the exact validator)
  bool optimal = false;   // Solvable: the search proved that plan optimal
  std::size_t steps = 0;  // Solvable: its length
  std::string reason;     // Unsolvable / Undecided: why, with the domain's known loss when it explains it
};

std::string to_string(SolvabilityCheck::Result result);

// limit_s <= 0 skips the check. Throws model::InputError when the problem cannot be grounded.
SolvabilityCheck check_solvable(const generator::GeneratedProblem& generated, double limit_s);

}  // namespace auvplan::system
