#include "verify/deadlock.hpp"

#include <algorithm>
#include <chrono>

#include "verify/ground_encoder.hpp"
#include "verify/z3_run.hpp"

namespace auvplan::verify {

std::string to_string(DeadlockResult::Status s) {
  switch (s) {
    case DeadlockResult::Status::Found: return "found";
    case DeadlockResult::Status::NoneWithinBound: return "none_within_bound";
    case DeadlockResult::Status::ProvenFree: return "proven_free";
    case DeadlockResult::Status::Unknown: return "unknown";
  }
  return "unknown";
}

namespace {
std::string script(z3::solver& s, const std::string& what) {
  return "; auvplan " + what + "\n" + s.to_smt2();
}

// The BMC queries are mostly Boolean search over action choices with a little linear arithmetic; Z3 4.8.12's
// older arithmetic solver (smt.arith.solver=2) answers them in about 15 % less time than the default (measured on
// the five-leg bench problem, docs/verification.md). Both are complete for linear real arithmetic.
z3::solver bmc_solver(z3::context& ctx) {
  z3::solver s(ctx);
  z3::params p(ctx);
  p.set("arith.solver", 2u);
  s.set(p);
  return s;
}
}  // namespace

DeadlockResult find_deadlock(const model::GroundTask& task, const DeadlockOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DeadlockResult r;
  z3::context ctx;
  detail::GroundEncoder enc(ctx, task, false);
  z3::solver solver = bmc_solver(ctx);
  solver.add(enc.initial());
  auto finish = [&]() {
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  // Is there a dead state after exactly `depth` steps? The solver holds the transitions of steps 0..depth-1.
  // Answers: true = found (r filled in), false = none at this depth, nullopt = Z3 gave up.
  int transitions = 0;
  auto dead_at = [&](int depth) -> std::optional<bool> {
    for (; transitions < depth; ++transitions) solver.add(enc.transition(transitions));
    solver.push();
    solver.add(!enc.goal(depth));
    solver.add(enc.none_applicable(depth));
    const detail::SolverAnswer a = detail::run_solver(solver, options.timeout_ms);
    std::optional<bool> answer;
    if (a.result == z3::sat) {
      const z3::model m = solver.get_model();
      r.status = DeadlockResult::Status::Found;
      r.bound = depth;
      r.actions = enc.plan(m, depth);
      for (int id : r.actions) r.trace.push_back(task.actions[static_cast<std::size_t>(id)].to_string());
      r.smt2 = script(solver, "deadlock query at depth " + std::to_string(depth) + " (sat = deadlock)");
      answer = true;
    } else if (a.result == z3::unknown) {
      r.status = DeadlockResult::Status::Unknown;
      r.reason = a.reason;
      r.bound = depth - 1;
    } else {
      answer = false;
      r.bound = depth;
    }
    solver.pop();
    return answer;
  };
  // Deadlocks first, depth by depth (the shortest trace). Depths past the end of every execution are unsat at
  // once, so the execution-length bound is not needed to find a deadlock: asking for it only when none is found
  // saves one query per depth (a third of the time on the five-leg bench problem).
  for (int depth = 0; depth <= options.bound; ++depth) {
    const std::optional<bool> found = dead_at(depth);
    if (!found) return finish();
    if (*found) return finish();
  }
  // None within the bound. Every execution ends within L steps? Then every reachable state was checked when
  // L <= bound. Otherwise, for all bounds: k-induction (k <= bound + 1, so the base case is the BMC above), then
  // deeper execution-length bounds, looking for deadlocks up to L.
  std::optional<int> length = execution_length_bound(task, options.bound, options.timeout_ms);
  std::string why;
  if (!length && options.for_all_bounds) {
    const int deepest = std::min(options.induction_depth, options.bound + 1);
    for (int k = 1; k <= deepest; ++k) {
      std::string smt2, reason;
      const std::optional<bool> step = induction_step_holds(task, k, options.timeout_ms, &smt2, &reason);
      if (step && *step) {
        r.status = DeadlockResult::Status::ProvenFree;
        r.induction_depth = k;
        r.smt2 = std::move(smt2);
        return finish();
      }
      if (!step) {
        why = "k-induction step for k = " + std::to_string(k) + ": " + reason;
        break;
      }
      if (k == deepest) why = "k-induction step fails for k <= " + std::to_string(deepest);
    }
    if (deepest < 1) why = "k-induction not tried";
    if (options.max_depth > options.bound) length = execution_length_bound(task, options.max_depth, options.timeout_ms);
  }
  if (length && *length > options.bound) {
    for (int depth = options.bound + 1; depth <= *length; ++depth) {
      const std::optional<bool> found = dead_at(depth);
      if (!found || *found) return finish();
    }
  }
  if (length) {
    r.status = DeadlockResult::Status::ProvenFree;
    r.longest_execution = *length;
    r.bound = std::max(r.bound, *length);
    // The proof of the length bound: no execution of L + 1 steps.
    z3::solver exec(ctx);
    exec.add(enc.initial());
    for (int t = 0; t <= *length; ++t) exec.add(enc.transition(t));
    r.smt2 = script(exec, "no execution of " + std::to_string(*length + 1) + " steps (unsat = length bound)");
    return finish();
  }
  r.status = DeadlockResult::Status::NoneWithinBound;
  if (options.for_all_bounds)
    r.reason = "for every bound: unknown (no execution-length bound within " +
               std::to_string(std::max(options.bound, options.max_depth)) + " steps; " + why + ")";
  return finish();
}

std::optional<bool> induction_step_holds(const model::GroundTask& task, int k, unsigned timeout_ms, std::string* smt2,
                                         std::string* reason) {
  z3::context ctx;
  detail::GroundEncoder enc(ctx, task, false);
  z3::solver solver = bmc_solver(ctx);
  for (int t = 0; t < k; ++t) {
    solver.add(enc.transition(t));
    solver.add(enc.goal(t) || !enc.none_applicable(t));
  }
  solver.add(!enc.goal(k));
  solver.add(enc.none_applicable(k));
  // Simple path: pairwise different states (a reachable dead state has a shortest path to it, and that is simple).
  for (int i = 0; i < k; ++i)
    for (int j = i + 1; j <= k; ++j) {
      z3::expr_vector differ(ctx);
      for (std::size_t p = 0; p < task.propositions.size(); ++p)
        differ.push_back(enc.proposition(static_cast<int>(p), i) != enc.proposition(static_cast<int>(p), j));
      for (std::size_t v = 0; v < task.numeric_variables.size(); ++v)
        differ.push_back(enc.variable(static_cast<int>(v), i) != enc.variable(static_cast<int>(v), j));
      solver.add(z3::mk_or(differ));
    }
  const detail::SolverAnswer a = detail::run_solver(solver, timeout_ms);
  if (a.result == z3::unknown) {
    if (reason) *reason = a.reason;
    return std::nullopt;
  }
  if (a.result == z3::unsat && smt2)
    *smt2 = script(solver, std::to_string(k) + "-induction step: " + std::to_string(k) +
                               " non-dead pairwise different states followed by a dead one (unsat = deadlock-free "
                               "for every bound, with no deadlock within " + std::to_string(k - 1) + " steps)");
  return a.result == z3::unsat;
}

std::optional<int> execution_length_bound(const model::GroundTask& task, int max_depth, unsigned timeout_ms) {
  z3::context ctx;
  detail::GroundEncoder enc(ctx, task, false);
  z3::solver solver = bmc_solver(ctx);
  solver.add(enc.initial());
  for (int depth = 0; depth <= max_depth; ++depth) {
    solver.add(enc.transition(depth));
    const detail::SolverAnswer a = detail::run_solver(solver, timeout_ms);
    if (a.result == z3::unsat) return depth;
    if (a.result == z3::unknown) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace auvplan::verify
