#include "verify/z3_run.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "verify/solver_limits.hpp"
#include "verify/z3_version.hpp"

namespace auvplan::verify {

std::string z3_version() {
  unsigned major = 0, minor = 0, build = 0, revision = 0;
  Z3_get_version(&major, &minor, &build, &revision);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(build);
}

namespace {
SolverLimits& limits_storage() {
  static SolverLimits limits;
  return limits;
}
// The process's memory after the previous query: what was built since then (typically one more BMC step or one
// more candidate's encoding) is expected again before the next query.
std::size_t& memory_after_last_query() {
  static std::size_t bytes = 0;
  return bytes;
}
}  // namespace

void set_solver_limits(SolverLimits limits) { limits_storage() = std::move(limits); }
const SolverLimits& solver_limits() { return limits_storage(); }
std::size_t z3_allocated_bytes() { return static_cast<std::size_t>(Z3_get_estimated_alloc_size()); }

namespace detail {

SolverAnswer run_solver(z3::solver& solver, unsigned timeout_ms) {
  return run_solver(solver, timeout_ms, z3::expr_vector(solver.ctx()));
}

SolverAnswer run_solver(z3::solver& solver, unsigned timeout_ms, const z3::expr_vector& assumptions) {
  SolverAnswer a;
  const auto start = std::chrono::steady_clock::now();
  const SolverLimits& limits = solver_limits();
  // The process-wide bounds (solver_limits.hpp): the time left and the memory left for Z3.
  bool ours_time = false;
  unsigned timeout = timeout_ms == 0 ? 4294967295u : timeout_ms;
  if (limits.deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*limits.deadline - start).count();
    if (left <= 0) {
      a.reason = "time limit";
      return a;
    }
    if (static_cast<unsigned long long>(left) <= timeout) {
      timeout = static_cast<unsigned>(left);
      ours_time = true;
    }
  }
  unsigned max_memory_mib = 4294967295u;
  if (limits.memory_limit_bytes > 0 && limits.memory_in_use) {
    const std::size_t z3 = z3_allocated_bytes();
    const std::size_t in_use = limits.memory_in_use();
    const std::size_t outside = in_use > z3 ? in_use - z3 : 0;
    const std::size_t previous = memory_after_last_query();
    // Room for the next encoding step and for Z3's tables, which grow by doubling between queries (measured:
    // jumps of 36 MiB in one BMC step of 1,600 actions): the larger of what was built since the last query and what
    // Z3 holds now.
    const std::size_t reserve = std::max(previous > 0 && in_use > previous ? in_use - previous : 0, z3);
    const std::size_t mib = std::size_t{1} << 20;
    if (in_use + reserve + mib > limits.memory_limit_bytes) {  // the next encoding step would not fit
      a.reason = "memory limit";
      return a;
    }
    max_memory_mib = static_cast<unsigned>(
        std::min<std::size_t>((limits.memory_limit_bytes - outside - reserve) / mib, 4294967294u));
  }
  z3::params p(solver.ctx());
  p.set("timeout", timeout);
  p.set("max_memory", max_memory_mib);
  solver.set(p);
  try {
    a.result = assumptions.empty() ? solver.check() : solver.check(assumptions);
    if (a.result == z3::unknown) a.reason = solver.reason_unknown();
  } catch (const z3::exception& e) {
    a.result = z3::unknown;
    a.reason = e.msg();
  }
  if (max_memory_mib != 4294967295u) {  // the solver keeps the bound: its next push or add would throw
    z3::params unbounded(solver.ctx());
    unbounded.set("max_memory", 4294967295u);
    solver.set(unbounded);
    memory_after_last_query() = limits.memory_in_use();
  }
  if (a.result == z3::unknown) {
    const bool past_deadline = limits.deadline && std::chrono::steady_clock::now() >= *limits.deadline;
    if (ours_time && (past_deadline || a.reason == "timeout" || a.reason == "canceled"))
      a.reason = "time limit (Z3: " + a.reason + ")";
    else if (max_memory_mib != 4294967295u && a.reason.find("memory") != std::string::npos)
      a.reason = "memory limit (Z3: " + a.reason + ")";
  }
  a.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return a;
}

}  // namespace detail
}  // namespace auvplan::verify
