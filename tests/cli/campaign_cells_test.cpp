// A campaign's mission variants and cells (planner/cli/campaign_cells.hpp): their canonical order, keys and the
// variant's mission text.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "model/error.hpp"
#include "planner/cli/campaign_cells.hpp"

namespace {

using namespace auvplan::cli;

const std::string kSource = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/campaigns/test.json";

Campaign two_by_two() {
  return parse_campaign(R"({"missions": ["../thesis-12.5m-gps.json", "../coverage-600x350-requirement.json"],
      "variations": {"navigation_grades": ["mems_ahrs_dvl", "fog_ins_dvl"], "currents": [{"east_mps": 0.1}],
                     "noise_scales": [1, 1.5], "runs": [3]}})",
                        kSource);
}

}  // namespace

TEST_CASE("variants are mission x grade x current, cells variant x noise x seed x runs, missions first") {
  const Campaign c = two_by_two();
  const auto variants = variants_of(c);
  REQUIRE(variants.size() == 4);
  CHECK(variants[0].id == "thesis-12.5m-gps.mems_ahrs_dvl.c0");
  CHECK(variants[1].id == "thesis-12.5m-gps.fog_ins_dvl.c0");
  CHECK(variants[2].mission_name == "coverage-600x350-requirement");
  const auto cells = cells_of(c, variants);
  REQUIRE(cells.size() == 8);
  CHECK(cells[0].key == "thesis-12.5m-gps|mems_ahrs_dvl|0.1,0|1|1|3");
  CHECK(cells[1].key == "thesis-12.5m-gps|mems_ahrs_dvl|0.1,0|1.5|1|3");
  CHECK(cells[2].variant == 1);
  CHECK(cells[7].key == "coverage-600x350-requirement|fog_ins_dvl|0.1,0|1.5|1|3");
}

TEST_CASE("a variant's mission: the grade and the current set, the coverage requirement dropped") {
  const Campaign c = two_by_two();
  const auto variants = variants_of(c);
  const auto j = nlohmann::json::parse(variant_mission_text(c, variants[3]));
  CHECK(j["vehicle"]["navigation_grade"] == "fog_ins_dvl");
  CHECK(j["current"]["east_mps"] == 0.1);
  CHECK(j["current"]["north_mps"] == 0.0);
  CHECK(!j.contains("coverage_requirement"));
  CHECK(j["area"]["depth_m"] == 20);  // the rest as in the mission file
  // The mission's own vehicle and current: unchanged.
  const Campaign own = parse_campaign(R"({"missions": ["../thesis-12.5m-gps.json"]})", kSource);
  const auto k = nlohmann::json::parse(variant_mission_text(own, variants_of(own)[0]));
  CHECK(!k["vehicle"].contains("navigation_grade"));
  CHECK(!k.contains("current"));
  CHECK(variants_of(own)[0].id == "thesis-12.5m-gps.mission.c0");
}

TEST_CASE("two missions of one name are refused: the tables name missions by their stem") {
  Campaign c = parse_campaign(R"({"missions": ["../thesis-12.5m-gps.json"]})", kSource);
  c.missions.push_back(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/./other/thesis-12.5m-gps.json");
  CHECK_THROWS_WITH_AS(variants_of(c), doctest::Contains("/missions/1: a second mission named thesis-12.5m-gps"),
                       auvplan::model::InputError);
}
