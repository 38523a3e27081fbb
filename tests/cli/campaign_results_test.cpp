// A campaign's results (planner/cli/campaign_results.hpp): a row's line reads back equal, a results file cut by a
// kill is repaired to its whole lines, and the tables follow the cells' order whatever the order of the file.
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "planner/cli/campaign_results.hpp"
#include "tests/cli/run_program.hpp"

namespace {

using namespace auvplan::cli;

CellRow row(const std::string& key, double coverage) {
  CellRow r;
  r.key = key;
  r.mission = "m";
  r.navigation_grade = "fog_ins_dvl";
  r.current = "0.1,0";
  r.noise_scale = 1.5;
  r.seed = 7;
  r.runs = 20;
  r.planned = true;
  r.planned_time_s = 1234.5678901234567;
  r.coverage_mean = coverage;
  r.coverage_min = 0.1 + 0.2;  // a double whose shortest form is long
  r.coverage_mean_stderr = 1.0 / 3.0;
  r.runs_full = 19;
  r.runs_full_low = 75.1;
  r.runs_full_high = 99.87;
  r.runs_not_full_upper95 = 21.6;
  r.operation_time_mean_s = 1300.25;
  r.wall_s = 0.5;
  return r;
}

CellRow unplanned(const std::string& key, const std::string& why) {
  CellRow r;
  r.key = key;
  r.mission = "m";
  r.runs = 5;
  r.explanation = why;
  return r;
}

std::vector<CampaignCell> cells(std::initializer_list<const char*> keys) {
  std::vector<CampaignCell> out;
  for (const char* k : keys) out.push_back({0, 1.0, 1, 1, k});
  return out;
}

}  // namespace

TEST_CASE("a row's line reads back bit for bit; a cut line reads as nothing") {
  const CellRow r = row("a|b", 99.123456789012345);
  const std::string line = row_line(r);
  CHECK(line.back() == '\n');
  CHECK(parse_row_line(line) == r);
  CHECK(!parse_row_line(line.substr(0, line.size() / 2)));
  const CellRow none = unplanned("c", "no plan: the area is not covered");
  CHECK(parse_row_line(row_line(none)) == none);
}

TEST_CASE("the results file: appended rows read back, a cut last line is dropped and cut from the file") {
  const std::string path = auvplan::cli_test::temporary_file("results.jsonl", "");
  append_result(path, row("k1", 99.0));
  append_result(path, row("k2", 98.0));
  const std::string whole = auvplan::cli_test::slurp(path);
  append_result(path, row("k3", 97.0));
  const std::string three = auvplan::cli_test::slurp(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << three.substr(0, whole.size() + 25);  // k3 cut
  const auto rows = read_and_repair_results(path);
  REQUIRE(rows.size() == 2);
  CHECK(rows.at("k2") == row("k2", 98.0));
  CHECK(auvplan::cli_test::slurp(path) == whole);  // appending continues after k2's line
  append_result(path, row("k3", 97.0));
  CHECK(auvplan::cli_test::slurp(path) == three);
}

TEST_CASE("the tables follow the cells' order, not the file's, and hold no wall time") {
  std::map<std::string, CellRow> rows{{"b", row("b", 98.0)}, {"a", row("a", 99.5)}};
  rows["b"].wall_s = 777.0;
  const auto ordered = ordered_rows(cells({"a", "x", "b"}), rows);
  REQUIRE(ordered.size() == 2);
  CHECK(ordered[0].key == "a");
  const std::string csv = table_csv(ordered);
  CHECK(csv.find("mission,navigation_grade,current,noise_scale,seed,runs,planned,planned_time_s,") == 0);
  CHECK(csv.find("\nm,fog_ins_dvl,\"0.1,0\",1.5,7,20,yes,1234.6,99.5000,0.3000,0.3333,19,75.100,99.870,21.600,"
                 "1300.2,\n") != std::string::npos);
  CHECK(csv.find("777") == std::string::npos);
  const std::string json = table_json(ordered);
  CHECK(json.find("wall_s") == std::string::npos);
  CHECK(json.find("\"coverage_mean\": 99.5") != std::string::npos);
  CHECK(table_csv({unplanned("n", "no plan: x, y")}).find("\nm,,,1.0,1,5,no,,,,,,,,,,\"no plan: x, y\"\n") !=
        std::string::npos);
}
