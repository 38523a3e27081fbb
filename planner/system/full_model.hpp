#pragma once
// The full (non-linearised) uncertainty model of a mission plan, and the final problem it is checked against
// (docs/system.md, "The final layout").
//
// Given the visits of a plan, the legs are laid across the survey rectangle in the order of their provisional offsets
// and flown as the thesis compensates (figures 3-1, 3-2): a leg whose start has uncertainty u (3-sigma) is flown
// l + 2u long (a run-in and a run-out of u beyond the rectangle's edges, eq. 4-2) and credited with a band of width
// r - u across (eq. 4-1). Moves are planned between the actual poses (Dubins transits, GPS transits with helices,
// revisit crossings, communication vias) at the actual positions, and their uncertainty growth includes the growth
// over the previous leg's run-in and run-out (the domain's uncertainty_survey only counts l). The positions depend on
// the uncertainties and the uncertainties on the positions: both are iterated to a fixed point. Packing
// (Pack::Spread): every outer edge and every lane between neighbours keeps eq. 4-1's minimum (the bands touch), and
// the swath beyond the area is shared among them in proportion to the plan's 3-sigma need there beyond that minimum
// (an edge: the outer leg's largest u along the leg, u + growth x (l + 2u) at the end flown towards; a lane: the
// larger end sum of both legs' u); a plan prefix is packed without overlap from one side (Pack::Side).
//
// The final problem is a survey problem over this layout whose moves are exactly the plan's, with the times and
// growths computed above (rounded safely, generator/rounding.hpp); the plan is then checked on it by the exact
// validator, and the coverage by geometry (coverage_check.hpp).
#include <optional>
#include <string>
#include <vector>

#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/path.hpp"
#include "model/domain.hpp"
#include "model/problem.hpp"
#include "model/survey_problem.hpp"
#include "planner/system/mission_plan.hpp"
#include "verify/validator.hpp"

namespace auvplan::system {

// The revisit and communication areas of a mission (they do not depend on the legs).
struct MissionAreas {
  std::vector<generator::RevisitArea> revisit;
  std::vector<generator::CommCentre> comm;
  explicit MissionAreas(const generator::Mission& mission);
  const generator::RevisitArea* find_revisit(const std::string& name) const;
  const generator::CommCentre* find_comm(const std::string& name) const;
};

struct RealisedLeg {
  int leg = -1;                 // MissionPlan leg index
  std::string a, b;             // names in the final problem
  double across_m = 0.0;        // final offset of the leg's centre line across the rectangle
  double uncertainty_m = 0.0;   // 3-sigma at the leg's start, as the final problem counts it
  double band_m = 0.0;          // credited width r - u (0 when not surveyed)
  double run_m = 0.0;           // run-in and run-out beyond the rectangle's edges
  bool surveyed = false;
  int visit = -1;               // the visit that flies (or ends at) it
};

struct Realisation {
  enum class Pack { Spread, Side };
  generator::SurveyLayout layout;      // final legs and waypoints; moves are exactly the plan's
  std::vector<RealisedLeg> legs;       // in across order
  std::vector<generator::Move> moves;  // per visit, as flown
  model::SurveyProblemData data;
  model::SurveyDomainOptions options;
  model::Domain domain;
  model::Problem problem;
  std::vector<verify::PlanStep> steps;  // the plan in the final problem's names
  generator::Path path;
  double area_width_m = 0.0;
  double credited_width_m = 0.0;  // sum of the bands
  int fixed_point_iterations = 0;
  bool converged = false;  // change below 1e-7 m, or a cycle of one rounding unit (10^-decimals m)
  // After the last visit: the pose (end of the last run-out), the uncertainty, the data held.
  generator::Pose2 end_pose;
  double end_uncertainty_m = 0.0;
  double end_data_bytes = 0.0;
  // Only when validated (its trace holds the initial and the final state only).
  std::optional<verify::ValidationResult> validation;
  // The validator's total_time after each step, from 0 (the initial state) to steps.size() (when valid).
  std::vector<double> step_end_times_s;
};

struct RealiseOptions {
  Realisation::Pack pack = Realisation::Pack::Spread;
  bool from_first_side = true;  // Pack::Side: pack from across = 0 (else from the far side)
  bool validate = true;         // build the final problem and run the validator
};

Realisation realise(const generator::Mission& mission, const generator::SurveyLayout& base, const MissionAreas& areas,
                    const MissionPlan& plan, const RealiseOptions& options = {});

// The full model over a decomposed area's cells (issue 16): the plan's legs are those of `base` (plan.layout_leg),
// each flown with a run-in and a run-out of u (its start's 3-sigma) capped by SurveyLayout::extension_limit_m, the
// moves flown between the actual poses with the growth over the previous leg's runs added, as in realise(). Within
// each cell the surveyed legs are re-packed across so that neighbouring bands r - u (u at the leg's end) touch and
// the width the bands credit beyond the cell is shared equally by its edges and lanes (to a fixed point); a leg keeps
// its along-track span (its waypoints move across only), so the coverage and the no-go zones are left to the
// geometric checks (coverage_check.hpp), which the planning system runs on the result.
Realisation realise_cells(const generator::Mission& mission, const generator::SurveyLayout& base,
                          const MissionAreas& areas, const MissionPlan& plan);

// Operation time of a validated realisation (the validator's exact metric), or nullopt if it is not valid.
std::optional<double> operation_time_s(const Realisation& r);

}  // namespace auvplan::system
