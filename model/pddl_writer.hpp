#pragma once
// The PDDL writer: strict PDDL 2.1 text for VAL, OPTIC, ENHSP and Metric-FF. Declares exactly the requirements
// used (model/requirements.hpp), writes numbers in canonical decimal form (never with an exponent), and indents
// for reading. read_domain(write_domain(d)) equals d structurally, except `requirements`, which become
// used_requirements(d) (docs/pddl.md).
#include <string>

#include "model/condition.hpp"
#include "model/domain.hpp"
#include "model/expression.hpp"
#include "model/problem.hpp"

namespace auvplan::model {

// Both check their input first (check_domain / check_problem) and throw ModelError rather than emit bad PDDL.
std::string write_domain(const Domain& domain);
std::string write_problem(const Problem& problem, const Domain& domain);

// One-line PDDL text of a formula, e.g. "(> (sonar_range) (total_uncertainty))"; for messages and reports.
std::string to_pddl(const Expression& expression);
std::string to_pddl(const Condition& condition);
std::string to_pddl(const Effect& effect);

}  // namespace auvplan::model
