#include "planner/system/lane_planning.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <numbers>
#include <string>

#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"
#include "model/survey_problem.hpp"
#include "tests/model/two_leg_lane.hpp"

namespace auvplan::system {
namespace {

// tests/model/two_leg_lane.hpp (the validator's tests work it through step by step).
model::Problem two_leg_lane(const model::SurveyDomainOptions& options, int far_end) {
  return model::survey_problem(model::test::two_leg_lane(far_end), options);
}

bool uses(const TaskPlanResult& r, const std::string& action) {
  return std::any_of(r.steps.begin(), r.steps.end(), [&](const verify::PlanStep& s) { return s.action == action; });
}

TEST_CASE("lanes: the planner takes a mid-leg fix where only it closes the far edge, and not where a plain pass does") {
  const model::SurveyDomainOptions options = model::domain_options(model::SurveyDomainVariant::Repaired).with_lanes();
  const model::Domain domain = model::survey_domain(options);

  const TaskPlanResult plain = plan_task(domain, two_leg_lane(options, 50), 5.0, {}, true);
  REQUIRE(plain.status == TaskPlanResult::Status::Solved);
  CHECK(plain.optimal);
  CHECK_FALSE(uses(plain, "survey_fix_mid"));
  CHECK_FALSE(uses(plain, "transit_gps"));  // a fix in the turn would open the lane's joined end
  CHECK(plain.cost == doctest::Approx(1326.0));
  REQUIRE(plain.certificate);
  CHECK(plain.certificate->result == "certified");

  const TaskPlanResult fixed = plan_task(domain, two_leg_lane(options, 20), 5.0, {}, true);
  REQUIRE(fixed.status == TaskPlanResult::Status::Solved);
  CHECK(fixed.optimal);
  CHECK(uses(fixed, "survey_fix_mid"));
  CHECK(fixed.cost == doctest::Approx(1432.0));  // leg 2: 676 s imaged and the 100 s loop
  REQUIRE(fixed.certificate);
  CHECK(fixed.certificate->result == "certified");
}

TEST_CASE("lanes: the 600 x 350 m requirement mission planned over its layouts") {
  const generator::Mission m =
      generator::load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350-requirement.json");
  const LanePlan p = plan_lanes(m, 8.0);
  REQUIRE(p.solved);
  // Both leg directions (the mission does not fix it). Along the 600 m edge: 4 legs (10 m spare per gap against a
  // leg's 30 m growth) have no plan, proven; 6 (the doubling's next) do, 5 (the bisection) too; without mid-leg fixes
  // the least is 7 (4, 6 no; 10, 8, 7 yes). Then 5-8 and 7-10 legs, both splits. Along the 350 m edge: 7 no, 9 and 8
  // yes (without mid-leg fixes 8 no); then 8-11 and 9-12.
  REQUIRE(p.tried.size() == 32);
  using Along = generator::GeneratorParameters::LegsAlong;
  CHECK(p.tried[0].legs == 4);
  CHECK(p.tried[0].status == TaskPlanResult::Status::Unsolvable);
  CHECK(p.tried[2].legs == 5);
  CHECK(p.tried[2].legs_along == Along::LongestEdge);
  CHECK(p.tried[2].status == TaskPlanResult::Status::Solved);
  CHECK(p.tried[2].cost == doctest::Approx(4238.04));
  CHECK_FALSE(p.tried[7].layout.mid_leg_fixes);
  CHECK(p.tried[7].legs == 7);
  CHECK(p.tried[7].cost == doctest::Approx(4513.71));
  CHECK(p.tried[18].legs == 7);
  CHECK(p.tried[18].legs_along == Along::ShortestEdge);
  CHECK(p.tried[18].status == TaskPlanResult::Status::Unsolvable);
  const LaneLayoutTried& chosen = p.tried[p.chosen];
  CHECK(chosen.legs == 9);
  CHECK(chosen.legs_along == Along::ShortestEdge);
  CHECK(chosen.layout.split == generator::LaneLayoutOptions::Split::Parallel);
  CHECK(chosen.optimal);
  CHECK(chosen.certificate == "certified");
  CHECK(p.cost == doctest::Approx(3957.88));
  // The chosen problem's overlaps hold against its layout (9 legs: 27 lane values and the far edge's 3).
  CHECK(p.geometry.holds);
  CHECK(p.geometry.overlaps_checked == 30);
  for (const LaneLayoutTried& t : p.tried) {
    if (t.status == TaskPlanResult::Status::Solved) CHECK(t.cost >= p.cost);
    if (t.status != TaskPlanResult::Status::Timeout) CHECK(t.certificate == "certified");  // unsolvable ones too
  }
  CHECK(p.fixes_mid_leg + p.fixes_in_turns > 0);
  // The Path Planner's path takes 0.47 % longer than the plan: its turns join the extended leg ends (run-out u + g,
  // run-in after the fix's u_f), which the problem's waypoint-to-waypoint Dubins times do not see (as in the
  // thesis's model; `plan`'s model check measures the same on its plans, docs/system.md).
  CHECK(p.path.path.duration_s() == doctest::Approx(3976.4).epsilon(1e-3));
  CHECK(p.path.path.duration_s() < 1.01 * p.cost);
}

TEST_CASE(
    "lanes: the planner takes a revisit in a turn where it is cheaper than the GPS fix, and not where it is not") {
  generator::Mission m = generator::load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350.json");
  const LanePlan without = plan_lanes(m, 8.0);
  REQUIRE(without.solved);
  CHECK(without.cost == doctest::Approx(4238.04));
  const auto revisits = [](const LanePlan& p) {
    return std::count_if(p.steps.begin(), p.steps.end(),
                         [](const generator::PlanStep& s) { return s.schema == "transit_revisit"; });
  };
  // Contacts just beyond the legs' ends, on the area's centre line: a crossing there replaces a GPS fix in a turn.
  generator::Mission near = m;
  near.contacts.push_back({"c0", {640.0, 175.0}, 1.0, std::numbers::pi / 2.0});
  near.contacts.push_back({"c1", {-40.0, 175.0}, 1.0, std::numbers::pi / 2.0});
  const LanePlan with = plan_lanes(near, 30.0);  // each call ends when its search is exhausted (0.01-0.1 s here)
  REQUIRE(with.solved);
  double longest = 0.0;
  for (const LaneLayoutTried& t : with.tried) longest = std::max(longest, t.time_s);
  CAPTURE(longest);
  CHECK(revisits(with) == 2);  // in two of the four turns of the 5 legs along the 600 m edge
  CHECK(with.cost == doctest::Approx(4215.82));
  CHECK(with.cost < without.cost);
  CHECK(with.tried[with.chosen].optimal);
  CHECK(with.tried[with.chosen].certificate == "certified");
  // A contact 1.5 km away: the detour costs more than any fix it replaces.
  generator::Mission far = m;
  far.contacts.push_back({"c0", {300.0, 1500.0}, 1.0, 0.0});
  const LanePlan ignored = plan_lanes(far, 8.0);
  REQUIRE(ignored.solved);
  CHECK(revisits(ignored) == 0);
  CHECK(ignored.cost == doctest::Approx(without.cost));
}

TEST_CASE("lanes: with data to hand over the plan ends on the way home with a hand-over, validated") {
  // Fig. 6-4's mission: contacts, a communication area, data per leg, GPS allowed.
  const generator::Mission m = generator::load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/combined-fig-6-4.json");
  REQUIRE(m.data_per_leg_bytes > 0.0);
  const LanePlan p = plan_lanes(m, 8.0);
  REQUIRE(p.solved);
  REQUIRE_FALSE(p.steps.empty());
  const generator::PlanStep& last = p.steps.back();
  CHECK((last.schema == "transit_gps" || last.schema == "transit_comm"));
  CHECK(last.arguments[1] == "start");
  CHECK(p.cost == doctest::Approx(2168.95));
  CHECK(p.tried[p.chosen].optimal);
  CHECK(p.tried[p.chosen].certificate == "certified");
  CHECK(p.geometry.holds);
}

}  // namespace
}  // namespace auvplan::system
