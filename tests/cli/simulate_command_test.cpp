// auvplan simulate: the planned path, the baseline lawnmower and, on request, the mid-leg-fix pattern.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::run_auvplan;

const std::string kCoverage = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/coverage-600x350.json";

TEST_CASE("simulate --mid-leg-fixes flies the pattern as a third path, seeds 1-3") {
  const auto r = run_auvplan({"simulate", kCoverage, "--runs", "3", "--seed", "1", "--threads", "1", "--planning-time",
                              "1", "--mid-leg-fixes", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& paths = j["paths"];
  REQUIRE(paths.size() == 3);
  const auto& mid = paths["mid_leg_fixes"];
  CHECK(mid["runs_incomplete"] == 0);
  // GCC's build: 99.62-99.99 % each, 3 full; clang's flies a slightly different track: 99.12 % at least, 2 full.
  CHECK(mid["runs_full"].get<int>() >= 2);
  CHECK(mid["coverage_min"].get<double>() > 99.0);
  CHECK(paths["lawnmower"]["runs_below_96"] == 3);
  // The certified plan credits each leg with the uncertainty it ends with (issue 14): 6 legs, as much coverage as the
  // pattern's 4 legs with their mid-leg fixes, at a higher price in time.
  CHECK(paths["planned"]["coverage_mean"].get<double>() > 99.5);
  CHECK(mid["operation_time_mean_s"].get<double>() < paths["planned"]["operation_time_mean_s"].get<double>());
  // 2935.2 s of segments. After each fix the vehicle re-plans its way back onto the leg from where the fix put it
  // (sim/guidance.hpp), shorter or longer than planned by where the fix moved it: 2914 s on seeds 1-3 (GCC); before
  // it steered back to the planned path, which took about 34 s more (64 s while helices went round again past the
  // pitch response's lag, before issue 14).
  const double time = mid["operation_time_mean_s"].get<double>();
  CHECK(time > 2870.0);
  CHECK(time < 3000.0);
  CHECK(time / paths["lawnmower"]["operation_time_mean_s"].get<double>() < 1.3);
}

TEST_CASE("simulate without --mid-leg-fixes: the planned path and the lawnmower only") {
  const auto r =
      run_auvplan({"simulate", kCoverage, "--runs", "1", "--threads", "1", "--planning-time", "1", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["paths"].size() == 2);
  CHECK(j["paths"].contains("planned"));
  CHECK(j["paths"].contains("lawnmower"));
}

}  // namespace
