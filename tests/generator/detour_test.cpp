// Transits rerouted around no-go zones (issue 16).
#include "generator/detour.hpp"

#include <map>

#include <doctest/doctest.h>

#include "generator/path_planner.hpp"
#include "generator/problem_generator.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

Mission with_zone() {
  nlohmann::json j = testing::box_mission();
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["no_go"] = {
      {{"name", "wreck"}, {"polygon", {{100, 100}, {200, 100}, {200, 200}, {100, 200}}}, {"clearance_m", 10}}};
  return parse_mission(j.dump(), "m.json");
}

TEST_CASE("a transit through a no-go zone is rerouted around it, clear of its clearance") {
  const Mission m = with_zone();
  const NoGoCheck check(m);
  const DetourPlanner planner(check, 10.0);
  const Pose2 west{40, 150, 0.0}, east{260, 150, 0.0};
  REQUIRE(check.enters(dubins_shortest(west, east, 10.0)));
  const auto via = planner.find(west, east);
  REQUIRE(via);
  CHECK(via->size() >= 2);  // round two corners of the grown square
  double length = 0.0;
  for (const DubinsPath& p : detour_paths(west, east, *via, 10.0)) {
    CHECK_FALSE(check.enters(p));
    length += p.length_m();
  }
  // Longer than the 220 m straight line, shorter than going round by the square's far side twice over.
  CHECK(length > 220.0);
  CHECK(length < 400.0);
  // Without a via point, the one direct path.
  CHECK(detour_paths(west, east, {}, 10.0).size() == 1);
}

TEST_CASE("the generated problem reroutes transits around a no-go zone and the path planner flies the detour") {
  const Mission m = with_zone();
  const GeneratedProblem g = generate_problem(m);
  const NoGoCheck check(m);
  std::size_t rerouted = 0;
  for (const Move& t : g.layout.transits) {
    if (t.detour.empty()) continue;
    ++rerouted;
    double length = 0.0;
    for (const DubinsPath& p :
         detour_paths(g.layout.departure_pose(t.from, m.start), g.layout.arrival_pose(t.to, m.start), t.detour,
                      m.vehicle.min_turn_radius_m)) {
      CHECK_FALSE(check.enters(p));
      length += p.length_m();
    }
    CHECK(t.length_m == doctest::Approx(length));
  }
  CHECK(rerouted > 0);
  // A rerouted transit, reached from the start by transits, flown: its path has the detour's length from the pose
  // the vehicle has there (after a transit, the arrival heading; along-track compensation off: no extension).
  bool flown_once = false;
  for (const Move& t : g.layout.transits) {
    if (t.detour.empty() || t.from == "start") continue;
    // Breadth-first over the transits from the start to t.from.
    std::map<std::string, std::string> came_from{{"start", ""}};
    std::vector<std::string> frontier{"start"};
    while (!frontier.empty() && came_from.count(t.from) == 0) {
      std::vector<std::string> next;
      for (const std::string& w : frontier) {
        for (const Move& x : g.layout.transits) {
          if (x.from == w && came_from.count(x.to) == 0) {
            came_from[x.to] = w;
            next.push_back(x.to);
          }
        }
      }
      frontier = next;
    }
    if (came_from.count(t.from) == 0) continue;
    std::vector<PlanStep> plan{{"transit", {t.from, t.to}}};
    for (std::string w = t.from; w != "start"; w = came_from[w])
      plan.insert(plan.begin(), {"transit", {came_from[w], w}});
    flown_once = true;
    const PlannedPath flown = plan_path(plan, g, m, PathPlannerOptions{false, false});
    double transit_m = 0.0;
    for (const PathSegment& s : flown.path.segments) {
      if (s.action == "(transit " + t.from + " " + t.to + ")") transit_m += s.length_m;
    }
    double expected = 0.0;
    const Pose2 from = plan.size() == 1 ? m.start : g.layout.arrival_pose(t.from, m.start);
    for (const DubinsPath& p :
         detour_paths(from, g.layout.arrival_pose(t.to, m.start), t.detour, m.vehicle.min_turn_radius_m)) {
      expected += p.length_m();
    }
    CHECK(transit_m == doctest::Approx(expected));
    break;
  }
  CHECK(flown_once);
}

}  // namespace
}  // namespace auvplan::generator
