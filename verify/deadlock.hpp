#pragma once
// Deadlock search by bounded model checking over a ground task: a state reachable from the initial state in
// at most `bound` steps where no action is applicable and the goal does not hold (the thesis's ProB check,
// section 6-2). When every execution provably ends within some length L (no execution of L + 1 steps exists,
// e.g. because each survey deletes a leg and transits alternate with surveys) and no deadlock exists within L
// steps, there is none at all: "proven_free", for every bound. For domains whose executions are unbounded
// (cycles), k-induction: if no path of k + 1 pairwise different states (from any state, reachable or not) has k
// non-dead states followed by a dead one, and BMC found none within bound >= k - 1 steps, no reachable state is
// dead ("proven_free" with `induction_depth` = k). When neither works the answer for all bounds is unknown: the
// result stays "none_within_bound" (true for `bound`) and `reason` says why nothing more is claimed.
#include <optional>
#include <string>
#include <vector>

#include "model/ground_task.hpp"

namespace auvplan::verify {

struct DeadlockOptions {
  int bound = 20;               // search depth for deadlocks
  bool for_all_bounds = true;   // continue past `bound` (up to max_depth) to find the execution-length bound
  int max_depth = 200;          // for_all_bounds: deepest execution-length bound looked for
  int induction_depth = 8;      // for_all_bounds: k-induction tried for k = 1 .. min(this, bound + 1); 0: never
  unsigned timeout_ms = 60000;  // per solver call
};

struct DeadlockResult {
  enum class Status { Found, NoneWithinBound, ProvenFree, Unknown };
  Status status = Status::Unknown;
  int bound = 0;                    // depth searched completely (Found: the trace's length)
  std::vector<int> actions;         // Found: the trace, as action ids
  std::vector<std::string> trace;   // Found: the trace, "(survey wp0 wp1)"
  std::optional<int> longest_execution;  // proven: no execution has more steps than this
  std::optional<int> induction_depth;    // proven by k-induction: this k (the step query's smt2 is unsat)
  std::string reason;               // Unknown: Z3's reason; NoneWithinBound: why no claim for every bound
  double time_s = 0.0;
  // Found: the satisfiable deadlock query; ProvenFree: the unsat query "an execution of L + 1 steps", or with
  // induction_depth the unsat induction step.
  std::string smt2;
};

// "found", "none_within_bound", "proven_free", "unknown".
std::string to_string(DeadlockResult::Status s);

DeadlockResult find_deadlock(const model::GroundTask& task, const DeadlockOptions& options = {});

// The least L <= max_depth such that no execution from the initial state has L + 1 steps (goal or not), or
// nullopt when executions of max_depth + 1 steps exist or Z3 gives up.
// The k-induction step for "no dead state": is there a path s0 .. sk of pairwise different states (any states,
// not only reachable ones) where s0 .. s(k-1) are not dead and sk is? true: no (the step holds; `smt2`, when not
// null, receives the unsat query), false: yes, nullopt: Z3 gave up (`reason` receives why).
std::optional<bool> induction_step_holds(const model::GroundTask& task, int k, unsigned timeout_ms = 60000,
                                         std::string* smt2 = nullptr, std::string* reason = nullptr);

std::optional<int> execution_length_bound(const model::GroundTask& task, int max_depth = 200,
                                          unsigned timeout_ms = 60000);

}  // namespace auvplan::verify
