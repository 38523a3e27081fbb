#include "verify/deadlock.hpp"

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
}  // namespace

DeadlockResult find_deadlock(const model::GroundTask& task, const DeadlockOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  DeadlockResult r;
  z3::context ctx;
  detail::GroundEncoder enc(ctx, task, false);
  z3::solver solver(ctx);
  solver.add(enc.initial());
  auto finish = [&]() {
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  const int last = options.for_all_bounds ? std::max(options.bound, options.max_depth) : options.bound;
  for (int depth = 0; depth <= last; ++depth) {
    // Is there a dead state after exactly `depth` steps?
    if (depth <= options.bound || options.for_all_bounds) {
      solver.push();
      solver.add(!enc.goal(depth));
      solver.add(enc.none_applicable(depth));
      const detail::SolverAnswer a = detail::run_solver(solver, options.timeout_ms);
      if (a.result == z3::sat) {
        const z3::model m = solver.get_model();
        r.status = DeadlockResult::Status::Found;
        r.bound = depth;
        r.actions = enc.plan(m, depth);
        for (int id : r.actions) r.trace.push_back(task.actions[static_cast<std::size_t>(id)].to_string());
        r.smt2 = script(solver, "deadlock query at depth " + std::to_string(depth) + " (sat = deadlock)");
        solver.pop();
        return finish();
      }
      if (a.result == z3::unknown) {
        r.status = DeadlockResult::Status::Unknown;
        r.reason = a.reason;
        r.bound = depth - 1;
        solver.pop();
        return finish();
      }
      solver.pop();
      r.bound = depth;
    }
    // Does any execution have depth + 1 steps? If not, every reachable state was checked.
    solver.add(enc.transition(depth));
    const detail::SolverAnswer a = detail::run_solver(solver, options.timeout_ms);
    if (a.result == z3::unsat) {
      r.status = DeadlockResult::Status::ProvenFree;
      r.longest_execution = depth;
      r.smt2 = script(solver, "no execution of " + std::to_string(depth + 1) + " steps (unsat = length bound)");
      return finish();
    }
    if (a.result == z3::unknown && depth >= options.bound) break;
    if (!options.for_all_bounds && depth >= options.bound) break;
  }
  r.status = DeadlockResult::Status::NoneWithinBound;
  return finish();
}

std::optional<int> execution_length_bound(const model::GroundTask& task, int max_depth, unsigned timeout_ms) {
  z3::context ctx;
  detail::GroundEncoder enc(ctx, task, false);
  z3::solver solver(ctx);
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
