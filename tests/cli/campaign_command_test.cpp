// auvplan campaign (planner/cli/campaign_command.cpp) on docs/examples/campaigns/small.json: 2 missions x 2 grades x
// 2 noise scales x 4 runs. A cell's numbers are `simulate`'s on the variant; a campaign cut mid-line and started
// again flies only what is missing, plans nothing again, and writes the same bytes.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/confidence.hpp"
#include "tests/cli/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::slurp;

const std::string kSmall = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/campaigns/small.json";

std::string fresh_directory(const std::string& name) {
  const fs::path dir = fs::path(auvplan::cli_test::temporary_file(name + ".marker", "")).parent_path() / name;
  fs::remove_all(dir);
  return dir.string();
}

nlohmann::json run_campaign(const std::string& dir) {
  const auto r = run_auvplan({"campaign", kSmall, "-o", dir, "--threads", "2", "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("campaign: the small example's 8 cells, in order, each with its exact bounds; a cell is simulate's") {
  const std::string dir = fresh_directory("campaign-small");
  const auto summary = run_campaign(dir);
  CHECK(summary["cells"] == 8);
  CHECK(summary["cells_flown"] == 8);
  CHECK(summary["plans_made"] == 4);  // 2 missions x 2 grades; the noise scales fly the same plans
  const auto table = nlohmann::json::parse(slurp(dir + "/campaign.json"))["cells"];
  REQUIRE(table.size() == 8);
  const char* order[][3] = {{"thesis-12.5m-gps", "mems_ahrs_dvl", "1"},   {"thesis-12.5m-gps", "mems_ahrs_dvl", "2"},
                            {"thesis-12.5m-gps", "fog_ins_dvl", "1"},     {"thesis-12.5m-gps", "fog_ins_dvl", "2"},
                            {"grade-mems-600x350", "mems_ahrs_dvl", "1"}, {"grade-mems-600x350", "mems_ahrs_dvl", "2"},
                            {"grade-mems-600x350", "fog_ins_dvl", "1"},   {"grade-mems-600x350", "fog_ins_dvl", "2"}};
  for (std::size_t i = 0; i < 8; ++i) {
    const auto& row = table[i];
    CAPTURE(row.dump());
    CHECK(row["mission"] == order[i][0]);
    CHECK(row["navigation_grade"] == order[i][1]);
    CHECK(row["noise_scale"] == std::stod(order[i][2]));
    CHECK(row["runs"] == 4);
    CHECK(row["planned"] == true);
    CHECK(row["coverage_mean"].get<double>() > 99.0);
    CHECK(row["coverage_min"].get<double>() <= row["coverage_mean"].get<double>());
    const int full = row["runs_full"].get<int>();
    CHECK(row["runs_not_full_upper95"].get<double>() == 100.0 * auvplan::sim::clopper_pearson_upper_95(4 - full, 4));
    CHECK(row["runs_full_ci95"][0].get<double>() == 100.0 * auvplan::sim::clopper_pearson_95(full, 4).first);
    // A noise scale flies the variant's one plan.
    if (i % 2 == 1) CHECK(row["planned_time_s"] == table[i - 1]["planned_time_s"]);
  }
  // The thesis's mission gives growth numbers, which the grade does not change: one plan's time for both grades.
  // The 600 x 350 mission's plan is propagated from its grade: the FOG's slower growth needs fewer GPS fixes.
  CHECK(table[0]["planned_time_s"] == table[2]["planned_time_s"]);
  CHECK(table[6]["planned_time_s"].get<double>() < table[4]["planned_time_s"].get<double>() - 500.0);
  CHECK(table[2]["runs_full"] == 4);                               // the FOG at the thesis's lanes: every run full
  CHECK(table[0]["runs_not_full_upper95"].get<double>() >= 52.7);  // 4 of 4 full bound the miss rate by 52.7 % only

  // The cell (thesis, mems, noise x2) is `simulate` of its variant, number for number.
  const auto s =
      run_auvplan({"simulate", dir + "/missions/thesis-12.5m-gps.mems_ahrs_dvl.c0.json", "--noise-scale", "2", "--runs",
                   "4", "--seed", "1", "--planning-time", "2", "--baseline", "none", "--threads", "2", "--json"});
  REQUIRE(s.exit_code == 0);
  const auto planned = nlohmann::json::parse(s.out)["paths"]["planned"];
  for (const char* key : {"coverage_mean", "coverage_min", "coverage_mean_stderr", "runs_full", "runs_full_ci95",
                          "runs_not_full_upper95", "operation_time_mean_s"}) {
    CAPTURE(key);
    CHECK(table[1][key] == planned[key]);
  }
  CHECK(fs::exists(dir + "/campaign.svg"));
  CHECK(slurp(dir + "/campaign.csv").find("thesis-12.5m-gps,fog_ins_dvl,mission,2.0,1,4,yes,") != std::string::npos);
}

TEST_CASE("campaign: cut half-way (the last line half written) and started again: the same tables, no re-planning") {
  const std::string whole = fresh_directory("campaign-whole");
  run_campaign(whole);
  const std::string cut = fresh_directory("campaign-cut");
  fs::copy(whole, cut, fs::copy_options::recursive);
  for (const char* name : {"campaign.csv", "campaign.json", "campaign.svg"}) fs::remove(cut + "/" + name);
  fs::remove(cut + "/plans/grade-mems-600x350.fog_ins_dvl.c0.json");  // killed before planning it
  const std::string results = slurp(cut + "/results.jsonl");
  std::size_t at = 0;
  for (int line = 0; line < 4; ++line) at = results.find('\n', at) + 1;
  std::ofstream(cut + "/results.jsonl", std::ios::binary | std::ios::trunc) << results.substr(0, at + 40);
  const auto resumed = run_campaign(cut);
  CHECK(resumed["cells_resumed"] == 4);
  CHECK(resumed["cells_flown"] == 4);
  CHECK(resumed["plans_made"] == 1);
  for (const char* name : {"campaign.csv", "campaign.json", "campaign.svg"}) {
    CAPTURE(name);
    CHECK(slurp(cut + "/" + name) == slurp(whole + "/" + name));
  }
  // Started again when finished: nothing to fly, the same tables.
  const auto again = run_campaign(cut);
  CHECK(again["cells_flown"] == 0);
  CHECK(again["plans_made"] == 0);
  CHECK(slurp(cut + "/campaign.csv") == slurp(whole + "/campaign.csv"));
}

TEST_CASE("campaign: a bad campaign file is exit 2 with the file and the JSON pointer") {
  const std::string file = auvplan::cli_test::temporary_file(
      "bad-campaign.json", R"({"missions": [")" + std::string(AUVPLAN_SOURCE_DIR) +
                               R"(/docs/examples/thesis-12.5m-gps.json"], "variations": {"noise_scales": [-2]}})");
  const auto r = run_auvplan({"campaign", file, "-o", fresh_directory("campaign-bad")});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(file + ": /variations/noise_scales/0: expected a noise scale >= 0") != std::string::npos);
}

TEST_CASE("campaign: a malformed mission is exit 2 naming the mission file, before anything is flown") {
  const std::string mission = auvplan::cli_test::temporary_file("bad-mission.json", R"({"name": "x"})");
  const std::string file =
      auvplan::cli_test::temporary_file("campaign-bad-mission.json", R"({"missions": [")" + mission + R"("]})");
  const std::string dir = fresh_directory("campaign-bad-mission");
  const auto r = run_auvplan({"campaign", file, "-o", dir});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(mission + ": /") != std::string::npos);
  CHECK(!fs::exists(dir + "/results.jsonl"));
}
