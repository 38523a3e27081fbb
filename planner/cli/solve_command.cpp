// auvplan solve: ground a PDDL domain and problem and run the numeric heuristic planner (planner/planner.hpp).
// Every improved plan is printed as it is found (IPC format with its cost), then the best plan, its cost, whether it
// is proven optimal, nodes expanded / generated and the time. Every plan is first replayed by the exact lifted
// validator (verify/validator.hpp): a plan it rejects, or whose metric disagrees with the planner's, is a bug and
// ends the program with exit 3 (it is never printed).
// Exit codes: 0 solved (a plan, optimal or not); 1 no plan: proven unsolvable, or the time / memory / node limit
// was reached first (status "timeout" / "memory" / "node_limit"); 2 bad input (files, unknown or, with --optimal,
// inadmissible heuristic); 3 internal error.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"
#include "planner/cli/resource_limits.hpp"
#include "planner/compiled_task.hpp"
#include "planner/heuristic.hpp"
#include "planner/planner.hpp"
#include "planner/proof_log.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::cli {

namespace {

struct SolveOptions {
  std::string domain;
  std::string problem;
  LimitOptions limits{.time_limit_s = 60.0, .memory_limit_mib = 2048.0};
  bool optimal = false;
  std::string heuristic;  // empty: the default of the mode
  std::string plan_file;
  bool json = false;
  bool no_dominance = false;     // --no-dominance: the search without dominance pruning (to measure it)
  std::string certificate_file;  // --certificate: the optimality certificate (planner/proof_log.hpp)
  // --certificate-text: version 1 (text lines) instead of version 2 (records)
  bool certificate_text = false;
};

struct CheckedPlan {
  std::vector<std::string> actions;
  double cost = 0.0;       // the validator's metric (plan length without a metric)
  std::string cost_exact;  // the exact rational, or the length
  double time_s = 0.0;     // since the start of the command
};

std::string format_cost(double c) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", c);
  return b;
}

std::string ipc_text(const CheckedPlan& p) {
  std::string text;
  for (const auto& a : p.actions) text += a + "\n";
  text += "; cost = " + format_cost(p.cost) + " (" + std::to_string(p.actions.size()) + " steps)\n";
  return text;
}

// Replays the plan on the lifted task; throws std::logic_error (-> exit 3) unless it is valid with the planner's cost.
CheckedPlan check(const model::Domain& domain, const model::Problem& problem, const model::GroundTask& ground,
                  const planner::Plan& plan) {
  CheckedPlan c;
  for (int a : plan.actions)  // the grounder's goal actions are no steps of the PDDL plan
    if (!ground.actions[a].auxiliary) c.actions.push_back(ground.actions[a].to_string());
  const verify::ValidationResult v = verify::validate(domain, problem, verify::plan_from_action_strings(c.actions),
                                                      {.keep_trace = false, .on_state = {}});
  if (!v.valid) throw std::logic_error("the planner produced an invalid plan (" + v.summary() + "); not output");
  if (v.metric) {
    c.cost = *v.metric_value();
    c.cost_exact = v.metric->exact_string();
    const double tol = 1e-6 * std::max(1.0, std::abs(c.cost));
    if (!(std::abs(c.cost - plan.cost) <= tol))
      throw std::logic_error("planner cost " + format_cost(plan.cost) + " differs from the validated metric " +
                             format_cost(c.cost));
  } else {
    c.cost = static_cast<double>(c.actions.size());
    c.cost_exact = std::to_string(c.actions.size());
  }
  return c;
}

// Ends the process with `code` once the report is out, without freeing the task: on millions of ground actions that
// takes seconds (the ground task, its compiled form, the heuristics' tables, what an interrupted phase had built),
// which --time-limit would count. Sanitizer builds return normally, so that LeakSanitizer still sees everything freed.
int end_without_teardown(int code) {
#if !defined(__SANITIZE_ADDRESS__)
  std::cout.flush();
  std::fflush(nullptr);
  std::_Exit(code);
#endif
  return code;
}

