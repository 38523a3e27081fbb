#pragma once
// The Path Planner (section 5-2): from an ordered plan of ground actions ("(survey wp0 wp1)", "(transit wp1 wp3)",
// "(transit_gps a b)", "(transit_revisit a b r0)", "(transit_comm a b c0)") and the generator's layout, the path the
// vehicle flies. Survey legs and revisit crossings are straight with a fixed heading; transits are Dubins paths that
// arrive with the heading of the next leg; GPS fixes are lifted Dubins paths or helices (gps_path.hpp); at a
// communication area the vehicle circles at the centre for total_data / bit_rate seconds.
//
// Two steps of section 5-3 are applied, both optional:
//  - along-track compensation: each leg is extended by u before its first and after its last waypoint, u the
//    uncertainty predicted at the leg's start, so the flown leg is l + 2u as the survey action's duration assumes;
//  - re-spacing: the legs the plan surveys are spread over the area width again, each getting a strip proportional
//    to the width the domain credits it (swath - u), so a plan that skips legs (thanks to fixes) leaves no gap.
// The predicted uncertainty follows the domain's effects with the layout's (unrounded) values.
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "generator/path.hpp"
#include "generator/problem_generator.hpp"

namespace auvplan::generator {

struct PlanStep {
  std::string schema;
  std::vector<std::string> arguments;
};

// "(survey wp0 wp1)" -> {survey, {wp0, wp1}}; also accepts IPC plan lines "0: (survey wp0 wp1) [1]" and ignores
// case. Throws InputError on anything else.
PlanStep parse_plan_step(const std::string& text);
std::vector<PlanStep> parse_plan_text(const std::string& text);  // one step per non-empty, non-';' line

struct PathPlannerOptions {
  bool along_track_compensation = true;
  bool respace_legs = true;
};

struct PlannedPath {
  Path path;
  SurveyLayout layout;                      // with re-spaced legs (if any)
  std::vector<double> uncertainty_before;   // predicted uncertainty before each step
  double predicted_width_m = 0.0;           // sum of (swath - u) over the surveyed legs
};

// Throws InputError when the plan names unknown objects, is not continuous, or uses a move the layout lacks.
PlannedPath plan_path(const std::vector<PlanStep>& plan, const GeneratedProblem& generated, const Mission& mission,
                      const PathPlannerOptions& options = {});

}  // namespace auvplan::generator
