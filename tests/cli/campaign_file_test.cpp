// The campaign file (planner/cli/campaign_file.hpp): defaults, resolved mission paths, and every bad field an
// InputError naming the file and the JSON pointer.
#include <doctest/doctest.h>

#include <string>

#include "model/error.hpp"
#include "planner/cli/campaign_file.hpp"

namespace {

using auvplan::cli::parse_campaign;

const std::string kSource = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/campaigns/test.json";

// The error message of parsing `text`, "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_campaign(text, kSource);
  } catch (const auvplan::model::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a campaign file: missions resolved against its directory, the variations' defaults") {
  const auto c = parse_campaign(R"({"missions": ["../thesis-12.5m-gps.json"]})", kSource);
  REQUIRE(c.missions.size() == 1);
  CHECK(c.missions[0] == std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json");
  CHECK(c.navigation_grades == std::vector<std::string>{""});
  REQUIRE(c.currents.size() == 1);
  CHECK(c.currents[0].label == "mission");
  CHECK(!c.currents[0].current);
  CHECK(c.noise_scales == std::vector<double>{1.0});
  CHECK(c.seeds == std::vector<std::uint64_t>{1});
  CHECK(c.runs == std::vector<int>{100});
  CHECK(c.planning_time_s == 4.0);
}

TEST_CASE("a campaign file's variations are read as given") {
  const auto c = parse_campaign(R"({"missions": ["../thesis-12.5m-gps.json"], "planning_time_s": 1.5,
      "variations": {"navigation_grades": ["fog_ins_dvl", "mems_ahrs_no_dvl"], "noise_scales": [0.5, 2],
                     "currents": [{"east_mps": 0.2}, {"north_mps": -0.1, "variation_sigma_mps": 0.05}],
                     "seeds": [1, 1001], "runs": [10, 200]}})",
                                kSource);
  CHECK(c.navigation_grades == std::vector<std::string>{"fog_ins_dvl", "mems_ahrs_no_dvl"});
  CHECK(c.noise_scales == std::vector<double>{0.5, 2.0});
  REQUIRE(c.currents.size() == 2);
  CHECK(c.currents[0].label == "0.2,0");
  CHECK(c.currents[0].current->east_mps == 0.2);
  CHECK(c.currents[1].label == "0,-0.1~0.05");
  CHECK(c.currents[1].current->variation_time_constant_s == 600.0);
  CHECK(c.seeds == std::vector<std::uint64_t>{1, 1001});
  CHECK(c.runs == std::vector<int>{10, 200});
  CHECK(c.planning_time_s == 1.5);
}

TEST_CASE("every bad field of a campaign file names the file and the JSON pointer") {
  const std::string m = R"("missions": ["../thesis-12.5m-gps.json"])";
  const auto has = [](const std::string& message, const std::string& part) {
    CAPTURE(message);
    CHECK(message.find(part) != std::string::npos);
  };
  has(error_of("{"), kSource + ": not valid JSON");
  has(error_of("[]"), kSource + ": /: expected an object");
  has(error_of("{}"), kSource + ": /missions: expected a non-empty array (missing)");
  has(error_of(R"({"missions": []})"), "/missions: expected a non-empty array");
  has(error_of(R"({"missions": ["nowhere.json"]})"), "/missions/0: no mission file");
  has(error_of(R"({"missions": [3]})"), "/missions/0: expected a mission file name, got number 3");
  has(error_of(R"({"missions": ["../thesis-12.5m-gps.json", "../thesis-12.5m-gps.json"]})"),
      "/missions/1: this value is listed twice");
  has(error_of("{" + m + R"(, "variations": {"navigation_grades": ["gold"]}})"),
      "/variations/navigation_grades/0: expected one of \"mems_ahrs_dvl\"");
  has(error_of("{" + m + R"(, "variations": {"noise_scales": [1, -1]}})"), "/variations/noise_scales/1: expected");
  has(error_of("{" + m + R"(, "variations": {"noise_scales": ["x"]}})"),
      "/variations/noise_scales/0: expected a number, got string \"x\"");
  has(error_of("{" + m + R"(, "variations": {"runs": [0]}})"), "/variations/runs/0: expected a run count");
  has(error_of("{" + m + R"(, "variations": {"runs": [2.5]}})"), "/variations/runs/0: expected a run count");
  has(error_of("{" + m + R"(, "variations": {"seeds": [-1]}})"), "/variations/seeds/0: expected a seed");
  has(error_of("{" + m + R"(, "variations": {"currents": [{"east": 1}]}})"), "/variations/currents/0/east");
  has(error_of("{" + m + R"(, "variations": {"currents": [{"variation_sigma_mps": -1}]}})"),
      "/variations/currents/0/variation_sigma_mps");
  has(error_of("{" + m + R"(, "variations": {"grades": []}})"), "/variations/grades");
  has(error_of("{" + m + R"(, "variations": []})"), "/variations: expected an object");
  has(error_of("{" + m + R"(, "planning_time_s": 0})"), "/planning_time_s");
  has(error_of("{" + m + R"(, "runs": 3})"), "/runs");
}
