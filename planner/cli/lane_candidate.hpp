#pragma once
// The lane model's plan (planner/system/lane_planning.hpp) as a candidate of a mission's coverage requirement, and
// what `plan` writes when it is selected: its domain, problem and plan as PDDL, validated again here by the exact
// validator, so that VAL or `auvplan validate` can check what is flown without trusting this program.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "generator/mission.hpp"
#include "planner/cli/coverage_selection.hpp"
#include "planner/system/lane_planning.hpp"

namespace auvplan::cli {

// What vouches for a lane plan besides the simulation.
extern const char* const kLanePlanBasis;

// The lane model's plan within `time_limit_s`, added to `certified` as "lane_plan". A mission the lane model does
// not cover (cells, no-go zones), no layout with a plan, or a problem whose overlaps do not hold against its layout
// is added to `not_applicable` with the reason instead, and nothing is returned.
std::optional<system::LanePlan> add_lane_candidate(const generator::Mission& mission, double time_limit_s,
                                                   std::vector<CertifiedPath>& certified,
                                                   std::vector<CandidateNotApplicable>& not_applicable);

// The plan as `simulate` and certificate.json report it: the layouts tried, each with its status, cost, optimality
// and certificate result; the legs, the fixes, the plan's steps.
nlohmann::json lane_plan_json(const system::LanePlan& plan);

// The geometry check as JSON: holds, overlaps_checked, least_margin_m, first_violation, method.
nlohmann::json lane_geometry_json(const system::LaneGeometryCheck& check);
nlohmann::json lane_error_json(const system::LaneErrorCheck& check);
// One line for the summary: the verdict, the places violated and checked, the least margin and where.
std::string lane_error_text(const system::LaneErrorCheck& check);

// The lane plan as PDDL, the domain generated from the DSL with the plan's options, and the exact validator's
// verdict on the three.
struct LanePlanFiles {
  std::string domain;
  std::string problem;
  std::string plan;
  bool valid = false;
  std::string validation;  // "valid, metric = 3957.88" or the failure
};
LanePlanFiles lane_plan_files(const system::LanePlan& plan);

}  // namespace auvplan::cli
