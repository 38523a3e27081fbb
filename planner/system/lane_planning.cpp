#include "planner/system/lane_planning.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "model/survey_domain.hpp"

namespace auvplan::system {

namespace {

using Split = generator::LaneLayoutOptions::Split;
using Along = generator::GeneratorParameters::LegsAlong;

// The least number of legs whose spare swath can hold, in every gap, what a lane absorbs with a GPS fix in every
// turn (survey_lanes.hpp: the two legs' errors across the fix, 2 u_f + g L), and the least that leaves swath to
// spare; the lane model needs no more than a few beyond the first (its sums are exact for that plan).
std::pair<int, int> leg_counts(const generator::GeneratedProblem& base, const generator::Mission& m) {
  const double swath = 2.0 * m.sonar_range_per_side_m, width = base.layout.area_width_m;
  const int least = static_cast<int>(base.data.legs.size());
  double reset = m.gps.fix_uncertainty_m;
  for (const auto& t : base.data.gps_transits) reset = std::max(reset, t.uncertainty_m.value());
  const double need = 2.0 * reset + base.layout.uncertainty_survey_m;
  if (need >= swath) return {least, least + 3};  // only mid-leg fixes (half a leg's growth) can close a lane
  const int enough = static_cast<int>(std::ceil((width + need) / (swath - need) - 1e-9));
  return {std::max(least, enough - 2), std::max(least, enough + 1)};
}

}  // namespace

LanePlan plan_lanes(const generator::Mission& mission, double time_limit_s, int max_layouts) {
  LanePlan out;
  struct Candidate {
    generator::Mission mission;
    generator::LaneLayoutOptions layout;
  };
  std::vector<Candidate> candidates;
  std::vector<generator::Mission> orientations{mission};
  if (!mission.parameters.legs_along_given) {
    generator::Mission other = mission;
    other.parameters.legs_along =
        mission.parameters.legs_along == Along::LongestEdge ? Along::ShortestEdge : Along::LongestEdge;
    orientations.push_back(other);
  }
  for (const generator::Mission& m : orientations) {
    const auto [first, last] = leg_counts(generator::generate_lane_problem(m), m);
    const int least = static_cast<int>(generator::generate_lane_problem(m).data.legs.size());
    for (int legs = first; legs <= last; ++legs) {
      for (const Split split : {Split::Parallel, Split::Joined}) candidates.push_back({m, {split, legs - least}});
    }
  }
  if (static_cast<int>(candidates.size()) > max_layouts) candidates.resize(static_cast<std::size_t>(max_layouts));
  const double each_s = time_limit_s / static_cast<double>(candidates.size());
  std::vector<verify::PlanStep> best_steps;
  const generator::Mission* best_mission = nullptr;
  for (const Candidate& c : candidates) {
    generator::GeneratedProblem g = generator::generate_lane_problem(c.mission, c.layout);
    const TaskPlanResult r = plan_task(model::survey_domain(g.options), g.problem, each_s, {}, true);
    out.tried.push_back({c.layout, static_cast<int>(g.data.legs.size()), c.mission.parameters.legs_along, r.status,
                         r.cost, r.optimal, r.certificate ? r.certificate->result : "", r.time_s});
    if (r.status != TaskPlanResult::Status::Solved || (out.solved && r.cost >= out.cost)) continue;
    out.solved = true;
    out.cost = r.cost;
    out.chosen = out.tried.size() - 1;
    out.problem = std::move(g);
    best_steps = r.steps;
    best_mission = &c.mission;
  }
  if (!out.solved) return out;
  for (const verify::PlanStep& s : best_steps) {
    out.steps.push_back(generator::parse_plan_step(s.to_string()));
    if (s.action == "survey_fix_mid") ++out.fixes_mid_leg;
    if (s.action == "transit_gps") ++out.fixes_in_turns;
  }
  out.path = generator::plan_path(out.steps, out.problem, *best_mission);
  return out;
}

}  // namespace auvplan::system
