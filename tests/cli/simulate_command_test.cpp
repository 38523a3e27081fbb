// auvplan simulate: the planned path, the baseline lawnmower and, on request, the lane model's plans.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::run_auvplan;

const std::string kCoverage = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/coverage-600x350.json";

TEST_CASE("simulate without --lanes: the planned path and the lawnmower only") {
  const auto r =
      run_auvplan({"simulate", kCoverage, "--runs", "1", "--threads", "1", "--planning-time", "1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["paths"].size() == 2);
  CHECK(j["paths"].contains("planned"));
  CHECK(j["paths"].contains("lawnmower"));
}

}  // namespace

namespace {

TEST_CASE("simulate --lanes flies the lane model's plans beside the planned path") {
  const auto r = run_auvplan({"simulate", kCoverage, "--runs", "2", "--threads", "1", "--planning-time", "2", "--lanes",
                              "--baseline", "none", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["paths"].size() == 3);
  CHECK(j["paths"].contains("lane_plan"));
  CHECK(j["paths"].contains("lane_plan_turn_fixes"));
  // 5 legs with a GPS fix in the middle of each (docs/benchmarks.md, "The lane model"): 4238.04 s.
  CHECK(j["lane_plan"]["cost"].get<double>() == doctest::Approx(4238.04).epsilon(1e-4));
  CHECK(j["lane_plan"]["legs"] == 5);
  CHECK(j["lane_plan"]["fixes_mid_leg"] == 5);
  CHECK(j["lane_plan_turn_fixes"]["fixes_mid_leg"] == 0);
  CHECK(j["lane_plan"]["validated"] == true);
}

TEST_CASE("simulate --lanes on a mission the lane model does not cover: exit 2, naming the field") {
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/harbour-l-806x890.json";
  const auto r = run_auvplan({"simulate", mission, "--runs", "1", "--lanes", "--json"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--lanes: the lane model does not cover the mission") != std::string::npos);
  CHECK(r.err.find("/generator/decomposition") != std::string::npos);
}

}  // namespace
