#pragma once
// Process-wide bounds on every Z3 query verify/ makes (issue 7, docs/reliability.md): an overall deadline and a memory
// limit. Set once by the program (auvplan verify / plan --time-limit, --memory-limit) before any query. Each query
// then gets Z3's solver parameters `timeout` = min(its own timeout, the time left) and `max_memory` = the limit minus
// the process's memory outside Z3; a query after the deadline, or with no memory left, is not run and answers unknown
// with the reason "time limit" / "memory limit". Z3's own reasons ("timeout", "max. memory exceeded") are reported
// as "time limit (Z3: timeout)" / "memory limit (Z3: max. memory exceeded)" when the bound was ours.
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>

namespace auvplan::verify {

struct SolverLimits {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::size_t memory_limit_bytes = 0;  // 0: none
  // The process's memory in use (bytes), e.g. its resident set size; needed with memory_limit_bytes.
  std::function<std::size_t()> memory_in_use;
};

void set_solver_limits(SolverLimits limits);
const SolverLimits& solver_limits();

// Bytes Z3 has allocated in this process (all contexts).
std::size_t z3_allocated_bytes();

}  // namespace auvplan::verify
