#pragma once
// The planning system (section 3-2, Algorithm 3.1; section 5-3; docs/system.md): Problem Generator, Task Planner and
// the iteration that re-lays the waypoints after each new uncertainty-reducing action, then the final layout with
// the full uncertainty model, checked by the exact validator and by geometry.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "planner/system/full_model.hpp"
#include "planner/system/mission_plan.hpp"
#include "planner/system/task_planning.hpp"

namespace auvplan::system {

struct SystemOptions {
  double time_limit_s = 4.0;  // planning budget over all Task Planner calls
  bool iterate = true;        // Algorithm 3.1's loop (false: one pass, the initial plan realised)
  int max_iterations = 8;
  // Task Planner calls of one iteration (its variants) that run at once; 0: one per hardware thread. The plan and
  // the certificate are the same for every count unless the time limit cuts the iteration short.
  std::size_t workers = 0;
  std::size_t search_memory_bytes = std::size_t{2} << 30;  // per Task Planner call: its closed and open lists
  // When set, the process's resident memory (as this reports it) is bounded too: no Task Planner search starts, and
  // one stops, before it would pass process_memory_limit_bytes (the generation, the grounding, the heuristics and
  // the realisations all count; TaskPlanResult::memory_limited says so).
  std::function<std::size_t()> resident_bytes;
  std::size_t process_memory_limit_bytes = std::numeric_limits<std::size_t>::max();
  // Each Task Planner call proven optimal (or unsolvable) writes its optimality certificate and has it checked by the
  // independent checker (TaskPlanResult::certificate; certificate.json's optimality_certificate per call).
  bool check_optimality_certificates = false;
  // Stage messages ("generating the problem", "planning sub-problem 2 (fix one transit later)", ...).
  std::function<void(const std::string&)> progress;
};

// One Task Planner call of the run, for the certificate and the report.
struct SubPlan {
  std::string label;  // "initial", "iteration 1: fix as planned", ...
  std::string problem_name;
  model::Problem problem;  // what was planned
  model::SurveyDomainOptions options;
  TaskPlanResult result;
  std::optional<double> total_operation_time_s;  // of the whole candidate plan it produced, in the full model
  bool chosen = false;
};

struct SystemResult {
  enum class Status { Planned, Infeasible };
  Status status = Status::Infeasible;
  std::string explanation;              // Infeasible: why, in words for the user
  generator::GeneratedProblem initial;  // the initial problem (section 5-1)
  MissionPlan plan;
  std::optional<Realisation> final;  // the final layout, problem, plan, path, validation
  std::vector<SubPlan> sub_plans;
  int iterations = 0;
  double planning_time_s = 0.0;    // wall time of the whole run
  bool stopped_by_time = false;    // the time limit cut Algorithm 3.1's iteration (or a single pass's search) short
  bool stopped_by_memory = false;  // a Task Planner search stopped at its memory limit
};

// Throws model::InputError for a mission the generator rejects as malformed.
SystemResult plan_mission(const generator::Mission& mission, const SystemOptions& options = {});

}  // namespace auvplan::system
