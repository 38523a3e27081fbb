#pragma once
// Internal to verify/ (includes z3++.h): running a solver with a timeout, and Z3's version.
#include <string>

#include <z3++.h>

namespace auvplan::verify::detail {

struct SolverAnswer {
  z3::check_result result = z3::unknown;
  std::string reason;  // reason_unknown when result is unknown
  double time_s = 0.0;
};

// Sets the timeout (ms, 0 = none) and checks.
SolverAnswer run_solver(z3::solver& solver, unsigned timeout_ms);
SolverAnswer run_solver(z3::solver& solver, unsigned timeout_ms, const z3::expr_vector& assumptions);

}  // namespace auvplan::verify::detail
