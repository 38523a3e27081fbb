#include "planner/system/task_planning.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "model/grounding.hpp"
#include "planner/compiled_task.hpp"
#include "planner/heuristic.hpp"
#include "planner/planner.hpp"
#include "planner/proof_log.hpp"
#include "verify/optimality_certificate_check.hpp"
#include "verify/optimality_certificate_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::system {

std::string to_string(TaskPlanResult::Status status) {
  switch (status) {
    case TaskPlanResult::Status::Solved:
      return "solved";
    case TaskPlanResult::Status::Unsolvable:
      return "unsolvable";
    case TaskPlanResult::Status::Timeout:
      return "timeout";
    case TaskPlanResult::Status::Invalid:
      return "invalid";
  }
  return "?";
}

namespace {

// With a fallback plan, the first-plan search's share of the schedule: all of it, so that a search that finds its own
// first plan keeps exactly the time and the plan it had without a fallback, and the fallback is the plan only where
// the limit stopped that search without one. Tried: 0.5 and 0.9 (the rest for improving the fallback) cut off random
// area 001's greedy search under load (its first plan after about 1.7-3.3 s of the 3.6 s) and its plan was the
// fallback improved, 6338.5 s instead of 5998.0 s; on the areas that need the fallback (012, 013) the improvement
// phases had not improved it in the time they had.
constexpr double kFallbackAfterShare = 1.0;

// The certificate of a claim, written by the planner (format version 2, in memory) and checked by verify's
// independent checker. claim: "optimal" (bound: the validator's exact metric), "unsolvable" or "bound" (bound: the
// log's stopped_bound_text).
TaskPlanResult::CertificateCheck check_claim(const model::Domain& domain, const model::Problem& problem,
                                             const planner::CompiledTask& task, const planner::ProofLog& log,
                                             const std::string& claim, const std::string& bound) {
  TaskPlanResult::CertificateCheck c;
  c.claim = claim;
  c.bound = bound;
  if (!log.complete && claim != "bound") {
    c.result = "not written";
    c.detail = log.stopped_by.empty() ? "no certifying search ran" : "the certifying search stopped: " + log.stopped_by;
    return c;
  }
  std::stringstream data;
  planner::write_optimality_certificate(data, task, log, claim, bound, planner::CertificateFormat::Binary);
  const verify::CertificateVerdict v = verify::check_optimality_certificate(
      domain, problem, verify::read_optimality_certificate(data, "<certificate of " + problem.name + ">"));
  c.result = v.kind == verify::CertificateVerdict::Kind::Certified  ? "certified"
             : v.kind == verify::CertificateVerdict::Kind::Rejected ? "rejected"
                                                                    : "unsupported";
  c.detail = v.summary();
  if (v.kind == verify::CertificateVerdict::Kind::Certified && claim == "bound") {
    c.checked_bound = v.derived_bound_value;
    c.derived_bound = v.derived_bound;
  }
  c.states = log.entries.size();
  c.check_s = v.time_s;
  return c;
}

// Where the search stopped unproven: the bounding search's log, if it ran, checked as a lower bound.
void check_stopped_bound(const model::Domain& domain, const model::Problem& problem, const planner::CompiledTask& task,
                         const planner::ProofLog& log, TaskPlanResult& result) {
  if (log.complete || !log.stopped_bound_g) {
    TaskPlanResult::CertificateCheck c;
    c.claim = "bound";
    c.result = "not written";
    c.detail = log.stopped_by.empty() ? "no bounding search ran" : "the bounding search stopped: " + log.stopped_by;
    result.certificate = c;
    return;
  }
  result.certificate =
      check_claim(domain, problem, task, log, "bound", planner::stopped_bound_text(task, *log.stopped_bound_g));
  if (result.certificate->result == "certified" && result.certificate->checked_bound) {
    result.checked_bound = result.certificate->checked_bound;  // a certified bound: the best one when larger
    if (task.monotone_cost() && (!result.lower_bound || *result.checked_bound > *result.lower_bound))
      result.lower_bound = result.checked_bound;
  }
}

}  // namespace

