#pragma once
// How the optimality certificate checker turns the metric into step costs, decided from the lifted domain and
// problem alone (no planner code). Supported: no metric (each step costs 1), or minimize / maximize a linear form
// over "cost functions" with constant coefficients: functions that occur in the metric, are changed only by
// increase / decrease effects and are read nowhere else (no precondition, effect condition, effect value or goal).
// Then a step's cost M(s') - M(s) does not depend on the cost functions' own values, so states that differ only in
// them are the same search state, and the checker leaves them out of its state key.
//
// Every step cost must be >= 0 in every reachable state, or a bound by g alone (h = 0) would not be admissible. This
// is proved by a sign analysis: the greatest set N of functions such that every initial value is >= 0 and every
// effect keeps them >= 0 whenever all of N are >= 0 before the step (an inductive invariant over reachable states);
// then each cost effect's value must be >= 0 (<= 0 for a decrease, or where the metric's coefficient is negative)
// by the signs of constants, static values and N.
#include <map>
#include <set>
#include <string>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/evaluator.hpp"
#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

// What the sign analysis knows of an expression's value in every reachable state.
struct Sign {
  bool nonneg = false;
  bool nonpos = false;
};

class SignAnalysis {
 public:
  // `updated`: the functions some effect changes (the others keep their initial values).
  SignAnalysis(const model::Problem& problem, const std::set<std::string>& updated);
  // Undefined initial values count as nonnegative: reading one fails the step.
  bool initially_nonneg(const std::string& function) const;
  // The sign of `e` when every function in `nonneg` is >= 0.
  Sign of(const model::Expression& e, const std::set<std::string>& nonneg) const;

 private:
  struct Initial {
    bool seen = false;
    bool nonneg = true;
    bool nonpos = true;
  };
  std::map<std::string, Initial> initial_;
  const std::set<std::string>& updated_;
};

struct CertificateCosts {
  bool supported = false;
  std::string reason;  // when not supported: why
  bool unit = false;   // no metric: every step costs 1
  bool minimize = true;
  std::set<std::string> cost_functions;  // left out of the state key
  std::set<std::string> nonnegative;     // N of the sign analysis
  std::set<std::string> updated;         // the functions some effect changes
};

CertificateCosts analyse_certificate_costs(const model::Domain& domain, const model::Problem& problem);

// The metric in minimisation form at `state` (E for minimize E, -E for maximize E); 0 for unit costs. Throws
// EvaluationError when undefined.
Rational min_form_metric(const CertificateCosts& costs, const Evaluator& ev, const model::Problem& problem,
                         const State& state);

// The functions an expression or a condition reads (inserted into `out`).
void functions_in(const model::Expression& e, std::set<std::string>& out);
void functions_in(const model::Condition& c, std::set<std::string>& out);

}  // namespace auvplan::verify
