#include "verify/z3_run.hpp"

#include <chrono>

#include "verify/z3_version.hpp"

namespace auvplan::verify {

std::string z3_version() {
  unsigned major = 0, minor = 0, build = 0, revision = 0;
  Z3_get_version(&major, &minor, &build, &revision);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(build);
}

namespace detail {

SolverAnswer run_solver(z3::solver& solver, unsigned timeout_ms) {
  return run_solver(solver, timeout_ms, z3::expr_vector(solver.ctx()));
}

SolverAnswer run_solver(z3::solver& solver, unsigned timeout_ms, const z3::expr_vector& assumptions) {
  z3::params p(solver.ctx());
  p.set("timeout", timeout_ms == 0 ? 4294967295u : timeout_ms);
  solver.set(p);
  SolverAnswer a;
  const auto start = std::chrono::steady_clock::now();
  try {
    a.result = assumptions.empty() ? solver.check() : solver.check(assumptions);
    if (a.result == z3::unknown) a.reason = solver.reason_unknown();
  } catch (const z3::exception& e) {
    a.result = z3::unknown;
    a.reason = e.msg();
  }
  a.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return a;
}

}  // namespace detail
}  // namespace auvplan::verify
