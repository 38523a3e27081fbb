// auvplan under mpirun (planner/cli/mpi_ranks.cpp): 2 ranks give the single process's JSON apart from the timings,
// for simulate and for the coverage-requirement check. Registered only when auvplan is built with MPI.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::ProgramResult;

// Open MPI refuses to run as root (CI and the developers' machines) unless told so; 2 ranks may exceed the free
// cores; hwloc's GL probe would try X displays (TCP ports 6000+, where other tests' servers may listen). In the asan
// build LeakSanitizer is off for these runs only: Open MPI keeps allocations past MPI_Finalize in components it has
// unloaded by then (reported from "<unknown module>", which no suppression can name). auvplan's own code is checked
// for leaks by every other test; ASan's and UBSan's other checks stay on here.
const std::vector<std::string> kMpiEnvironment{
    "OMPI_ALLOW_RUN_AS_ROOT=1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
    "OMPI_MCA_rmaps_base_oversubscribe=1",
    "HWLOC_COMPONENTS=-gl",
#ifdef AUVPLAN_SANITIZED
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1",
#endif
};

ProgramResult run_mpi(int ranks, const std::vector<std::string>& arguments) {
  std::vector<std::string> command{AUVPLAN_MPIEXEC, "-np", std::to_string(ranks), AUVPLAN_PROGRAM};
  command.insert(command.end(), arguments.begin(), arguments.end());
  return auvplan::cli_test::run_program(command, kMpiEnvironment);
}

// The JSON without what measures time or memory (wall_s, time_s, peak_rss_mib, accounted_mib).
nlohmann::json without_timings(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (const char* key : {"wall_s", "time_s", "peak_rss_mib", "accounted_mib"}) j.erase(key);
  if (j.contains("lane_plan"))  // each layout's Task Planner call is timed
    for (auto& layout : j["lane_plan"]["layouts"]) layout.erase("time_s");
  return j;
}

std::string example(const std::string& name) {
  return std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/" + name;
}

}  // namespace

TEST_CASE("mpirun -np 2 auvplan simulate gives the single process's JSON, apart from the timings") {
  const std::vector<std::string> args{"simulate", example("coverage-600x350.json"), "--runs", "6", "--threads", "1",
                                      "--json"};
  const ProgramResult alone = auvplan::cli_test::run_auvplan(args);
  REQUIRE(alone.exit_code == 0);
  const ProgramResult spread = run_mpi(2, args);
  INFO(spread.err);
  REQUIRE(spread.exit_code == 0);
  CHECK(without_timings(spread.out) == without_timings(alone.out));
  CHECK(without_timings(spread.out)["runs_completed"] == 6);
  // Rank 0 alone prints: one JSON document, and the cost of the exchange on stderr.
  CHECK(spread.err.find("auvplan: 2 ranks: runs") != std::string::npos);
}

TEST_CASE("mpirun -np 2: the coverage-requirement check and its claim are the single process's") {
  // The requirement without its time bound, so that the certified candidates are flown (every one is planned above
  // the example's 3062 s).
  std::ifstream in(example("coverage-600x350-requirement.json"));
  nlohmann::json mission = nlohmann::json::parse(in);
  mission["coverage_requirement"].erase("max_operation_time_s");
  const std::vector<std::string> args{"simulate",
                                      auvplan::cli_test::temporary_file("requirement-unbounded.json", mission.dump()),
                                      "--runs",
                                      "2",
                                      "--threads",
                                      "1",
                                      // The lane model's layouts must each finish their proof in both runs (the
                                      // list of layouts tried is compared): at the default 4 s its calls got too
                                      // little time under the sanitizers with two ranks on two cores.
                                      "--planning-time",
                                      "16",
                                      "--target-failure-rate",
                                      "0.001",
                                      "--json"};
  const ProgramResult alone = auvplan::cli_test::run_auvplan(args);
  REQUIRE(alone.exit_code == 0);
  const ProgramResult spread = run_mpi(2, args);
  INFO(spread.err);
  REQUIRE(spread.exit_code == 0);
  const nlohmann::json j = without_timings(spread.out);
  CHECK(j == without_timings(alone.out));
  CHECK_FALSE(j["coverage_requirement"]["candidates"].empty());
  CHECK(j["coverage_requirement"]["statistical_claim"]["runs_needed"] == 2995);
  CHECK(j["statistical_claim"]["runs_needed"] == 2995);
}

TEST_CASE("mpirun -np 2 auvplan campaign writes the single process's tables, byte for byte") {
  namespace fs = std::filesystem;
  const fs::path scratch = fs::path(auvplan::cli_test::temporary_file("campaign.marker", "")).parent_path();
  const std::string campaign = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/campaigns/small.json";
  const std::string alone_dir = (scratch / "campaign-alone").string(), spread_dir = (scratch / "campaign-mpi").string();
  fs::remove_all(alone_dir);
  fs::remove_all(spread_dir);
  const ProgramResult alone = auvplan::cli_test::run_auvplan({"campaign", campaign, "-o", alone_dir, "--threads", "1"});
  REQUIRE(alone.exit_code == 0);
  // The ranks fly the single process's plans (the campaign's plan cache): planning is cut by the campaign's 2 s
  // limit, which a slow build (asan) reaches at different points in two runs, and what is compared here is how the
  // runs are spread, not what the planner finds in 2 s.
  fs::create_directories(spread_dir);
  for (const char* cache : {"plans", "missions"}) {
    fs::copy(fs::path(alone_dir) / cache, fs::path(spread_dir) / cache, fs::copy_options::recursive);
  }
  const ProgramResult spread = run_mpi(2, {"campaign", campaign, "-o", spread_dir, "--threads", "1", "--json"});
  INFO(spread.err);
  REQUIRE(spread.exit_code == 0);
  CHECK(nlohmann::json::parse(spread.out)["cells_flown"] == 8);
  for (const char* name : {"campaign.csv", "campaign.json", "campaign.svg"}) {
    CAPTURE(name);
    const std::string table = auvplan::cli_test::slurp(alone_dir + "/" + name);
    CHECK(!table.empty());
    CHECK(auvplan::cli_test::slurp(spread_dir + "/" + name) == table);
  }
  // Rank 0 alone shows the progress: each cell once.
  CHECK(spread.err.find("campaign: [8/8]") != std::string::npos);
  CHECK(spread.err.find("campaign: [8/8]") == spread.err.rfind("campaign: [8/8]"));
}