int run_solve(const SolveOptions& o) {
  const ResourceLimits limits(o.limits);
  auto since_start = [&] { return limits.elapsed_s(); };
  const model::Domain domain = model::read_domain_file(o.domain);
  const model::Problem problem = read_problem_noting(o.problem, domain);
  // Reading is not polled (a problem file of megabytes takes a few tenths of a second); a limit it used up is
  // reported here, before the grounding starts.
  const bool read_past_limit = limits.left_s() <= 0.0;
  // Fail on a bad heuristic name before the (possibly long) grounding.
  planner::PlannerOptions options;
  if (o.optimal) {
    options.algorithm = planner::Algorithm::AStar;
    options.heuristic = o.heuristic.empty() ? options.admissible_heuristic : o.heuristic;
  } else if (!o.heuristic.empty()) {
    options.heuristic = o.heuristic;
  }
  options.dominance_pruning = !o.no_dominance;
  if (!o.certificate_file.empty() && !o.optimal) throw model::InputError("--certificate needs --optimal");
  planner::ProofLog proof_log;
  if (!o.certificate_file.empty()) options.proof_log = &proof_log;
  const auto names = planner::heuristic_names();
  if (std::find(names.begin(), names.end(), options.heuristic) == names.end()) {
    std::string known;
    for (const auto& n : names) known += " " + n;
    throw model::InputError("unknown heuristic '" + options.heuristic + "' (known:" + known + ")");
  }
  // --time-limit and --memory-limit hold during grounding too (a schema with many parameters can take minutes and
  // gigabytes before GroundingOptions::max_ground_actions stops it): checked every 1024 candidate bindings and every
  // 4096 actions of the reachability analysis and the renumbering; and while the task is compiled (the same check,
  // CompileOptions::interrupt). The search's own limits then stop the heuristics' tables (planner::solve).
  Stop limit_hit = Stop::None;
  unsigned polls = 0;
  auto interrupt = [&] {
    if (limits.left_s() <= 0.0)
      limit_hit = Stop::Timeout;
    else if ((++polls & 15U) == 0 && resident_bytes() > limits.memory_limit_bytes())
      limit_hit = Stop::Memory;
    return limit_hit != Stop::None;
  };
  model::GroundingOptions grounding;
  grounding.interrupt = interrupt;
  // Stopped before the search: the same report as a search without a plan, with the stage that was stopped.
  auto stopped_early = [&](Stop stop, const char* stage) {
    const std::string status = to_string(stop);
    if (o.json) {
      nlohmann::json j{{"status", status}, {"cost", nullptr},           {"cost_exact", nullptr},
                       {"optimal", false}, {"plan", nullptr},           {"expanded", 0},
                       {"generated", 0},   {"ground_actions", nullptr}, {"stopped_in", stage}};
      j.update(limits.report(stop));
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "no plan: " << status << " (" << stage << " stopped by the "
                << (stop == Stop::Timeout ? "time" : "memory") << " limit)\n"
                << "time: " << format_cost(since_start()) << " s\n";
    }
    return end_without_teardown(kNo);
  };
  if (read_past_limit) return stopped_early(Stop::Timeout, "reading");
  std::optional<model::GroundTask> grounded;
  try {
    grounded.emplace(model::ground(domain, problem, grounding));
  } catch (const model::GroundingInterrupted&) {
    return stopped_early(limit_hit, "grounding");
  }
  if (limits.left_s() <= 0.0) return stopped_early(Stop::Timeout, "grounding");
  const model::GroundTask& ground = *grounded;
  // Comparisons within a relative 1e-9 compare as equal: a plan that holds only by rounding would be rejected by the
  // exact validator below (planner/compiled_task.hpp, CompileOptions).
  std::optional<planner::CompiledTask> compiled;
  try {
    compiled.emplace(ground, planner::CompileOptions{.comparison_tolerance = 1e-9, .interrupt = interrupt});
  } catch (const planner::Interrupted&) {
    return stopped_early(limit_hit, "compilation");
  }
  if (limits.left_s() <= 0.0) return stopped_early(Stop::Timeout, "compilation");
  const planner::CompiledTask& task = *compiled;
  options.limits.time_limit_s = std::max(1e-3, limits.left_s());
  // The whole process: the search stops while its next growth still fits beside what the process holds (the
  // reading, the grounding, the heuristics' tables), with what it found so far.
  options.limits.memory_limit_bytes = limits.memory_limit_bytes();
  options.limits.resident_bytes = resident_bytes;
  options.limits.process_memory_limit_bytes = limits.memory_limit_bytes();

  std::vector<CheckedPlan> improvements;
  options.on_plan = [&](const planner::Plan& p) {
    improvements.push_back(check(domain, problem, ground, p));
    improvements.back().time_s = since_start();
    if (!o.json) {
      const CheckedPlan& c = improvements.back();
      std::cout << "; plan " << improvements.size() << " found after " << format_cost(c.time_s) << " s, cost "
                << format_cost(c.cost) << "\n"
                << ipc_text(c) << std::flush;
    }
  };
  const planner::SearchResult r = planner::solve(task, options);
  const double time_s = since_start();

  std::optional<CheckedPlan> best;
  if (r.plan) {
    best = check(domain, problem, ground, *r.plan);
    if (!o.plan_file.empty()) write_text_output(o.plan_file, ipc_text(*best));
  }
  const std::string status(planner::to_string(r.status));
  // The certificate: of optimality when proven, of unsolvability when the search ended without a plan.
  nlohmann::json certificate = nullptr;
  if (!o.certificate_file.empty()) {
    const bool unsolvable = !best && r.status == planner::SearchStatus::Unsolvable;
    const bool has_goal_actions = std::any_of(ground.actions.begin(), ground.actions.end(),
                                              [](const model::GroundAction& a) { return a.auxiliary; });
    std::string why_not;
    if (!(best && r.optimal) && !unsolvable)
      why_not = "nothing proven (the search stopped: " + std::string(planner::to_string(r.stopped)) + ")";
    else if (has_goal_actions)
      why_not = "a disjunctive goal (the grounder's goal actions are no steps of the PDDL domain)";
    else if (!proof_log.complete)
      why_not = !task.ground().unsolvable.empty() ? "the grounder alone proved the task unsolvable (no search)"
                : !task.monotone_cost()           ? "step costs are not provably >= 0"
                                                  : "the certifying search stopped: " +
                                              (proof_log.stopped_by.empty() ? std::string(planner::to_string(r.stopped))
                                                                            : proof_log.stopped_by);
    // Not proven, but a logging search stopped by a limit: the claim "bound" of what it expanded (the checker
    // derives the bound its frontier establishes, docs/verification.md "Lower bounds of unfinished searches").
    const bool lower_bound_only = !why_not.empty() && !has_goal_actions && task.monotone_cost() &&
                                  !proof_log.complete && proof_log.stopped_bound_g.has_value();
    certificate = {{"file", o.certificate_file},
                   {"written", why_not.empty() || lower_bound_only},
                   {"claim", nullptr},
                   {"states", nullptr},
                   {"certifying_search", proof_log.certifying_search},
                   {"search_time_s", proof_log.search_time_s}};
    if (why_not.empty() || lower_bound_only) {
      const std::string claim = lower_bound_only ? "bound" : unsolvable ? "unsolvable" : "optimal";
      const std::string bound = lower_bound_only ? planner::stopped_bound_text(task, *proof_log.stopped_bound_g)
                                : best           ? best->cost_exact
                                                 : "";
      certificate["claim"] = claim;
      if (lower_bound_only) {
        certificate["bound"] = bound;
        certificate["reason"] = why_not + "; written: the claim 'bound' (a lower bound only)";
      }
      const auto format = o.certificate_text ? planner::CertificateFormat::Text : planner::CertificateFormat::Binary;
      if (o.certificate_file == "-") {
        planner::write_optimality_certificate(std::cout, task, proof_log, claim, bound, format);
      } else {
        std::ofstream file(o.certificate_file, std::ios::binary);
        if (!file) throw model::InputError(o.certificate_file + ": cannot open file for writing");
        planner::write_optimality_certificate(file, task, proof_log, claim, bound, format);
        if (!file.flush()) throw model::InputError(o.certificate_file + ": write error");
      }
      certificate["states"] = proof_log.entries.size();
    } else {
      certificate["reason"] = why_not;
    }
  }
  if (o.json) {
    nlohmann::json j{{"status", status},
                     {"cost", nullptr},
                     {"cost_exact", nullptr},
                     {"optimal", r.optimal},
                     {"lower_bound", r.optimal && best ? nlohmann::json(best->cost)
                                     : r.lower_bound   ? nlohmann::json(*r.lower_bound)
                                                       : nlohmann::json(nullptr)},
                     {"plan", nullptr},
                     {"expanded", r.expanded},
                     {"generated", r.generated},
                     {"dominance_pruned", r.dominance_pruned},
                     {"peak_search_mib", static_cast<double>(r.peak_bytes) / (1024.0 * 1024.0)},
                     {"peak_rss_mib", static_cast<double>(peak_resident_bytes()) / (1024.0 * 1024.0)},
                     {"states", r.states},
                     {"bytes_per_state",
                      r.states > 0 ? nlohmann::json(static_cast<double>(r.state_bytes) / static_cast<double>(r.states))
                                   : nlohmann::json(nullptr)},
                     {"stopped_by", std::string(planner::to_string(r.stopped))},
                     {"ground_actions", ground.actions.size()},
                     {"time_s", time_s}};
    nlohmann::json history = nlohmann::json::array();
    for (const auto& c : improvements) history.push_back({{"cost", c.cost}, {"time_s", c.time_s}});
    j["improvements"] = history;
    if (!certificate.is_null()) j["certificate"] = certificate;
    if (best) {
      j["cost"] = best->cost;
      j["cost_exact"] = best->cost_exact;
      j["plan"] = best->actions;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    if (best) {
      std::cout << "; best plan\n" << ipc_text(*best);
      std::cout << "cost: " << format_cost(best->cost) << (r.optimal ? " (proven optimal)" : " (not proven optimal)")
                << "\n";
      if (r.stopped != planner::SearchStatus::Solved)
        std::cout << "search stopped: " << planner::to_string(r.stopped) << "\n";
    } else {
      std::cout << "no plan: " << status << "\n";
    }
    if (!certificate.is_null()) {
      if (certificate["written"].get<bool>())
        std::cout << "certificate: " << o.certificate_file << " (" << proof_log.entries.size() << " states, "
                  << (proof_log.certifying_search ? "certifying blind search " : "logged by the blind A* ")
                  << format_cost(proof_log.search_time_s) << " s)\n";
      else
        std::cout << "certificate: not written: " << certificate["reason"].get<std::string>() << "\n";
    }
    std::cout << "expanded: " << r.expanded << ", generated: " << r.generated << "\n"
              << "time: " << format_cost(time_s) << " s\n";
  }
  return end_without_teardown(best ? kSuccess : kNo);
}

}  // namespace

