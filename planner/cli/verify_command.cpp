// auvplan verify: Z3 proofs over a domain (invariant preservation for every problem satisfying the assumptions),
// and over a problem (initialisation, deadlocks by bounded model checking, bounded optimality of a plan, plan
// certificates). Exit 0 when everything asked for holds, 1 when an obligation is refuted or unknown, a deadlock is
// found, or a cheaper plan exists, 2 on bad input.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <iostream>
#include <optional>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"
#include "verify/certificate.hpp"
#include "verify/deadlock.hpp"
#include "verify/invariant_file.hpp"
#include "verify/invariants.hpp"
#include "verify/optimality.hpp"
#include "verify/plan_file.hpp"

namespace auvplan::cli {

namespace {

struct VerifyOptions {
  std::string domain;
  std::string problem;
  bool invariants = false;
  std::string invariants_file;
  bool deadlock = false;
  int bound = 0;  // 0: default (deadlock: 20; optimality: the execution-length bound)
  std::string optimality_plan;
  std::string certificate;
  std::string tolerance = "0";
  unsigned timeout_s = 600;
  bool deadlock_free = false;
  bool comm_guard = false;
  bool json = false;
};

nlohmann::json counterexample_json(const verify::Counterexample& c) {
  nlohmann::json j{{"universe", nlohmann::json::object()}, {"arguments", nlohmann::json::object()},
                   {"values", nlohmann::json::array()}, {"truncated", c.truncated}};
  for (const auto& u : c.universes) j["universe"][u.sort] = u.elements;
  for (const auto& a : c.arguments) j["arguments"][a.name] = a.before;
  for (const auto& v : c.values) {
    nlohmann::json e{{"name", v.name}, {"arguments", v.arguments}, {"before", v.before}};
    if (!v.after.empty()) e["after"] = v.after;
    j["values"].push_back(e);
  }
  return j;
}

int run_verify(const VerifyOptions& o) {
  const bool builtin = o.domain == "survey";
  model::SurveyModel survey;
  model::Domain domain;
  if (builtin) {
    survey = model::survey_model({.deadlock_free = o.deadlock_free, .comm_guard = o.comm_guard});
    domain = survey.domain;
  } else {
    if (o.deadlock_free || o.comm_guard)
      throw model::InputError("--deadlock-free and --comm-guard apply to the built-in 'survey' domain only");
    domain = model::read_domain_file(o.domain);
  }
  std::optional<model::Problem> problem;
  if (!o.problem.empty()) problem = model::read_problem_file(o.problem, domain);
  if ((o.deadlock || !o.optimality_plan.empty()) && !problem)
    throw model::InputError("--deadlock and --optimality need a PROBLEM");
  if (!o.certificate.empty() && o.optimality_plan.empty())
    throw model::InputError("--certificate needs --optimality PLAN");
  if (!o.invariants && !o.deadlock && o.optimality_plan.empty())
    throw model::InputError("nothing to verify: give --invariants, --deadlock or --optimality PLAN");

  bool holds = true;
  nlohmann::json out;
  if (o.invariants) {
    verify::InvariantFile inv;
    if (!o.invariants_file.empty()) inv = verify::read_invariants_file(o.invariants_file, domain);
    else if (builtin) inv = {survey.invariants, survey.assumptions};
    else throw model::InputError("--invariants needs a FILE for a PDDL domain");
    const verify::ProofOptions options{.timeout_ms = o.timeout_s * 1000};
    std::vector<verify::ObligationResult> results =
        verify::prove_preservation(domain, inv.invariants, inv.assumptions, options);
    if (problem) {
      auto init = verify::prove_initialisation(domain, *problem, inv.invariants, inv.assumptions, options);
      results.insert(results.begin(), init.begin(), init.end());
    }
    out["obligations"] = nlohmann::json::array();
    for (const auto& r : results) {
      holds = holds && r.verdict == verify::Verdict::Proven;
      nlohmann::json j{{"name", r.obligation.name},     {"action", r.obligation.action},
                       {"result", to_string(r.verdict)}, {"counterexample", nullptr},
                       {"time_s", r.time_s},             {"vacuous", r.vacuous}};
      if (r.verdict == verify::Verdict::Refuted && r.obligation.name != "assumptions/init")
        j["counterexample"] = counterexample_json(r.counterexample);
      if (!r.reason.empty()) j["reason"] = r.reason;
      out["obligations"].push_back(j);
      if (!o.json) {
        std::cout << to_string(r.verdict) << "  " << r.obligation.name << (r.vacuous ? "  (vacuous)" : "") << "  ("
                  << r.time_s << " s)" << (r.reason.empty() ? "" : "  " + r.reason) << "\n";
        if (r.verdict == verify::Verdict::Refuted && r.obligation.name != "assumptions/init")
          std::cout << verify::describe(r.counterexample);
      }
    }
  }
  std::optional<model::GroundTask> task;
  if (problem && (o.deadlock || !o.optimality_plan.empty())) task = model::ground(domain, *problem);
  if (o.deadlock) {
    const verify::DeadlockResult r = verify::find_deadlock(
        *task, {.bound = o.bound > 0 ? o.bound : 20, .timeout_ms = o.timeout_s * 1000});
    holds = holds && (r.status == verify::DeadlockResult::Status::ProvenFree ||
                      r.status == verify::DeadlockResult::Status::NoneWithinBound);
    out["deadlock"] = {{"result", to_string(r.status)}, {"bound", r.bound}, {"trace", r.trace},
                       {"time_s", r.time_s}};
    if (r.longest_execution) out["deadlock"]["longest_execution"] = *r.longest_execution;
    if (!r.reason.empty()) out["deadlock"]["reason"] = r.reason;
    if (!o.json) {
      std::cout << "deadlock: " << to_string(r.status) << " (bound " << r.bound;
      if (r.longest_execution) std::cout << ", no execution longer than " << *r.longest_execution << " steps";
      std::cout << ", " << r.time_s << " s)" << (r.reason.empty() ? "" : "  " + r.reason) << "\n";
      for (const auto& step : r.trace) std::cout << "  " << step << "\n";
    }
  }
  if (!o.optimality_plan.empty()) {
    const std::vector<verify::PlanStep> plan = verify::read_plan_file(o.optimality_plan);
    const verify::Rational tolerance(model::Number::parse(o.tolerance));
    const verify::Certificate c = verify::certify_plan(
        domain, *problem, plan, {.bound = o.bound, .tolerance = tolerance, .timeout_ms = o.timeout_s * 1000});
    if (!c.validation.valid) {
      std::cerr << "auvplan: the plan is invalid: " << c.validation.summary() << "\n";
      holds = false;
    }
    nlohmann::json j{{"result", "unknown"}, {"bound", nullptr}, {"cost", nullptr}, {"plan", c.plan},
                     {"global", c.global}};
    if (c.validation.metric) j["cost"] = c.validation.metric->exact_string();
    if (c.optimality) {
      const verify::OptimalityResult& r = *c.optimality;
      j["result"] = to_string(r.status);
      j["bound"] = r.bound;
      j["time_s"] = r.time_s;
      if (r.better_cost) {
        j["better_cost"] = r.better_cost->exact_string();
        j["better_plan"] = r.better_plan;
      }
      if (!r.reason.empty()) j["reason"] = r.reason;
      holds = holds && r.status == verify::OptimalityResult::Status::Proven;
    } else {
      holds = false;
    }
    out["optimality"] = j;
    if (!o.json) {
      std::cout << "optimality: " << j["result"].get<std::string>() << " (cost " << j["cost"].dump() << ", bound "
                << j["bound"].dump() << (c.global ? ", the execution-length bound: every plan" : "") << ")\n";
      if (j.contains("better_plan")) {
        std::cout << "  better plan, cost " << j["better_cost"].get<std::string>() << ":\n";
        for (const auto& s : j["better_plan"]) std::cout << "  " << s.get<std::string>() << "\n";
      }
    }
    if (!o.certificate.empty()) write_text_output(o.certificate, verify::to_json(c) + "\n");
  }
  if (o.json) std::cout << out.dump(2) << "\n";
  return holds ? kSuccess : kNo;
}

}  // namespace

void register_verify_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Prove invariants, find deadlocks and certify plan optimality with Z3 (docs/verification.md)");
  cmd->add_option("domain", options->domain, "PDDL domain file, or 'survey' for the built-in survey domain")
      ->required();
  cmd->add_option("problem", options->problem, "PDDL problem file");
  CLI::Option* invariants = cmd->add_option("--invariants", options->invariants_file,
                  "Prove invariants: from FILE ((:invariant NAME COND) / (:assumption NAME COND)), or the survey "
                  "domain's own")
      ->expected(0, 1);
  cmd->add_flag("--deadlock", options->deadlock, "Search deadlocks from the problem's initial state (BMC)");
  cmd->add_option("--bound", options->bound, "Steps for --deadlock (default 20) and --optimality (default: the "
                                             "proven execution-length bound)");
  cmd->add_option("--optimality", options->optimality_plan, "Certify that PLAN (IPC plan file) is cost-optimal");
  cmd->add_option("--tolerance", options->tolerance, "Cheaper means cheaper by more than this (default 0)");
  cmd->add_option("--certificate", options->certificate, "Write the plan certificate (JSON) to FILE");
  cmd->add_option("--timeout", options->timeout_s, "Z3 timeout per query in seconds (default 600)");
  cmd->add_flag("--deadlock-free", options->deadlock_free, "Built-in survey domain with has_survey");
  cmd->add_flag("--comm-guard", options->comm_guard, "Built-in survey domain with the communication guard");
  cmd->add_flag("--json", options->json, "Print one JSON object: obligations, deadlock, optimality");
  cmd->callback([options, invariants, &selected] {
    options->invariants = invariants->count() > 0;
    selected = [options] { return run_verify(*options); };
  });
}

}  // namespace auvplan::cli
