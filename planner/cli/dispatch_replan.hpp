#pragma once
// Re-planning while a dispatched plan flies (dispatch --replan; the thesis's Algorithm 3.1 closed over the vehicle):
// what the flown track has imaged, what of the survey area is left, and the plan for it from where the vehicle is.
// The imaged ground is measured with the planner's own model (planner/system/full_model.hpp): each straight-leg run
// of the track images a band r - u wide (eq. 4-1; r the range of both sides, u the 3-sigma at the leg's start, half
// of it off each side), shortened by u at both ends (eq. 4-2); the uncertainty grown from the mission's start value (or
// the last GPS fix: at the surface in a PopUp, or a position jump) at the mission's straight growth per metre on
// straight level legs and its turning growth elsewhere: the planner's linear model. Each fix's correction (a position
// jump) is spread back over the track flown since the previous fix in proportion to the time (a constant drift): what
// the legs imaged is where they were, not where the estimate put them.
#include <optional>
#include <string>
#include <vector>

#include "generator/imc/plan_messages.hpp"
#include "generator/mission.hpp"
#include "generator/uncovered_region.hpp"
#include "planner/cli/dispatch_session.hpp"
#include "planner/cli/planned_route.hpp"

namespace auvplan::cli {

// The swaths the track imaged, in the mission's local frame (which must have a geographic origin), and the 3-sigma
// uncertainty at the track's last sample.
struct ImagedGround {
  std::vector<generator::Polygon2> swaths;
  double uncertainty_now_m = 0.0;
};
ImagedGround imaged_ground(const generator::Mission& mission, const std::vector<TrackSample>& track,
                           const std::vector<PositionJump>& jumps);

// How far off its line a survey leg may be flown before what it images leaves a gap: the sonar's range per side less
// half the spacing to the nearest parallel leg of the route (the lane's slack); half the range without neighbours.
double default_replan_cross_track_m(const PlannedRoute& route, double range_per_side_m);

// Slivers narrower than this between swaths are not ground left to survey.
inline constexpr double kSliverWidthM = 1.0;

struct Replan {
  generator::UncoveredRegion left;             // what the track left of the area
  std::optional<generator::Mission> mission;   // the mission of what is left, from the vehicle's pose (none: nothing)
  std::optional<imc::PlanSpecification> plan;  // its vehicle plan, when planned and within the limits
  std::string outcome;                         // what happened, for the operator (why no plan, or the plan's size)
  double planning_time_s = 0.0;
  int legs = 0;
};

// Plans what the track has left of `mission`'s area, starting where the track ends with the uncertainty it has there;
// `plan_id` names the new plan. The plan is checked against `limits` as `plan` checks its own.
Replan replan_remaining(const generator::Mission& mission, const std::vector<TrackSample>& track,
                        const std::vector<PositionJump>& jumps, const imc::PlanLimits& limits,
                        const std::string& plan_id, double time_limit_s);

}  // namespace auvplan::cli
