#pragma once
// auvplan's checks of an IMC plan before a vehicle gets it (issue 20, item 3). DUNE rejects some bad plans at start
// (no maneuvers, a bad start maneuver, duplicate maneuver ids, a maneuver other than the first without an incoming
// transition, unsupported maneuvers, a maneuver deeper than its limit) and accepts others it then flies wrongly or
// not at all (lat/lon in degrees, point depths beyond the limit, z_units NONE, an empty point list, a plan far from
// the vehicle): ../shared/dune/README.md. Each such fault is a PlanIssue here, found before sending.
#include <optional>
#include <string>
#include <vector>

#include "generator/imc/plan_messages.hpp"

namespace auvplan::imc {

struct PlanLimits {
  double max_depth_m = 0.0;  // the deepest a maneuver or path point may go (z units DEPTH)
  struct Home {
    double lat_rad = 0.0, lon_rad = 0.0;
    double max_distance_m = 0.0;  // how far from home a maneuver may be
  };
  std::optional<Home> home;  // none: distances are not checked
};

struct PlanIssue {
  std::string where;  // "maneuver 3 (FollowPath) point 12", "plan"
  std::string what;
  bool operator==(const PlanIssue&) const = default;
};

// Every issue of the plan; empty when it passes.
std::vector<PlanIssue> check_plan(const PlanSpecification& plan, const PlanLimits& limits);

}  // namespace auvplan::imc
