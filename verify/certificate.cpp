#include "verify/certificate.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

#include "model/grounding.hpp"
#include "model/pddl_writer.hpp"
#include "verify/deadlock.hpp"
#include "verify/sha256.hpp"
#include "verify/z3_version.hpp"

namespace auvplan::verify {

Certificate certify_plan(const model::Domain& domain, const model::Problem& problem, const std::vector<PlanStep>& plan,
                         const CertificateOptions& options) {
  Certificate c;
  c.domain_pddl = model::write_domain(domain);
  c.problem_pddl = model::write_problem(problem, domain);
  c.domain_sha256 = sha256_hex(c.domain_pddl);
  c.problem_sha256 = sha256_hex(c.problem_pddl);
  for (const auto& s : plan) c.plan.push_back(s.to_string());
  c.validation = validate(domain, problem, plan, {.keep_trace = false, .on_state = {}});
  c.z3_version = z3_version();
  if (!c.validation.valid || !c.validation.metric) return c;
  const model::GroundTask task = model::ground(domain, problem);
  CostOptions cost{options.bound, options.tolerance, options.timeout_ms};
  if (cost.bound <= 0) {
    const std::optional<int> length = execution_length_bound(task, options.max_depth, options.timeout_ms);
    if (!length) {
      OptimalityResult r;
      r.reason = "no execution-length bound within " + std::to_string(options.max_depth) + " steps; give a bound";
      c.optimality = r;
      return c;
    }
    cost.bound = *length;
    c.global = true;
  }
  // The validator's metric is in the problem's sense; the SMT query minimises (negates a maximised metric).
  const Rational claimed = c.validation.minimize ? *c.validation.metric : -*c.validation.metric;
  c.optimality = certify_cost(task, claimed, cost);
  c.optimality_checked = true;
  if (c.optimality->status == OptimalityResult::Status::Improved) {
    // Every plan auvplan outputs has passed the exact validator (docs/reliability.md), Z3's cheaper plan included.
    const ValidationResult better = validate(domain, problem, plan_from_action_strings(c.optimality->better_plan));
    if (!better.valid || !better.metric ||
        !((c.validation.minimize ? *better.metric : -*better.metric) < claimed - options.tolerance)) {
      throw std::logic_error("Z3's cheaper plan fails the exact validator (" + better.summary() + "); not output");
    }
  }
  return c;
}

std::string to_json(const Certificate& c) {
  using nlohmann::json;
  json j;
  j["format"] = "auvplan-certificate-1";
  j["digest_algorithm"] = "sha256 (FIPS 180-4) of the PDDL text below";
  j["domain"] = {{"sha256", c.domain_sha256}, {"pddl", c.domain_pddl}};
  j["problem"] = {{"sha256", c.problem_sha256}, {"pddl", c.problem_pddl}};
  j["plan"] = c.plan;
  json v{{"valid", c.validation.valid},
         {"summary", c.validation.summary()},
         {"metric", nullptr},
         {"metric_exact", nullptr}};
  if (c.validation.metric) {
    v["metric"] = c.validation.metric->to_double();
    v["metric_exact"] = c.validation.metric->exact_string();
  }
  j["validation"] = v;
  json o = nullptr;
  if (c.optimality) {
    const OptimalityResult& r = *c.optimality;
    o = {{"result", to_string(r.status)},
         {"bound", r.bound},
         {"global", c.global},
         {"tolerance", r.tolerance.exact_string()},
         {"cost", r.claimed.exact_string()},
         {"z3_version", c.z3_version},
         {"time_s", r.time_s},
         {"reason", r.reason},
         {"better_cost", r.better_cost ? json(r.better_cost->exact_string()) : json(nullptr)},
         {"better_plan", r.better_plan},
         {"smt2", r.smt2}};
  }
  j["optimality"] = o;
  return j.dump(2);
}

}  // namespace auvplan::verify
