// A campaign's cached plan (planner/cli/campaign_plan_cache.hpp) reads back bit for bit: the resumed campaign and the
// other ranks fly the path rank 0 planned.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "generator/lawnmower.hpp"
#include "generator/mission.hpp"
#include "model/error.hpp"
#include "planner/cli/campaign_plan_cache.hpp"

using namespace auvplan::cli;

TEST_CASE("a cached plan reads back equal, every segment's numbers bit for bit") {
  const auto mission =
      auvplan::generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json");
  CachedPlan plan{true, "", auvplan::generator::lawnmower_path(mission), false};
  REQUIRE(plan.path.segments.size() > 5);
  plan.path.segments[0].start.x_m = std::nextafter(1.0 / 3.0, 1.0);
  plan.path.segments[1].action = "(survey wp0 \"wp1\")";
  const CachedPlan back = parse_plan_cache(plan_cache_text(plan), "cache.json");
  CHECK(back == plan);
  CHECK(back.path.duration_s() == plan.path.duration_s());
  const CachedPlan none{false, "no plan: unsolvable", {}, true};
  CHECK(parse_plan_cache(plan_cache_text(none), "cache.json") == none);
}

TEST_CASE("a damaged cached plan is an input error naming the file") {
  CHECK_THROWS_WITH_AS(parse_plan_cache("{\"planned\": true", "plans/x.json"), doctest::Contains("plans/x.json"),
                       auvplan::model::InputError);
  CHECK_THROWS_WITH_AS(parse_plan_cache(R"({"planned": true, "explanation": "", "segments": [[9]]})", "x.json"),
                       doctest::Contains("x.json"), auvplan::model::InputError);
}
