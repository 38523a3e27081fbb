// The thesis's scenarios of section 6-1-1 as decisions of the planning system (issue 5 item 6).
#include "planner/system/planning_system.hpp"

#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "planner/system/coverage_check.hpp"
#include "planner/system/dispatcher.hpp"
#include "planner/system/sub_problem.hpp"

using namespace auvplan;
using namespace auvplan::system;

namespace {

generator::Mission mission(const std::string& file) {
  return generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/" + file);
}

SystemResult plan(const generator::Mission& m, double limit = 1.0) {
  SystemOptions o;
  o.time_limit_s = limit;
  return plan_mission(m, o);
}

int first_visit_of(const MissionPlan& p, MoveKind kind) {
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    if (p.visits[i].move == kind) return static_cast<int>(i);
  }
  return -1;
}

// Mean provisional across-offset of the legs surveyed before / after visit j.
std::pair<double, double> across_before_after(const MissionPlan& p, std::size_t j) {
  double before = 0.0, after = 0.0;
  int nb = 0, na = 0;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    if (!p.visits[i].surveyed) continue;
    const double a = p.leg_across[static_cast<std::size_t>(p.visits[i].leg)];
    if (i < j)
      before += a, ++nb;
    else
      after += a, ++na;
  }
  return {before / nb, after / na};
}

void check_certified(const generator::Mission& m, const SystemResult& r) {
  REQUIRE(r.status == SystemResult::Status::Planned);
  REQUIRE(r.final.has_value());
  REQUIRE(r.final->validation.has_value());
  CHECK(r.final->validation->valid);
  CHECK(r.final->converged);
  const CoverageCheck c = check_coverage(m.area, *r.final);
  CHECK(c.covered);
  CHECK(c.uncovered_m2 < 1e-6);
  CHECK(r.final->credited_width_m >= r.final->area_width_m);
  // The path flies what the final problem counts: its duration matches the validated metric up to rounding.
  CHECK(r.final->path.duration_s() == doctest::Approx(*operation_time_s(*r.final)).epsilon(0.01));
}

}  // namespace

