#include "planner/system/lane_planning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "model/survey_domain.hpp"

namespace auvplan::system {

namespace {

using Split = generator::LaneLayoutOptions::Split;
using Along = generator::GeneratorParameters::LegsAlong;

// The most legs a layout is given (a lane model that needs more closes nothing a survey would fly).
constexpr int kMaxLegs = 400;
// Leg counts tried from the least that has a plan.
constexpr int kCountsTried = 4;

}  // namespace

LanePlan plan_lanes(const generator::Mission& mission, double time_limit_s, int max_layouts, bool mid_leg_fixes) {
  LanePlan out;
  std::vector<generator::Mission> orientations{mission};
  if (!mission.parameters.legs_along_given) {
    generator::Mission other = mission;
    other.parameters.legs_along =
        mission.parameters.legs_along == Along::LongestEdge ? Along::ShortestEdge : Along::LongestEdge;
    orientations.push_back(other);
  }
  // The Task Planner calls expected: the searches for the least leg count with a plan, then the layouts from it.
  // Each call gets at least an equal part of the limit, and the time the calls before it left unused: most calls
  // prove their layout in milliseconds, and a call cut off by its share makes the layout's result depend on the
  // machine's speed.
  const int calls_expected = 2 * max_layouts + 2 * 2 * 9;
  const double least_share_s = time_limit_s / static_cast<double>(calls_expected);
  const auto started = std::chrono::steady_clock::now();
  const auto share_s = [&] {
    const double used_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const int calls_left = std::max(1, calls_expected - static_cast<int>(out.tried.size()));
    return std::max(least_share_s, (time_limit_s - used_s) / static_cast<double>(calls_left));
  };
  std::vector<verify::PlanStep> best_steps;
  const generator::Mission* best_mission = nullptr;
  const auto attempt = [&](const generator::Mission& m, const generator::LaneLayoutOptions& layout) {
    generator::GeneratedProblem g = generator::generate_lane_problem(m, layout);
    const TaskPlanResult r = plan_task(model::survey_domain(g.options), g.problem, share_s(), {}, true);
    out.tried.push_back({layout, static_cast<int>(g.data.legs.size()), m.parameters.legs_along, r.status, r.cost,
                         r.optimal, r.certificate ? r.certificate->result : "", r.time_s});
    if (r.status == TaskPlanResult::Status::Solved && (!out.solved || r.cost < out.cost)) {
      out.solved = true;
      out.cost = r.cost;
      out.chosen = out.tried.size() - 1;
      out.problem = std::move(g);
      best_steps = r.steps;
      best_mission = &m;
    }
    return r.status == TaskPlanResult::Status::Solved;
  };
  for (const generator::Mission& m : orientations) {
    const int least = static_cast<int>(generator::generate_lane_problem(m).data.legs.size());
    // More legs leave more spare swath in every gap, so whether a plan exists grows with the count: the least count
    // with a plan by doubling and bisection over the parallel layouts.
    const auto least_with_plan = [&](bool fixes_mid_leg) -> int {
      const auto solvable = [&](int legs) { return attempt(m, {Split::Parallel, legs - least, fixes_mid_leg}); };
      int low = least - 1, high = least;  // low: no plan (or below the least), high: to be tried
      while (high <= kMaxLegs && !solvable(high)) {
        low = high;
        high = least + 2 * (high - least + 1);
      }
      if (high > kMaxLegs) return 0;
      while (high - low > 1) {
        const int mid = (low + high) / 2;
        (solvable(mid) ? high : low) = mid;
      }
      return high;
    };
    // The counts from it, both splits; with mid-leg fixes also from the least count without them: fixes in the
    // middle let fewer legs close their lanes, but more legs with fewer fixes may still cost less.
    std::vector<int> starts{least_with_plan(mid_leg_fixes)};
    if (mid_leg_fixes && m.gps.allowed) starts.push_back(least_with_plan(false));
    for (const int first : starts) {
      if (first == 0) continue;
      int layouts = 0;
      for (int legs = first; legs < first + kCountsTried && layouts < max_layouts; ++legs) {
        for (const Split split : {Split::Parallel, Split::Joined}) {
          const bool tried = std::any_of(out.tried.begin(), out.tried.end(), [&](const LaneLayoutTried& t) {
            return t.legs == legs && t.layout.split == split && t.layout.mid_leg_fixes == mid_leg_fixes &&
                   t.legs_along == m.parameters.legs_along;
          });
          if (!tried) attempt(m, {split, legs - least, mid_leg_fixes});
          ++layouts;
        }
      }
    }
  }
  if (!out.solved) return out;
  for (const verify::PlanStep& s : best_steps) {
    out.steps.push_back(generator::parse_plan_step(s.to_string()));
    if (s.action == "survey_fix_mid") ++out.fixes_mid_leg;
    if (s.action == "transit_gps") ++out.fixes_in_turns;
    if (s.action == "transit_revisit") ++out.revisits;
  }
  out.geometry = check_lane_geometry(*best_mission, out.problem);
  out.path = generator::plan_path(out.steps, out.problem, *best_mission);
  out.error_model = check_lane_errors(*best_mission, out.path.layout, out.path.path);
  return out;
}

}  // namespace auvplan::system
