// The no-go check of planned moves (issue 16): tracks through a grown zone are found, transits through one are
// left out of the problem.
#include "generator/no_go_check.hpp"

#include <doctest/doctest.h>

#include "generator/detour.hpp"
#include "generator/problem_generator.hpp"
#include "generator/transit_planner.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

Mission with_zone(double clearance_m) {
  nlohmann::json j = testing::box_mission();
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["no_go"] = {{{"polygon", {{100, 100}, {200, 100}, {200, 200}, {100, 200}}}, {"clearance_m", clearance_m}}};
  return parse_mission(j.dump(), "m.json");
}

TEST_CASE("a track is inside a grown zone within its clearance, not on its boundary or beyond") {
  const NoGoCheck check(with_zone(10.0));
  CHECK(check.inside({150, 150}));
  CHECK(check.inside({95, 150}));  // 5 m from the zone, within the 10 m clearance
  CHECK_FALSE(check.inside({85, 150}));
  CHECK_FALSE(check.inside({90, 150}));  // on the grown boundary
  const Pose2 west{50, 150, 0.0}, east{250, 150, 0.0};
  CHECK(check.enters(dubins_shortest(west, east, 10.0)));
  const Pose2 south{50, 50, 0.0}, far_east{250, 50, 0.0};
  CHECK_FALSE(check.enters(dubins_shortest(south, far_east, 10.0)));
  CHECK_FALSE(
      NoGoCheck(parse_mission(testing::box_mission().dump(), "m.json")).enters(dubins_shortest(west, east, 10.0)));
}

TEST_CASE("no transit of a generated problem enters a grown no-go zone") {
  const Mission m = with_zone(10.0);
  const GeneratedProblem g = generate_problem(m);
  const NoGoCheck check(m);
  REQUIRE(!g.layout.transits.empty());
  std::size_t rerouted = 0;
  for (const Move& t : g.layout.transits) {
    for (const DubinsPath& p :
         detour_paths(g.layout.departure_pose(t.from, m.start), g.layout.arrival_pose(t.to, m.start), t.detour,
                      m.vehicle.min_turn_radius_m)) {
      CHECK_FALSE(check.enters(p));
    }
    rerouted += t.detour.empty() ? 0 : 1;
  }
  // Without the check, some of the same connections would cross it: the check rerouted them or left them out.
  std::size_t crossing = 0;
  for (const auto& [from, to] : transit_pairs(g.layout, m.parameters)) {
    const DubinsPath p = dubins_shortest(g.layout.departure_pose(from, m.start), g.layout.arrival_pose(to, m.start),
                                         m.vehicle.min_turn_radius_m);
    crossing += check.enters(p) ? 1 : 0;
  }
  CHECK(crossing > 0);
  CHECK(rerouted <= crossing);
  CHECK(g.layout.transits.size() == transit_pairs(g.layout, m.parameters).size() - crossing + rerouted);
}

}  // namespace
}  // namespace auvplan::generator
