#include "planner/system/lane_planning.hpp"

#include "model/survey_domain.hpp"

namespace auvplan::system {

LanePlan plan_lanes(const generator::Mission& mission, double time_limit_s, int max_extra_legs) {
  LanePlan out;
  std::vector<generator::LaneLayoutOptions> layouts;
  for (int extra = 0; extra <= max_extra_legs; ++extra) {
    for (const auto split :
         {generator::LaneLayoutOptions::Split::Joined, generator::LaneLayoutOptions::Split::Parallel}) {
      layouts.push_back({split, extra});
    }
  }
  const double each_s = time_limit_s / static_cast<double>(layouts.size());
  std::vector<verify::PlanStep> best_steps;
  for (const generator::LaneLayoutOptions& layout : layouts) {
    generator::GeneratedProblem g = generator::generate_lane_problem(mission, layout);
    const TaskPlanResult r = plan_task(model::survey_domain(g.options), g.problem, each_s, {}, true);
    LaneLayoutTried t{layout,    static_cast<int>(g.data.legs.size()),       r.status, r.cost,
                      r.optimal, r.certificate ? r.certificate->result : "", r.time_s};
    out.tried.push_back(t);
    if (r.status != TaskPlanResult::Status::Solved || (out.solved && r.cost >= out.cost)) continue;
    out.solved = true;
    out.cost = r.cost;
    out.chosen = out.tried.size() - 1;
    out.problem = std::move(g);
    best_steps = r.steps;
  }
  if (!out.solved) return out;
  for (const verify::PlanStep& s : best_steps) {
    out.steps.push_back(generator::parse_plan_step(s.to_string()));
    if (s.action == "survey_fix_mid") ++out.fixes_mid_leg;
    if (s.action == "transit_gps") ++out.fixes_in_turns;
  }
  out.path = generator::plan_path(out.steps, out.problem, mission);
  return out;
}

}  // namespace auvplan::system
