// auvplan verify: Z3 proofs over a domain (invariant preservation for every problem satisfying the assumptions),
// and over a problem (initialisation, deadlocks by bounded model checking, bounded optimality of a plan, plan
// certificates). Exit 0 when everything asked for holds, 1 when an obligation is refuted or unknown, a deadlock is
// found, or a cheaper plan exists, 2 on bad input.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"
#include "planner/cli/resource_limits.hpp"
#include "verify/certificate.hpp"
#include "verify/deadlock.hpp"
#include "verify/invariant_file.hpp"
#include "verify/invariants.hpp"
#include "verify/loss.hpp"
#include "verify/optimality.hpp"
#include "verify/optimality_certificate_check.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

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
  std::string check_certificate;  // --check-certificate: an optimality certificate of `solve --certificate`
  bool validator_replay = false;  // --validator-replay: the validator recomputes every listed state as well
  std::string tolerance = "0";
  unsigned timeout_s = 600;
  bool deadlock_free = false;
  bool comm_guard = false;
  bool deadlock_free_repaired = false;
  std::vector<std::string> loss_check;  // ORIGINAL_DOMAIN [ORIGINAL_PROBLEM]
  bool json = false;
  LimitOptions limits{.time_limit_s = 3600.0};
};

nlohmann::json counterexample_json(const verify::Counterexample& c) {
  nlohmann::json j{{"universe", nlohmann::json::object()},
                   {"arguments", nlohmann::json::object()},
                   {"values", nlohmann::json::array()},
                   {"truncated", c.truncated}};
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
  const ResourceLimits limits(o.limits);
  limits.bound_solver();  // every Z3 query: the time and memory left (verify/solver_limits.hpp)
  Stop stopped = Stop::None;
  const auto note = [&](const std::string& reason) {  // an unknown because of our limits
    if (reason.starts_with("time limit") && stopped == Stop::None) stopped = Stop::Timeout;
    if (reason.starts_with("memory limit") && stopped == Stop::None) stopped = Stop::Memory;
  };
  const bool builtin = o.domain == "survey";
  model::SurveyModel survey;
  model::Domain domain;
  if (builtin) {
    survey = model::survey_model({.deadlock_free = o.deadlock_free,
                                  .comm_guard = o.comm_guard,
                                  .deadlock_free_repaired = o.deadlock_free_repaired});
    domain = survey.domain;
  } else {
    if (o.deadlock_free || o.comm_guard || o.deadlock_free_repaired)
      throw model::InputError(
          "--deadlock-free, --deadlock-free-repaired and --comm-guard apply to the built-in 'survey' domain only");
    domain = model::read_domain_file(o.domain);
  }
  std::optional<model::Problem> problem;
  if (!o.problem.empty()) problem = read_problem_noting(o.problem, domain);
  const bool loss = !o.loss_check.empty();
  const bool check_certificate = !o.check_certificate.empty();
  if ((o.deadlock || !o.optimality_plan.empty() || loss || check_certificate) && !problem)
    throw model::InputError("--deadlock, --optimality, --loss-check and --check-certificate need a PROBLEM");
  if (o.loss_check.size() > 2) throw model::InputError("--loss-check takes ORIGINAL_DOMAIN [ORIGINAL_PROBLEM]");
  if (!o.certificate.empty() && o.optimality_plan.empty())
    throw model::InputError("--certificate needs --optimality PLAN");
  if (!o.invariants && !o.deadlock && o.optimality_plan.empty() && !loss && !check_certificate)
    throw model::InputError(
        "nothing to verify: give --invariants, --deadlock, --optimality PLAN, --loss-check or --check-certificate");
  // Read before any proof runs: a malformed certificate is bad input (exit 2), naming its file, line and field.
  std::optional<verify::OptimalityCertificate> optimality_certificate;
  if (check_certificate) optimality_certificate = verify::read_optimality_certificate_file(o.check_certificate);
  // The original domain of --loss-check ('survey': the built-in one without the deadlock options) and its
  // problem (default: PROBLEM without the facts of predicates the original does not declare, e.g. has_survey).
  std::optional<model::Domain> original_domain;
  std::optional<model::Problem> original_problem;
  if (loss) {
    if (o.loss_check[0] == "survey")
      original_domain = model::survey_domain({.comm_guard = o.comm_guard});
    else
      original_domain = model::read_domain_file(o.loss_check[0]);
    if (o.loss_check.size() == 2) {
      original_problem = model::read_problem_file(o.loss_check[1], *original_domain);
    } else {
      original_problem = *problem;
      std::erase_if(original_problem->initial_atoms, [&](const auto& a) {
        return std::none_of(original_domain->predicates.begin(), original_domain->predicates.end(),
                            [&](const auto& p) { return p.name == a.predicate; });
      });
    }
  }

  bool holds = true;
  nlohmann::json out;
  if (o.invariants) {
    verify::InvariantFile inv;
    if (!o.invariants_file.empty())
      inv = verify::read_invariants_file(o.invariants_file, domain);
    else if (builtin)
      inv = {survey.invariants, survey.assumptions};
    else
      throw model::InputError("--invariants needs a FILE for a PDDL domain");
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
      nlohmann::json j{{"name", r.obligation.name},
                       {"action", r.obligation.action},
                       {"result", to_string(r.verdict)},
                       {"counterexample", nullptr},
                       {"time_s", r.time_s},
                       {"vacuous", r.vacuous}};
      if (r.verdict == verify::Verdict::Refuted && r.obligation.name != "assumptions/init")
        j["counterexample"] = counterexample_json(r.counterexample);
      if (!r.reason.empty()) j["reason"] = r.reason;
      note(r.reason);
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
    const verify::DeadlockResult r =
        verify::find_deadlock(*task, {.bound = o.bound > 0 ? o.bound : 20, .timeout_ms = o.timeout_s * 1000});
    holds = holds && (r.status == verify::DeadlockResult::Status::ProvenFree ||
                      r.status == verify::DeadlockResult::Status::NoneWithinBound);
    out["deadlock"] = {{"result", to_string(r.status)}, {"bound", r.bound}, {"trace", r.trace}, {"time_s", r.time_s}};
    if (r.longest_execution) out["deadlock"]["longest_execution"] = *r.longest_execution;
    if (r.induction_depth) out["deadlock"]["induction_depth"] = *r.induction_depth;
    if (!r.reason.empty()) out["deadlock"]["reason"] = r.reason;
    note(r.reason);
    if (!o.json) {
      std::cout << "deadlock: " << to_string(r.status) << " (bound " << r.bound;
      if (r.longest_execution) std::cout << ", no execution longer than " << *r.longest_execution << " steps";
      if (r.induction_depth) std::cout << ", by " << *r.induction_depth << "-induction";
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
    nlohmann::json j{
        {"result", "unknown"}, {"bound", nullptr}, {"cost", nullptr}, {"plan", c.plan}, {"global", c.global}};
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
      note(r.reason);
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
  if (loss) {
    const model::GroundTask original = model::ground(*original_domain, *original_problem);
    const model::GroundTask with_option = task ? *task : model::ground(domain, *problem);
    verify::LossOptions lo;
    if (o.bound > 0) lo.prefix_bound = lo.suffix_bound = o.bound;
    lo.timeout_ms = o.timeout_s * 1000;
    const verify::LossResult r = verify::check_loss(original, with_option, lo);
    holds = holds && r.status == verify::LossResult::Status::LossFree;
    if (r.status == verify::LossResult::Status::Lost) {
      // The counterexample's plans are printed: each passes the exact validator first (docs/reliability.md). The
      // option's prefix with the original suffix is a plan of the original problem; with the option's own plan from
      // the state, one of the option's problem.
      const auto check = [](const model::Domain& d, const model::Problem& p, std::vector<std::string> plan,
                            const std::vector<std::string>& suffix, const std::string& what) {
        plan.insert(plan.end(), suffix.begin(), suffix.end());
        const verify::ValidationResult v = verify::validate(d, p, verify::plan_from_action_strings(plan));
        if (!v.valid) throw std::logic_error(what + " fails the exact validator (" + v.summary() + "); not output");
      };
      check(*original_domain, *original_problem, r.option_prefix, r.original_suffix,
            "the loss counterexample's original plan");
      if (r.option_cost) check(domain, *problem, r.option_prefix, r.option_plan, "the option's plan");
    }
    nlohmann::json j{{"result", to_string(r.status)},  {"prefix_bound", r.prefix_bound},
                     {"suffix_bound", r.suffix_bound}, {"global", r.global},
                     {"iterations", r.iterations},     {"time_s", r.time_s}};
    if (!r.reason.empty()) j["reason"] = r.reason;
    note(r.reason);
    if (r.status == verify::LossResult::Status::Lost) {
      nlohmann::json values = nlohmann::json::object();
      for (const auto& [name, value] : r.state_values) values[name] = value.exact_string();
      j["counterexample"] = {{"option_prefix", r.option_prefix},
                             {"state", r.state_true},
                             {"values", values},
                             {"original_suffix", r.original_suffix},
                             {"original_cost", r.original_cost.exact_string()},
                             {"option_cost", r.option_cost ? nlohmann::json(r.option_cost->exact_string()) : nullptr},
                             {"option_plan", r.option_plan}};
    }
    out["loss"] = j;
    if (!o.json) {
      std::cout << "loss check: " << to_string(r.status) << " (states within " << r.prefix_bound
                << " option steps, original suffixes of at most " << r.suffix_bound << " steps"
                << (r.global ? ", the execution-length bounds: every state and suffix" : "") << ", " << r.iterations
                << " candidates, " << r.time_s << " s)" << (r.reason.empty() ? "" : "  " + r.reason) << "\n";
      if (r.status == verify::LossResult::Status::Lost) {
        std::cout << "  the option reaches the state by:\n";
        for (const auto& step : r.option_prefix) std::cout << "    " << step << "\n";
        std::cout << "  state:";
        for (const auto& p : r.state_true) std::cout << " " << p;
        for (const auto& [name, value] : r.state_values) std::cout << " " << name << "=" << value.to_string();
        std::cout << "\n  the original domain continues with (cost " << r.original_cost.to_string() << "):\n";
        for (const auto& step : r.original_suffix) std::cout << "    " << step << "\n";
        if (r.option_cost) {
          std::cout << "  the option's best from there costs " << r.option_cost->to_string() << ":\n";
          for (const auto& step : r.option_plan) std::cout << "    " << step << "\n";
        } else {
          std::cout << "  the option cannot reach the goal from there within " << r.suffix_bound << " steps\n";
        }
      }
    }
  }
  if (check_certificate) {
    const verify::CertificateVerdict v =
        verify::check_optimality_certificate(domain, *problem, *optimality_certificate, {o.validator_replay});
    holds = holds && v.kind == verify::CertificateVerdict::Kind::Certified;
    const char* result = v.kind == verify::CertificateVerdict::Kind::Certified  ? "certified"
                         : v.kind == verify::CertificateVerdict::Kind::Rejected ? "rejected"
                                                                                : "unsupported";
    nlohmann::json j{{"result", result},
                     {"claim", v.claim},
                     {"bound", v.bound.empty() ? nlohmann::json(nullptr) : nlohmann::json(v.bound)},
                     {"states", v.states},
                     {"expanded", v.expanded},
                     {"candidate_actions", v.candidate_actions},
                     {"successors", v.successors},
                     {"fallbacks", v.fallbacks},
                     {"tree_edges", v.tree_edges},
                     {"beyond_bound", v.beyond_bound},
                     {"dominance_comparisons", v.dominance_comparisons},
                     {"time_s", v.time_s},
                     {"failure", nullptr}};
    if (v.claim == "bound" && v.kind == verify::CertificateVerdict::Kind::Certified) {
      j["derived_bound"] = v.derived_bound;  // the bound the frontier establishes with the checker's goal bound h
      j["goal_bound"] = v.goal_bound;
    }
    if (v.kind == verify::CertificateVerdict::Kind::Rejected)
      j["failure"] = {{"state", v.state >= 0 ? nlohmann::json(v.state) : nlohmann::json(nullptr)},
                      {"line", v.line > 0 ? nlohmann::json(v.line) : nlohmann::json(nullptr)},
                      {"action", v.action.empty() ? nlohmann::json(nullptr) : nlohmann::json(v.action)},
                      {"condition", v.condition},
                      {"detail", v.detail}};
    if (!v.reason.empty()) j["reason"] = v.reason;
    out["certificate_check"] = j;
    if (!o.json)
      std::cout << "certificate " << o.check_certificate << ": " << v.summary() << " (" << v.time_s << " s)\n";
  }
  out.update(limits.report(stopped));
  if (o.json)
    std::cout << out.dump(2) << "\n";
  else if (stopped != Stop::None)
    std::cout << "stopped by the " << (stopped == Stop::Timeout ? "time" : "memory") << " limit after "
              << limits.elapsed_s() << " s\n";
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
  CLI::Option* invariants =
      cmd->add_option("--invariants", options->invariants_file,
                      "Prove invariants: from FILE ((:invariant NAME COND) / (:assumption NAME COND)), or the survey "
                      "domain's own")
          ->expected(0, 1);
  cmd->add_flag("--deadlock", options->deadlock, "Search deadlocks from the problem's initial state (BMC)");
  cmd->add_option("--bound", options->bound,
                  "Steps for --deadlock (default 20) and --optimality (default: the "
                  "proven execution-length bound)");
  cmd->add_option("--optimality", options->optimality_plan, "Certify that PLAN (IPC plan file) is cost-optimal");
  cmd->add_option("--tolerance", options->tolerance, "Cheaper means cheaper by more than this (default 0)");
  cmd->add_option("--certificate", options->certificate, "Write the plan certificate (JSON) to FILE");
  cmd->add_option("--check-certificate", options->check_certificate,
                  "Check an optimality certificate written by `solve --optimal --certificate FILE` (exact, without "
                  "Z3): exit 0 certified, 1 rejected or unsupported, 2 malformed");
  cmd->add_flag("--validator-replay", options->validator_replay,
                "With --check-certificate: the validator's own step recomputes every listed state too, and the check "
                "is unsupported where the checker's compiled step disagrees (slower)");
  cmd->add_option("--timeout", options->timeout_s, "Z3 timeout per query in seconds (default 600)");
  add_limit_options(*cmd, options->limits,
                    "Wall-clock limit in seconds for the whole verification; queries not reached are unknown "
                    "(\"time limit\")",
                    "Memory limit of the process in MiB: each Z3 query gets what is left (Z3's max_memory)");
  cmd->add_flag("--deadlock-free", options->deadlock_free, "Built-in survey domain with has_survey");
  cmd->add_flag("--deadlock-free-repaired", options->deadlock_free_repaired,
                "Built-in survey domain with the repaired deadlock fix (auvplan domain --help)");
  cmd->add_flag("--comm-guard", options->comm_guard, "Built-in survey domain with the communication guard");
  cmd->add_option("--loss-check", options->loss_check,
                  "Does DOMAIN lose plans of ORIGINAL_DOMAIN ('survey': the built-in one without the deadlock "
                  "options)? From every state DOMAIN reaches, the original's plans of the same cost must remain "
                  "(ORIGINAL_PROBLEM default: PROBLEM without facts of predicates ORIGINAL_DOMAIN lacks)")
      ->expected(1, 2);
  cmd->add_flag("--json", options->json, "Print one JSON object: obligations, deadlock, optimality");
  cmd->callback([options, invariants, &selected] {
    options->invariants = invariants->count() > 0;
    selected = [options] { return run_verify(*options); };
  });
}

}  // namespace auvplan::cli
