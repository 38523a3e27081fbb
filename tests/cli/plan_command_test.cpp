// auvplan plan --simulate: the certified path and the lawnmower flown as `auvplan simulate` flies them.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::run_auvplan;

const std::string kMission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json";

std::string output_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("auvplan-plan-test-" + name)).string();
}

}  // namespace

TEST_CASE("plan --simulate N: the same runs as simulate --runs N, in the summary and beside the certificate") {
  const std::string dir = output_dir("simulate");
  const auto r = run_auvplan({"plan", kMission, "-o", dir, "--simulate", "4", "--time-limit", "60", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  REQUIRE(summary.contains("simulated_coverage"));
  const auto& simulated = summary["simulated_coverage"];
  CHECK(simulated["runs"] == 4);
  CHECK(simulated["runs_completed"] == 4);
  CHECK(simulated["stopped_by"] == "none");
  const auto s = run_auvplan({"simulate", kMission, "--runs", "4", "--seed", "1", "--json"});
  REQUIRE(s.exit_code == 0);
  const auto reference = nlohmann::json::parse(s.out)["paths"];
  for (const char* path : {"planned", "lawnmower"}) {
    CAPTURE(path);
    const auto& got = simulated["paths"][path];
    CHECK(got["coverage_mean"].get<double>() == doctest::Approx(reference[path]["coverage_mean"].get<double>()));
    CHECK(got["runs_full"] == reference[path]["runs_full"]);
    CHECK(got["operation_time_mean_s"].get<double>() ==
          doctest::Approx(reference[path]["operation_time_mean_s"].get<double>()));
    CHECK(got["coverage_mean"].get<double>() > 90.0);
    CHECK(got["coverage_mean"].get<double>() <= 100.0);
  }
  std::ifstream in(dir + "/certificate.json");
  const auto certificate = nlohmann::json::parse(in);
  CHECK(certificate["verdict"] == "certified");  // the runs are evidence beside the verdict, not part of it
  CHECK(certificate["simulated_coverage"]["paths"] == simulated["paths"]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan without --simulate flies nothing; a negative count is bad input") {
  const std::string dir = output_dir("plain");
  const auto r = run_auvplan({"plan", kMission, "-o", dir, "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(nlohmann::json::parse(r.out).contains("simulated_coverage"));
  std::filesystem::remove_all(dir);
  const auto bad = run_auvplan({"plan", kMission, "-o", dir, "--simulate", "-1"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--simulate") != std::string::npos);
}
