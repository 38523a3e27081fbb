#pragma once
// The Task Planner of the planning system (section 3-2): grounds one survey problem, runs the anytime planner within a
// time budget, and returns the best plan as IPC steps with the planner's optimality claim.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/plan_file.hpp"

namespace auvplan::system {

struct TaskPlanResult {
  enum class Status { Solved, Unsolvable, Timeout, Invalid };  // Invalid: the search's plan failed the exact validator
  Status status = Status::Unsolvable;
  std::vector<verify::PlanStep> steps;  // the best plan found (Solved)
  double cost = 0.0;                    // its metric value as the planner computed it (double arithmetic)
  bool optimal = false;                 // the planner exhausted the space under the plan's cost
  // A lower bound on the metric of every plan: the cost itself when optimal, else the larger of the admissible h-max
  // at the initial state (planner/heuristic.hpp), the bound the proving A* reached before it stopped (its least
  // open g + h) and checked_bound; nullopt when the costs are not monotone (then none bounds anything).
  std::optional<double> lower_bound;
  std::optional<double> hmax_bound;    // the h-max part alone
  std::optional<double> search_bound;  // the proving search's part alone (planner::SearchResult::lower_bound)
  std::string reason;                  // Unsolvable / Timeout: why
  double time_s = 0.0;                 // grounding and search
  std::uint64_t expanded = 0;
  std::size_t ground_actions = 0;
  // The caller's fallback plan (plan_task's `fallback`): whether it reached the goal in the ground task, and whether
  // the search started from it (it found no first plan of its own in its share of the time).
  bool fallback_valid = false;
  bool fallback_used = false;
  bool memory_limited = false;  // the search stopped at its memory limit (with or without a plan)
  bool time_limited = false;    // the search stopped at its time limit (with or without a plan)
  // With check_certificate: the optimality (or unsolvability) certificate of the claim, checked by the independent
  // checker (verify/optimality_certificate_check.hpp) in memory. result: "certified", "rejected", "unsupported" or
  // "not written"; detail: the checker's summary or why none was written.
  // claim: "optimal", "unsolvable" or "bound" (the bounding search stopped by the limit: a lower bound only, whose
  // metric value is `bound`).
  struct CertificateCheck {
    std::string result;
    std::string claim;
    std::string bound;
    // claim "bound", certified: the bound the checker derived (>= bound: the frontier's g + cost + its goal bound h,
    // verify/certificate_goal_bound.hpp), exact and as a double.
    std::string derived_bound;
    std::optional<double> checked_bound;
    std::string detail;
    std::size_t states = 0;
    double check_s = 0.0;
  };
  std::optional<CertificateCheck> certificate;
  // The lower bound on every plan's metric that the independent checker certified: the cost when the optimality
  // certificate was certified, the bound of a certified "bound" certificate when the search did not finish; nullopt
  // when no certificate was certified (the gap then rests on lower_bound, unchecked).
  std::optional<double> checked_bound;
};

std::string to_string(TaskPlanResult::Status status);

// The memory one Task Planner call may use: its search's closed and open lists, and, when `resident` is set, the
// whole process's resident memory as `resident` reports it (planner::SearchLimits): no search starts, and a search
// stops, before the process would pass process_limit_bytes.
struct MemoryBudget {
  std::size_t search_bytes = std::size_t{2} << 30;
  std::size_t process_limit_bytes = std::numeric_limits<std::size_t>::max();
  std::function<std::size_t()> resident;
};

// Throws model::InputError when the problem cannot be grounded.
// With check_certificate, a proven claim (optimal, or unsolvable by search) is certified (TaskPlanResult::certificate):
// a certifying search, then the checker, both within the call's time (the certifying search shares its budget).
// Where the anytime planner does not prove its plan, a bounding search (blind A*, kBoundSearchShare of the time)
// logs its expanded states and the checker certifies the lower bound their frontier establishes (claim "bound").
// `fallback`: a plan of the problem known before the search (over cells: every_leg_steps, mission_plan.hpp), as IPC
// steps; if it reaches the goal, it is the plan where the anytime search's first-plan search finds none in the time
// (planner::PlannerOptions::fallback_after_share is 1 here: a search that finds its own keeps its time and plan).
// Steps that name no ground action, or that do not reach the goal, leave the search as without one.
inline constexpr double kBoundSearchShare = 0.3;
TaskPlanResult plan_task(const model::Domain& domain, const model::Problem& problem, double time_limit_s,
                         const MemoryBudget& memory = {}, bool check_certificate = false,
                         const std::vector<verify::PlanStep>& fallback = {});

}  // namespace auvplan::system
