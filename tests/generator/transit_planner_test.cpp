#include "generator/transit_planner.hpp"

#include <algorithm>
#include <numbers>

#include <doctest/doctest.h>

#include "generator/survey_planner.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

bool has(const std::vector<std::pair<std::string, std::string>>& pairs, const std::string& a, const std::string& b) {
  return std::find(pairs.begin(), pairs.end(), std::pair{a, b}) != pairs.end();
}

TEST_CASE("k nearest connections within the threshold, both ways, never along a leg or back to start") {
  const Mission m = parse_mission(testing::box_mission().dump());
  const SurveyLayout layout = plan_survey(m);  // legs 60 m apart at x = 30 .. 270, y = 0 and 350
  GeneratorParameters p = m.parameters;
  p.nearest_connections = 2;
  auto pairs = transit_pairs(layout, p);
  CHECK(has(pairs, "wp1", "wp3"));
  CHECK(has(pairs, "wp3", "wp1"));
  CHECK(has(pairs, "wp1", "wp5"));
  CHECK(!has(pairs, "wp1", "wp7"));  // third nearest
  CHECK(!has(pairs, "wp0", "wp1"));  // own leg
  CHECK(has(pairs, "start", "wp0"));
  for (const auto& [from, to] : pairs) CHECK(to != "start");
  p.distance_threshold_m = 100.0;
  pairs = transit_pairs(layout, p);
  CHECK(has(pairs, "wp1", "wp3"));
  CHECK(!has(pairs, "wp1", "wp5"));  // 120 m
}

TEST_CASE("the lawnmower's own moves are connections whatever k (random missions: k = 1 was unsolvable)") {
  const Mission m = parse_mission(testing::box_mission().dump());
  const SurveyLayout layout = plan_survey(m);  // 5 legs 60 m apart
  GeneratorParameters p = m.parameters;
  p.nearest_connections = 1;
  const auto pairs = transit_pairs(layout, p);
  CHECK(has(pairs, "start", "wp0"));
  for (std::size_t l = 0; l + 1 < layout.legs.size(); ++l) {
    for (const auto& [x, y] : {std::pair{layout.legs[l].a, layout.legs[l + 1].a}, std::pair{layout.legs[l].b, layout.legs[l + 1].b}}) {
      CHECK(has(pairs, x, y));
      CHECK(has(pairs, y, x));
    }
  }
  // 1 from the start, 8 per side between neighbours (4 lanes, both ways): nothing else at k = 1 here.
  CHECK(pairs.size() == 17);
  // A start beyond the threshold gets no lawnmower move either: the threshold is a hard limit.
  p.distance_threshold_m = 45.0;  // lanes 60 m, start 50 m from wp0
  CHECK(transit_pairs(layout, p).empty());
}

TEST_CASE("transit values come from the Dubins U-turn between the legs") {
  const Mission m = parse_mission(testing::box_mission().dump());
  SurveyLayout layout = plan_survey(m);
  plan_transits(layout, m);
  const auto it = std::find_if(layout.transits.begin(), layout.transits.end(),
                               [](const Move& t) { return t.from == "wp1" && t.to == "wp3"; });
  REQUIRE(it != layout.transits.end());
  const double length = std::numbers::pi * 10.0 + 40.0;  // two quarter turns and 40 m
  CHECK(it->length_m == doctest::Approx(length));
  CHECK(it->time_s == doctest::Approx(length / 2.0));
  CHECK(it->uncertainty_m == doctest::Approx(0.04 * length));
}

}  // namespace
}  // namespace auvplan::generator
