// The lane model's plan as a coverage candidate (planner/cli/lane_candidate.cpp): added where the lane model covers
// the mission, refused with the reason where it does not, and written as PDDL that another program validates.
#include "planner/cli/lane_candidate.hpp"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "tests/cli/run_program.hpp"
#include "tests/cli/small_mission.hpp"

namespace auvplan::cli {
namespace {

// The small mission with its legs along the 350 m edge.
nlohmann::json small_mission_json() {
  nlohmann::json j = cli_test::small_mission_json();
  j["generator"] = {{"legs_along", "longest_edge"}};
  return j;
}

struct Candidate {
  std::vector<CertifiedPath> certified;
  std::vector<CandidateNotApplicable> skipped;
  std::optional<system::LanePlan> lanes;
};

Candidate lane_candidate(const nlohmann::json& mission, double time_limit_s = 2.0) {
  Candidate c;
  c.lanes =
      add_lane_candidate(generator::parse_mission(mission.dump(), "small.json"), time_limit_s, c.certified, c.skipped);
  return c;
}

TEST_CASE("the lane plan is a certified candidate where the lane model covers the mission") {
  const auto [certified, skipped, lanes] = lane_candidate(small_mission_json());
  REQUIRE(lanes);
  CHECK(skipped.empty());
  REQUIRE(certified.size() == 1);
  CHECK(certified[0].name == "lane_plan");
  CHECK(certified[0].basis == kLanePlanBasis);
  CHECK(certified[0].path.duration_s() == lanes->path.path.duration_s());
  // 5 legs along the 350 m edge, a GPS fix in each of the 4 turns, none in the middle of a leg (at 0.05 per m a fix
  // there does not pay: docs/benchmarks.md, "The lane model"): 1921.45 s.
  CHECK(lanes->cost == doctest::Approx(1921.45).epsilon(1e-6));
  CHECK(lanes->fixes_in_turns == 4);
  CHECK(lanes->fixes_mid_leg == 0);
  const nlohmann::json j = lane_plan_json(*lanes);
  CHECK(j["legs"] == 5);
  CHECK(j["cost"].get<double>() == doctest::Approx(lanes->cost));
  CHECK(j["layouts"].size() == lanes->tried.size());
  CHECK(j["layouts"][lanes->chosen]["status"] == "solved");
  CHECK(j["plan"].size() == lanes->steps.size());
  CHECK(j["lane_geometry"]["holds"] == true);
  CHECK(j["lane_geometry"]["overlaps_checked"] == 18);
}

TEST_CASE("a mission the lane model does not cover: the lane plan is not applicable, with the reason") {
  nlohmann::json j = small_mission_json();
  j["generator"]["decomposition"] = "cells";
  const auto [certified, skipped, lanes] = lane_candidate(j, 1.0);
  CHECK_FALSE(lanes);
  CHECK(certified.empty());
  REQUIRE(skipped.size() == 1);
  CHECK(skipped[0].name == "lane_plan");
  CHECK(skipped[0].reason.find("the lane model does not cover the mission: ") == 0);
  CHECK(skipped[0].reason.find("/generator/decomposition") != std::string::npos);
}

TEST_CASE("the selected lane plan's files: validated from the text, and by `auvplan validate` too") {
  const auto lanes = lane_candidate(small_mission_json()).lanes;
  REQUIRE(lanes);
  const LanePlanFiles files = lane_plan_files(*lanes);
  CHECK(files.valid);
  CHECK(files.validation.find("valid, metric = ") == 0);
  CHECK(std::stod(files.validation.substr(16)) == doctest::Approx(lanes->cost).epsilon(1e-6));
  CHECK(files.domain.find("survey_fix_mid") != std::string::npos);  // the lane model's domain, not the thesis's
  const std::string domain = cli_test::temporary_file("lane-candidate-domain.pddl", files.domain);
  const std::string problem = cli_test::temporary_file("lane-candidate-problem.pddl", files.problem);
  const std::string plan = cli_test::temporary_file("lane-candidate-plan.pddl", files.plan);
  const auto r = cli_test::run_auvplan({"validate", domain, problem, plan});
  CAPTURE(r.err);
  CHECK(r.exit_code == 0);
  // The same files with the plan's last step dropped: the far edge or the last lane is left open.
  const std::string cut = files.plan.substr(0, files.plan.rfind('(', files.plan.size() - 2));
  const auto rejected =
      cli_test::run_auvplan({"validate", domain, problem, cli_test::temporary_file("lane-candidate-cut.pddl", cut)});
  CHECK(rejected.exit_code == 1);
}

}  // namespace
}  // namespace auvplan::cli
