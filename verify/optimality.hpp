#pragma once
// Bounded optimality with Z3 over a ground task (metric minimised; a maximised metric is negated):
//  - certify_cost: no plan of at most `bound` steps reaches the goal with cost < claimed - tolerance, or the
//    better plan Z3 found. When `bound` is at least the task's execution-length bound (deadlock.hpp), the claim
//    covers every plan.
//  - smt_cheapest_plan: the pure-SMT planner, the cheapest plan within `bound` steps by bisection on the cost
//    bound, closed by a certificate query "nothing cheaper than cost - tolerance".
// Plans of fewer steps are included: a stutter action ends a plan and then repeats. Costs are exact.
#include <optional>
#include <string>
#include <vector>

#include "model/ground_task.hpp"
#include "verify/rational.hpp"

namespace auvplan::verify {

struct CostOptions {
  int bound = 12;              // maximal number of plan steps
  Rational tolerance{0};       // "cheaper" means cheaper by more than this
  unsigned timeout_ms = 60000; // per solver call
};

struct OptimalityResult {
  enum class Status { Proven, Improved, Unknown };
  Status status = Status::Unknown;
  int bound = 0;
  Rational tolerance;
  Rational claimed;                      // the cost that was checked
  std::optional<Rational> better_cost;   // Improved
  std::vector<int> better_actions;       // Improved
  std::vector<std::string> better_plan;  // Improved: "(survey wp0 wp1)", ...
  std::string reason;                    // Unknown
  double time_s = 0.0;
  std::string smt2;                      // the query (unsat = proven); re-check with `z3 FILE`
};

// "proven", "improved", "unknown".
std::string to_string(OptimalityResult::Status s);

OptimalityResult certify_cost(const model::GroundTask& task, const Rational& claimed, const CostOptions& options = {});

struct SmtPlanResult {
  enum class Status { Optimal, NoPlanWithinBound, Unknown };
  Status status = Status::Unknown;
  std::vector<int> actions;
  std::vector<std::string> plan;
  std::optional<Rational> cost;  // of `plan` (the best found, also when Unknown)
  int queries = 0;               // solver calls made
  OptimalityResult certificate;  // Optimal: the closing "nothing cheaper" query
  std::string reason;
  double time_s = 0.0;
};

SmtPlanResult smt_cheapest_plan(const model::GroundTask& task, const CostOptions& options = {});

}  // namespace auvplan::verify