TEST_CASE("(a) no uncertainty-reducing action allowed: compensation alone covers the area") {
  const auto m = mission("thesis_nofix.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  const PlanCounts c = count(r.plan);
  CHECK(c.legs == 5);
  CHECK(c.gps_fixes == 0);
  CHECK(c.revisits == 0);
  CHECK(r.iterations == 0);
}

TEST_CASE("(b) GPS fixes at 40 m: one fix around halfway and one leg fewer than (a)") {
  const auto none = plan(mission("thesis_nofix.json"));
  const auto m = mission("thesis_gps40.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  const PlanCounts c = count(r.plan);
  CHECK(c.gps_fixes == 1);
  CHECK(c.legs == count(none.plan).legs - 1);
  // Halfway: the fix is the move to the third of four legs.
  CHECK(first_visit_of(r.plan, MoveKind::Gps) == 2);
  CHECK(r.iterations >= 1);
  CHECK(*operation_time_s(*r.final) < *operation_time_s(*none.final));
  // The iteration planned the fix as planned and one transit earlier and later.
  int variants = 0;
  for (const SubPlan& s : r.sub_plans) variants += s.label.rfind("iteration 1:", 0) == 0 ? 1 : 0;
  CHECK(variants == 3);
}

TEST_CASE("(d) GPS fixes cost less near the surface: at 12.5 m the same decision is cheaper than at 40 m") {
  const auto m12 = mission("thesis_gps12.json");
  const auto r12 = plan(m12);
  const auto r40 = plan(mission("thesis_gps40.json"));
  check_certified(m12, r12);
  CHECK(count(r12.plan).gps_fixes >= 1);
  CHECK(*operation_time_s(*r12.final) < *operation_time_s(*r40.final));
}

// (c) Revisit area r0 south of the area (contacts at y = -66..-78, x = 60..160), crossed along the contacts' heading;
// drift 0.03 m/m as in (a), so without a fix 5 legs are needed and one reset halfway saves one (4 x 100 m minus the
// uncertainty of the legs after a reset covers 310 m, without it the fourth leg starts with ~48 m). The start is at
// the south-west corner, so the plain order sweeps west to east.
TEST_CASE("(c) a revisit area south of the area crossed west to east: used halfway in the plain order, a leg saved") {
  const auto none = plan(mission("thesis_nofix.json"));
  const auto m = mission("revisit_south_we_far.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  const PlanCounts c = count(r.plan);
  CHECK(c.revisits == 1);
  CHECK(c.legs == count(none.plan).legs - 1);
  CHECK(c.legs == 4);
  const int j = first_visit_of(r.plan, MoveKind::Revisit);
  CHECK(j == 2);
  CHECK(r.plan.visits[static_cast<std::size_t>(j)].via == "r0");
  // W->E: the legs before the crossing lie west (smaller across offsets) of those after it.
  const auto [before, after] = across_before_after(r.plan, static_cast<std::size_t>(j));
  CHECK(before < after);
  CHECK(*operation_time_s(*r.final) < *operation_time_s(*none.final));
  // The small far area r1 (600 m north-west) was planned as an alternative at the same place and lost on cost.
  bool far_tried = false;
  for (const SubPlan& sp : r.sub_plans) {
    if (sp.label.find("revisit r1 instead") == std::string::npos) continue;
    far_tried = true;
    CHECK(!sp.chosen);
    if (sp.total_operation_time_s) CHECK(*sp.total_operation_time_s > *operation_time_s(*r.final) + 500.0);
  }
  CHECK(far_tried);
}

TEST_CASE("(c) the same area crossed east to west: the leg order flips (east half first) to use it, a leg saved") {
  const auto none = plan(mission("thesis_nofix.json"));
  const auto m = mission("revisit_south_ew.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  const PlanCounts c = count(r.plan);
  CHECK(c.revisits == 1);
  CHECK(c.legs == count(none.plan).legs - 1);
  const int j = first_visit_of(r.plan, MoveKind::Revisit);
  CHECK(j == 2);
  const auto [before, after] = across_before_after(r.plan, static_cast<std::size_t>(j));
  CHECK(before > after);
  CHECK(*operation_time_s(*r.final) < *operation_time_s(*none.final));
}

// (d) The same GPS fix and a small revisit area just south of the middle legs (two contacts at y = -30). The GPS
// transit's cost grows with depth (eq. 5-1: 2 z / tan(20 deg) + 20 m of track, 240 m at 40 m, with a helix where the
// legs are closer; 89 m at 12.5 m), the revisit's does not.
TEST_CASE("(d) at 40 m a nearby revisit is preferred over a GPS fix, at 12.5 m the GPS fix") {
  const auto m40 = mission("revisit_near_gps40.json");
  const auto m12 = mission("revisit_near_gps12.json");
  const SystemResult r40 = plan(m40), r12 = plan(m12);
  check_certified(m40, r40);
  check_certified(m12, r12);
  CHECK(count(r40.plan).revisits == 1);
  CHECK(count(r40.plan).gps_fixes == 0);
  CHECK(count(r12.plan).gps_fixes == 1);
  CHECK(count(r12.plan).revisits == 0);
  // Each decision was made against the other in the full model: both alternatives were planned and realised.
  const auto alternative = [](const SystemResult& r, const std::string& label) -> std::optional<double> {
    for (const SubPlan& sp : r.sub_plans) {
      if (sp.label.find(label) != std::string::npos) return sp.total_operation_time_s;
    }
    return std::nullopt;
  };
  const auto gps40 = alternative(r40, "a GPS fix instead");
  REQUIRE(gps40.has_value());
  CHECK(*operation_time_s(*r40.final) < *gps40);
  // The alternatives on their own: without the revisit area (GPS only) at 40 m, without GPS (revisit only) at 12.5 m.
  auto gps_only = m40;
  gps_only.contacts.clear();
  auto revisit_only = m12;
  revisit_only.gps.allowed = false;
  const SystemResult g40 = plan(gps_only), v12 = plan(revisit_only);
  REQUIRE(g40.final.has_value());
  REQUIRE(v12.final.has_value());
  CHECK(count(g40.plan).gps_fixes == 1);
  CHECK(count(v12.plan).revisits == 1);
  CHECK(*operation_time_s(*r40.final) < *operation_time_s(*g40.final));
  CHECK(*operation_time_s(*r12.final) < *operation_time_s(*v12.final));
}

// (e) Figure 6-3's communication area east of the survey area, 31.08 bytes per leg at 10 bytes/s; the thesis's drift
// (0.0177 m/m): 4 legs. All data must be handed over by the end (goal total_data <= 0); with a 100-byte threshold at
// most 3 legs' data (93.24 bytes) can be held, so a hand-over is needed before the fourth leg and one at the end.
TEST_CASE("(e) with a communication area the plan ends with a hand-over; with a data threshold a second one") {
  const auto m = mission("comm_area.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  REQUIRE(!r.plan.visits.empty());
  const Visit& last = r.plan.visits.back();
  CHECK((last.move == MoveKind::Comm || last.move == MoveKind::Gps));
  CHECK(count(r.plan).comms == 1);
  CHECK(r.final->end_data_bytes == 0.0);
  // The dispatcher holds position for the whole hand-over: 4 legs x 31.08 bytes at 10 bytes/s.
  const auto actions = dispatcher_actions(m, r.final->path);
  double held = 0.0;
  for (const auto& a : actions["actions"]) {
    if (a["type"] == "communicate") held += a["t_end_s"].get<double>() - a["t_start_s"].get<double>();
  }
  CHECK(held == doctest::Approx(4 * 31.08 / 10.0).epsilon(1e-9));

  const auto mt = mission("comm_threshold.json");
  const SystemResult rt = plan(mt);
  check_certified(mt, rt);
  CHECK(count(rt.plan).legs == 4);
  CHECK(count(rt.plan).comms == 2);
  CHECK(rt.plan.visits.back().move == MoveKind::Comm);
  // The first hand-over comes after three legs (93.24 bytes <= 100 < 124.32).
  CHECK(first_visit_of(rt.plan, MoveKind::Comm) == 3);
}

// A mission written from docs/mission-format.md alone: a skewed quadrilateral, 25 m, another vehicle and sonar, a
// georeferencing origin, GPS, a communication area and data per leg.
TEST_CASE("a new mission written from the docs plans, validates and covers") {
  const auto m = mission("from_docs.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  CHECK(m.origin.has_value());
  CHECK(count(r.plan).legs >= 3);
  // Its data must be handed over: the last move is a communication or a GPS fix.
  CHECK((r.plan.visits.back().move == MoveKind::Comm || r.plan.visits.back().move == MoveKind::Gps));
  CHECK(r.final->end_data_bytes == 0.0);
}

TEST_CASE("single pass: the initial plan realised in the full model is valid too") {
  const auto m = mission("thesis_gps40.json");
  SystemOptions o;
  o.time_limit_s = 1.0;
  o.iterate = false;
  const SystemResult r = plan_mission(m, o);
  check_certified(m, r);
  CHECK(r.iterations == 0);
  CHECK(r.sub_plans.size() >= 1);
}

TEST_CASE("an infeasible mission: sonar swath exhausted after two legs, no GPS fix allowed") {
  auto m = mission("thesis_nofix.json");
  m.navigation.growth_straight_per_m = 0.15;  // 53 m per leg against a 100 m swath
  const SystemResult r = plan(m);
  CHECK(r.status == SystemResult::Status::Infeasible);
  CHECK(r.explanation.find("cannot be covered") != std::string::npos);
}

TEST_CASE(
    "an initial plan the full model does not cover: the explanation names the widened re-plan (random missions)") {
  // Found by tests/bench/random_missions.py: 10.5 % growth per metre (8.5 % since legs are credited with the
  // uncertainty they end with), the start 2.5 km away. The linearised initial
  // problem is solved (3 of 4 legs), but with run-in and run-out of 2u the full model credits less than the area's
  // width, and the problem widened by the deficit has no plan. The explanation used to say "the Task Planner proved
  // the initial problem unsolvable", which `auvplan solve` on generate's problem.pddl contradicts.
  const generator::Mission m = generator::parse_mission(R"({
    "area": {"polygon": [[453, -838], [-228, -1311], [-444, -999], [-660, -688], [-433, -530], [-207, -373],
                         [20, -216]], "depth_m": 5},
    "start": {"position": [-1214, -3008], "uncertainty_m": 0.59},
    "vehicle": {"survey_speed_mps": 1.87, "min_turn_radius_m": 5, "max_pitch_deg": 20},
    "sonar": {"range_per_side_m": 291.65}, "navigation": {"growth_straight_per_m": 0.085}})");
  const SystemResult r = plan(m);
  CHECK(r.status == SystemResult::Status::Infeasible);
  REQUIRE(r.sub_plans.size() >= 2);
  CHECK(r.sub_plans[0].result.status == TaskPlanResult::Status::Solved);
  CHECK(r.sub_plans[0].result.steps.size() == 6);  // 3 legs in the linearised model
  CHECK(r.sub_plans.back().result.status == TaskPlanResult::Status::Unsolvable);
  CHECK(r.explanation.rfind("the Task Planner proved the initial problem with a width margin of 114.35 m (its plan "
                            "covers only 650.30 of 758.42 m in the full model",
                            0) == 0);
}

TEST_CASE("a re-plan with a width margin gets one more leg when the plan flew them all (random missions)") {
  // Found by tests/bench/random_missions.py: 9 legs of a 482 m swath over 3857.93 m, the full model 0.67 m short
  // (the range per side 241.12 m then; 243.25 m since legs are credited with the uncertainty they end with).
  // The margin grew by the deficit only and the legs stayed 9, so the three attempts returned the same plan and the
  // uncovered realisation reached `plan` as "Planned": exit 3, "the final plan fails the exact validator".
  const generator::Mission m = generator::parse_mission(R"({
    "area": {"polygon": [[3610.36, 342.717], [3849.024, -968.917], [1365.055, -1420.9], [1578.373, -2593.234],
                         [4062.342, -2141.252], [4301.006, -3452.886], [505.403, -4143.533], [-185.244, -347.93]],
             "depth_m": 33.542},
    "start": {"position": [13564.631, -3318.301], "heading_deg": 596.761, "uncertainty_m": 24.112},
    "vehicle": {"survey_speed_mps": 2.185, "min_turn_radius_m": 0.506, "max_pitch_deg": 20, "transit_speed_mps": 3.778},
    "sonar": {"range_per_side_m": 243.25}, "navigation": {"growth_straight_per_m": 0.0011, "growth_turning_per_m": 0.001949}})");
  const SystemResult r = plan(m);
  REQUIRE(r.status == SystemResult::Status::Planned);
  REQUIRE(r.final.has_value());
  CHECK(r.final->validation->valid);
  CHECK(r.final->credited_width_m >= r.final->area_width_m);
  REQUIRE(r.sub_plans.size() == 3);  // initial (9 of 9 legs), margin 3.88 m (10 legs laid), margin 5.76 m
  CHECK(r.sub_plans[1].label == "initial, width margin 3.876310 m");
  CHECK(r.sub_plans[2].chosen);
  CHECK(r.initial.layout.legs.size() == 10);
  CHECK(count(r.plan).legs == 10);
  CHECK(*operation_time_s(*r.final) == doctest::Approx(21584.3).epsilon(1e-5));
}

TEST_CASE("problem names are made PDDL-safe") {
  CHECK(problem_name("Thesis 12.5m", "_sub") == "thesis_12_5m_sub");
  CHECK(problem_name("12", "") == "p_12");
}

TEST_CASE("the variants of an iteration planned on two workers give the plan and the certificate of one worker") {
  // thesis_gps40: the fix as planned, one transit earlier and one later, three Task Planner calls at once (test b).
  const auto m = mission("thesis_gps40.json");
  SystemOptions o;
  o.time_limit_s = 30.0;  // far from the limit: no variant is cut, so the counts cannot change the choice
  o.workers = 1;
  const SystemResult one = plan_mission(m, o);
  o.workers = 2;
  const SystemResult two = plan_mission(m, o);
  check_certified(m, two);
  CHECK_FALSE(one.stopped_by_time);
  CHECK_FALSE(two.stopped_by_time);
  CHECK(two.iterations == one.iterations);
  CHECK(two.iterations >= 1);
  REQUIRE(two.sub_plans.size() == one.sub_plans.size());
  CHECK(two.sub_plans.size() >= 4);
  for (std::size_t i = 0; i < one.sub_plans.size(); ++i) {
    CAPTURE(one.sub_plans[i].label);
    CHECK(two.sub_plans[i].label == one.sub_plans[i].label);
    CHECK(two.sub_plans[i].chosen == one.sub_plans[i].chosen);
    CHECK(two.sub_plans[i].result.cost == one.sub_plans[i].result.cost);
  }
  CHECK(*operation_time_s(*two.final) == *operation_time_s(*one.final));
  REQUIRE(two.plan.visits.size() == one.plan.visits.size());
  for (std::size_t i = 0; i < one.plan.visits.size(); ++i) CHECK(two.plan.visits[i].move == one.plan.visits[i].move);
}
