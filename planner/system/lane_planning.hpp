#pragma once
// Planning with the lane model (model/survey_lanes.hpp, generator/lane_problem.hpp; issue 15): the Task Planner on
// the lane problem of every layout tried, the cheapest validated plan kept and flown by the Path Planner. The
// layouts: the legs along the mission's edge and, when the mission does not fix it, along the other one; for each,
// the least leg count that has a plan (found by doubling and bisection: more legs leave more spare swath in every
// gap) and the next three, both splits; with mid-leg fixes, also from the least count that has a plan without them.
// Each plan is validated by the exact validator against its own problem (plan_task returns nothing else) and its
// optimality claim is checked by the independent certificate checker where the search proved one; the chosen
// problem's overlaps are measured against its layout (lane_geometry_check.hpp).
#include <string>
#include <vector>

#include "generator/lane_problem.hpp"
#include "generator/mission.hpp"
#include "generator/path_planner.hpp"
#include "planner/system/lane_error_check.hpp"
#include "planner/system/lane_geometry_check.hpp"
#include "planner/system/task_planning.hpp"

namespace auvplan::system {

struct LaneLayoutTried {
  generator::LaneLayoutOptions layout;
  int legs = 0;
  generator::GeneratorParameters::LegsAlong legs_along = generator::GeneratorParameters::LegsAlong::LongestEdge;
  TaskPlanResult::Status status = TaskPlanResult::Status::Unsolvable;
  double cost = 0.0;
  bool optimal = false;
  std::string certificate;  // the checker's result for the optimality claim ("" when none was made)
  double time_s = 0.0;
};

struct LanePlan {
  bool solved = false;
  std::vector<LaneLayoutTried> tried;  // in the order tried
  std::size_t chosen = 0;              // index into tried (solved)
  generator::GeneratedProblem problem;
  std::vector<generator::PlanStep> steps;
  generator::PlannedPath path;
  double cost = 0.0;
  std::size_t fixes_mid_leg = 0, fixes_in_turns = 0, revisits = 0;
  // The chosen problem's overlaps measured from its layout's waypoints (lane_geometry_check.hpp).
  LaneGeometryCheck geometry;
  // The flown path's lanes under the vehicle's error-state model (lane_error_check.hpp): a second opinion on the
  // linear growth numbers the plan is certified under.
  LaneErrorCheck error_model;
};

// `time_limit_s` is shared by the Task Planner calls (each gets an equal part of it, or more: an equal part of what
// is left when the calls before it left time unused), at most `max_layouts` layouts per
// leg direction after the searches for the least count. Throws
// model::InputError for a mission the lane model does not cover (generate_lane_problem).
// `mid_leg_fixes` false: the same layouts without survey_fix_mid (the comparison of issue 15's targets).
LanePlan plan_lanes(const generator::Mission& mission, double time_limit_s, int max_layouts = 8,
                    bool mid_leg_fixes = true);

}  // namespace auvplan::system