TaskPlanResult plan_task(const model::Domain& domain, const model::Problem& problem, double time_limit_s,
                         const MemoryBudget& memory, bool check_certificate,
                         const std::vector<verify::PlanStep>& fallback) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  TaskPlanResult result;
  const model::GroundTask ground = model::ground(domain, problem);
  result.ground_actions = ground.actions.size();
  if (!ground.unsolvable.empty()) {
    result.reason = "grounding proved the goal unreachable: " + ground.unsolvable;
    result.time_s = elapsed();
    return result;
  }
  // As in `auvplan solve`: comparisons within a relative 1e-9 compare as equal, so that sums of decimals that differ
  // from the exact ones only by rounding decide as the exact validator does (310.79999999999995 < 310.8 is false).
  const planner::CompiledTask task(ground, planner::CompileOptions{.comparison_tolerance = 1e-9});
  if (task.monotone_cost() && (!task.cost_model().has_metric || task.cost_model().minimize)) {
    // h-max is admissible for monotone costs: h(s0) <= the cost of every plan, so metric_value(h(s0)) bounds it.
    const auto hmax = planner::make_heuristic("hmax", task);
    const double h = hmax->evaluate(planner::StateView{task.initial_bits().data(), task.initial_values().data()});
    if (std::isfinite(h)) {
      result.hmax_bound = task.metric_value(h);
      result.lower_bound = result.hmax_bound;
    }
  }
  if (memory.resident && memory.resident() >= memory.process_limit_bytes) {
    // The grounding already holds all the memory there is: no search (it would check only after 256 expansions).
    result.memory_limited = true;
    result.status = TaskPlanResult::Status::Timeout;
    result.reason = "the memory limit was reached before the search started";
    result.time_s = elapsed();
    return result;
  }
  planner::PlannerOptions options;
  options.limits.time_limit_s = std::max(0.05, time_limit_s - elapsed());
  options.limits.memory_limit_bytes = memory.search_bytes;
  options.limits.resident_bytes = memory.resident;
  options.limits.process_memory_limit_bytes = memory.process_limit_bytes;
  if (!fallback.empty()) {
    // The steps as ground actions, by their IPC form; the planner replays them (an unknown step: no fallback).
    std::unordered_map<std::string, int> id_of;
    for (std::size_t i = 0; i < ground.actions.size(); ++i) {
      if (!ground.actions[i].auxiliary) id_of.emplace(ground.actions[i].to_string(), static_cast<int>(i));
    }
    for (const verify::PlanStep& step : fallback) {
      const auto it = id_of.find(step.to_string());
      if (it == id_of.end()) {
        options.fallback_plan.clear();
        break;
      }
      options.fallback_plan.push_back(it->second);
    }
    options.fallback_after_share = kFallbackAfterShare;  // solve() replays the fallback and ignores it if invalid
  }
  planner::ProofLog proof_log;
  if (check_certificate) {
    options.proof_log = &proof_log;
    options.bound_search_share = kBoundSearchShare;
  }
  const planner::SearchResult r = planner::solve(task, options);
  result.expanded = r.expanded;
  result.fallback_valid = r.fallback_valid;
  result.fallback_used = r.fallback_used;
  result.memory_limited = r.status == planner::SearchStatus::Memory || r.stopped == planner::SearchStatus::Memory;
  result.time_limited = r.status == planner::SearchStatus::Timeout || r.stopped == planner::SearchStatus::Timeout;
  result.time_s = elapsed();
  if (r.plan) {
    result.status = TaskPlanResult::Status::Solved;
    result.cost = r.plan->cost;
    result.optimal = r.optimal;
    if (r.lower_bound && task.monotone_cost()) {
      result.search_bound = r.lower_bound;
      if (!result.lower_bound || *r.lower_bound > *result.lower_bound) result.lower_bound = r.lower_bound;
    }
    if (r.optimal) result.lower_bound = result.cost;
    for (int id : r.plan->actions) {
      const model::GroundAction& a = ground.actions[static_cast<std::size_t>(id)];
      if (a.auxiliary) continue;  // the grounder's goal actions (disjunctive goals) are no steps of the PDDL plan
      verify::PlanStep step;
      step.action = a.schema;
      step.arguments = a.arguments;
      step.line = static_cast<int>(result.steps.size()) + 1;
      result.steps.push_back(std::move(step));
    }
    // The search compares in doubles, sides within its tolerance as equal: sides closer than that which really
    // differ (310.8 <= 310.7999999999) can decide otherwise than exact arithmetic, and a plan the domain forbids would
    // come back as solved (without the tolerance, 279.72 + 31.08 < 310.8 did: tests/bench/random_missions.py). The
    // exact validator decides; such a plan is no plan, said as such.
    verify::ValidationOptions vo;
    vo.keep_trace = false;
    const verify::ValidationResult check = verify::validate(domain, problem, result.steps, vo);
    if (!check.valid) {
      result.status = TaskPlanResult::Status::Invalid;
      result.optimal = false;
      result.lower_bound = result.hmax_bound;  // the search's bound came from the same floating-point comparisons
      result.search_bound.reset();
      result.reason = "the Task Planner's plan (its search compares in floating point) fails the exact validator: " +
                      check.summary();
      result.steps.clear();
    }
    if (check_certificate && result.optimal && !proof_log.complete && proof_log.stopped_bound_g) {
      // Proven by the bounding search under pruning by g + h: checked as the claim "bound" (the checker's own h).
      check_stopped_bound(domain, problem, task, proof_log, result);
    } else if (check_certificate && result.optimal) {
      const std::string optimum = check.metric ? check.metric->exact_string() : std::to_string(result.steps.size());
      result.certificate = check_claim(domain, problem, task, proof_log, "optimal", optimum);
      if (result.certificate->result == "certified") result.checked_bound = result.cost;
    } else if (check_certificate && result.status == TaskPlanResult::Status::Solved) {
      check_stopped_bound(domain, problem, task, proof_log, result);
    }
    return result;
  }
  if (r.status == planner::SearchStatus::Unsolvable) {
    result.reason = "the search space was exhausted without reaching the goal";
    if (check_certificate) result.certificate = check_claim(domain, problem, task, proof_log, "unsolvable", "");
  } else {
    result.status = TaskPlanResult::Status::Timeout;
    result.reason = "no plan within the budget (" + std::string(planner::to_string(r.status)) + " after " +
                    std::to_string(r.expanded) + " expansions)";
    if (check_certificate) check_stopped_bound(domain, problem, task, proof_log, result);
  }
  return result;
}

}  // namespace auvplan::system
