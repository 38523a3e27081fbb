#pragma once
// The planning system's own view of a plan, independent of any one PDDL problem's waypoint names: a sequence of
// visits, each a transit-type move (transit, GPS fix, revisit, communication) to one end of a leg, followed by the
// survey of that leg (the domain alternates the two). Legs carry a provisional offset across the survey rectangle
// that orders them; their final positions are computed by the full model (full_model.hpp).
#include <string>
#include <vector>

#include "generator/layout.hpp"
#include "verify/plan_file.hpp"

namespace auvplan::system {

enum class MoveKind { Transit, Gps, Revisit, Comm };
std::string to_string(MoveKind kind);  // the domain's action name: "transit", "transit_gps", ...

struct Visit {
  MoveKind move = MoveKind::Transit;
  std::string via;       // revisit / communication area
  int leg = -1;          // index into MissionPlan::leg_across
  bool forward = true;   // entered at the leg's along = 0 end (waypoint a) and flown to along = length
  bool surveyed = true;  // false only for a last move whose leg is not surveyed (a final data hand-over)
  friend bool operator==(const Visit&, const Visit&) = default;
};

struct MissionPlan {
  std::vector<double> leg_across;  // provisional offset across the rectangle of every leg the visits use [m]
  std::vector<int> layout_leg;     // per leg: its index in the layout it was read from (to_mission_plan), or -1
  std::vector<Visit> visits;
  friend bool operator==(const MissionPlan&, const MissionPlan&) = default;
};

bool reduces_uncertainty(MoveKind kind);  // GPS fixes and revisits

// A PDDL plan over `layout` as visits; the legs it uses are numbered in order of first use and keep the layout's
// across offsets. Throws model::InputError if the plan does not alternate moves and surveys as the domain requires.
MissionPlan to_mission_plan(const std::vector<verify::PlanStep>& steps, const generator::SurveyLayout& layout);

// Appends `tail` to `head`, renumbering tail's legs after head's.
MissionPlan concatenate(const MissionPlan& head, const MissionPlan& tail);

// A plan that surveys every leg of the layout once, each entered by one of the layout's transits (Move, as the
// problem's is_transit) from the end of the one before (the first from "start"): a depth-first search over the next
// leg under several orderings, tried in turn up to `node_limit` nodes each: the layout's order, the lawnmower's end
// first (the no-fix lawnmower when its moves are all in the layout); fewest onward moves first (Warnsdorff's rule for
// Hamiltonian paths), then the layout's order; fewest onward moves, then the shortest move; the shortest move. A
// branch is given up where a leg not yet surveyed could no longer be entered (no transit into either of its ends
// from the current end or from an end of another leg not yet surveyed). Empty when no ordering finds one. Only the
// moves are checked here, not the problem's numbers (the uncertainty guards, the width): plan_task replays the
// steps and drops them if they fail.
std::vector<verify::PlanStep> every_leg_steps(const generator::SurveyLayout& layout, std::size_t node_limit = 50000);

// Counts over the plan.
struct PlanCounts {
  int legs = 0, transits = 0, gps_fixes = 0, revisits = 0, comms = 0;
};
PlanCounts count(const MissionPlan& plan);

}  // namespace auvplan::system