void register_solve_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Plan for a PDDL domain and problem (anytime heuristic search; --optimal proves optimality)");
  cmd->add_option("domain", options->domain, "PDDL domain file")->required();
  cmd->add_option("problem", options->problem, "PDDL problem file")->required();
  add_limit_options(*cmd, options->limits, "Wall-clock limit in seconds, grounding included",
                    "Memory limit of the process in MiB: the search stops before its resident memory would pass it");
  cmd->add_flag("--optimal", options->optimal, "A* with an admissible heuristic only: the plan is proven optimal");
  std::string names;
  for (const auto& n : planner::heuristic_names()) names += (names.empty() ? "" : ", ") + n;
  const planner::PlannerOptions defaults;
  cmd->add_option("--heuristic", options->heuristic,
                  "Heuristic (" + names + "): guides the anytime search (default " + defaults.heuristic +
                      "), or A*'s with --optimal (default " + defaults.admissible_heuristic + ")");
  cmd->add_option("--plan", options->plan_file, "Write the best plan to this file (IPC format)");
  cmd->add_option("--certificate", options->certificate_file,
                  "With --optimal: write an optimality (or unsolvability) certificate to FILE, checked by `auvplan "
                  "verify DOMAIN PROBLEM --check-certificate FILE` (docs/verification.md)");
  cmd->add_flag("--certificate-text", options->certificate_text,
                "Write the certificate in the text format (version 1: one line per state) instead of version 2 "
                "(binary records)");
  cmd->add_flag("--no-dominance", options->no_dominance,
                "Search without numeric dominance pruning (docs/benchmarks.md measures what it saves)");
  cmd->add_flag(
      "--json", options->json,
      "Print one JSON object: status, cost, cost_exact, optimal, lower_bound, plan, expanded, generated, time_s, ...");
  cmd->callback([options, &selected] { selected = [options] { return run_solve(*options); }; });
}

}  // namespace auvplan::cli
