#pragma once
// Certified plans: one JSON document per plan with everything needed to re-check it without auvplan:
//   domain / problem: SHA-256 of the PDDL text auvplan writes for them (model/pddl_writer.hpp), and that text;
//   plan: the steps; validation: the exact validator's verdict and metric;
//   optimality: Z3's bounded optimality result (bound k, whether k is the problem's proven execution-length bound
//     so the claim covers every plan, tolerance, Z3 version, time) and the SMT-LIB2 script of the query, so
//     `z3 FILE` re-checks it (unsat = no plan of at most k steps is cheaper than cost - tolerance).
#include <optional>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/optimality.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::verify {

struct CertificateOptions {
  // Steps of the optimality query; 0: the problem's execution-length bound (found by BMC, up to max_depth),
  // which makes the certificate global.
  int bound = 0;
  int max_depth = 64;
  Rational tolerance{0};
  unsigned timeout_ms = 600000;
};

struct Certificate {
  std::string domain_sha256, problem_sha256;
  std::string domain_pddl, problem_pddl;
  std::vector<std::string> plan;
  ValidationResult validation;
  bool optimality_checked = false;      // false when the plan is invalid or the task has no metric
  bool global = false;                  // bound is the proven execution-length bound
  std::optional<OptimalityResult> optimality;
  std::string z3_version;
};

Certificate certify_plan(const model::Domain& domain, const model::Problem& problem,
                         const std::vector<PlanStep>& plan, const CertificateOptions& options = {});

// The certificate as JSON text (2-space indented): {"format": "auvplan-certificate-1", "digest_algorithm":
// "sha256", "domain": {...}, "problem": {...}, "plan": [...], "validation": {...}, "optimality": {...}}.
std::string to_json(const Certificate& c);

}  // namespace auvplan::verify
