// auvplan generate: every example's problem is solved and its plan validated (issue 21: the problems of every
// mission with a data hand-over were unsolvable), and generate itself says so when a problem it wrote is not.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::temporary_file;
using nlohmann::json;

const std::string kExamples = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples";

std::string output_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("auvplan-generate-test-" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json example(const std::string& name) {
  return json::parse(slurp(kExamples + "/" + name));
}

}  // namespace

TEST_CASE("every example's generated problem is solved by auvplan solve and its plan validated") {
  int examples = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    ++examples;
    const std::string stem = entry.path().stem().string();
    CAPTURE(stem);
    const std::string dir = output_dir(stem);
    const auto g = run_auvplan({"generate", entry.path().string(), "-o", dir, "--json"});
    CAPTURE(g.err);
    REQUIRE(g.exit_code == 0);
    CHECK(g.err.empty());  // neither an error nor an undecided check's warning
    const json summary = json::parse(g.out);
    CHECK(summary["domain"] == "repaired");  // no example sets generator.domain
    const json& check = summary["check"];
    CHECK(check["result"] == "solvable");
    CHECK(check["validated"] == true);
    CHECK(check["plan_steps"].get<int>() >= 2);  // a move and a survey at least (a plan need not fly every leg laid)
    CHECK(check["cost"].get<double>() > 0.0);
    CHECK(json::parse(slurp(dir + "/summary.json"))["check"] == check);
    // The domain written is the default variant's.
    const auto domain = auvplan::model::read_domain(slurp(dir + "/domain.pddl"), "domain.pddl");
    CHECK(domain == auvplan::model::survey_domain(
                        auvplan::model::SurveyDomainOptions{.deadlock_free_repaired = true}.with_navigation_model()));

    // Independently of generate's own check: the planner of `solve` and the validator of `validate`.
    const std::string plan = dir + "/plan.pddl";
    const auto s = run_auvplan(
        {"solve", dir + "/domain.pddl", dir + "/problem.pddl", "--time-limit", "60", "--plan", plan, "--json"});
    CAPTURE(s.err);
    REQUIRE(s.exit_code == 0);
    const json solved = json::parse(s.out);
    REQUIRE(solved["status"] == "solved");
    const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", plan, "--json"});
    CAPTURE(v.out);
    REQUIRE(v.exit_code == 0);
    CHECK(json::parse(v.out)["valid"] == true);
    if (solved["optimal"] == true && check["optimal"] == true)
      CHECK(check["cost"].get<double>() == doctest::Approx(solved["cost"].get<double>()).epsilon(1e-9));
    std::filesystem::remove_all(dir);
  }
  CHECK(examples == 19);
}

TEST_CASE("the three hand-over examples' optimal costs, as generated") {
  // Issue 21's missions: unsolvable before, under has_survey. The costs are the planner's proven optima of the
  // repaired domain, equal to the original domain's (the loss check's "same optimal cost").
  for (const auto& example : {std::pair{"comm-area.json", 2031.702}, std::pair{"comm-area-threshold.json", 2440.365333},
                              std::pair{"combined-fig-6-4.json", 1908.436667}}) {
    // Not a structured binding: clang 14 (the sanitizer build) rejects one in CAPTURE's lambda.
    const std::string name = example.first;
    const double cost = example.second;
    CAPTURE(name);
    const std::string dir = output_dir(std::string("cost-") + name);
    // A longer limit than the default 2 s: the optimality proof must not depend on the build or the load.
    const auto g = run_auvplan({"generate", kExamples + "/" + name, "-o", dir, "--json", "--check-limit", "30"});
    REQUIRE(g.exit_code == 0);
    const json check = json::parse(g.out)["check"];
    REQUIRE(check["result"] == "solvable");
    CHECK(check["optimal"] == true);
    CHECK(check["cost"].get<double>() == doctest::Approx(cost).epsilon(1e-6));
    std::filesystem::remove_all(dir);
  }
}

TEST_CASE("generate on a mission whose problem is unsolvable (has_survey with a hand-over) says so and exits 1") {
  json m = example("combined-fig-6-4.json");
  m["generator"]["domain"] = "has_survey";
  const std::string mission = temporary_file("has-survey-combined.json", m.dump());
  const std::string dir = output_dir("has-survey");
  // Exhausting the space takes 0.17 s in the release build; the limit keeps the proof out of reach of the load and
  // of the sanitizer build's slowdown.
  const std::string limit = "30";
  const auto g = run_auvplan({"generate", mission, "-o", dir, "--json", "--check-limit", limit});
  CAPTURE(g.err);
  CHECK(g.exit_code == 1);
  CHECK(g.err.find(mission + ": the generated problem") == 0);
  CHECK(g.err.find("is unsolvable") != std::string::npos);
  CHECK(g.err.find("has_survey domain forbids the final transit") != std::string::npos);
  const json summary = json::parse(g.out);
  CHECK(summary["domain"] == "has_survey");
  CHECK(summary["check"]["result"] == "unsolvable");
  CHECK_FALSE(summary["check"].contains("cost"));
  // The files are written, to inspect; summary.json records the check.
  CHECK(std::filesystem::exists(dir + "/problem.pddl"));
  CHECK(json::parse(slurp(dir + "/summary.json"))["check"]["result"] == "unsolvable");
  // Without --json the message is the same and the exit code too.
  const auto text = run_auvplan({"generate", mission, "-o", dir, "--check-limit", limit});
  CHECK(text.exit_code == 1);
  CHECK(text.err.find(mission + ": the generated problem") == 0);
  CHECK(text.err.find("is unsolvable") != std::string::npos);
  // The older key means the same, and --check-limit 0 skips the check (exit 0).
  m["generator"].erase("domain");
  m["generator"]["deadlock_free"] = true;
  const std::string old = temporary_file("deadlock-free-combined.json", m.dump());
  const auto o = run_auvplan({"generate", old, "-o", dir, "--json", "--check-limit", limit});
  CHECK(o.exit_code == 1);
  CHECK(json::parse(o.out)["domain"] == "has_survey");
  const auto skipped = run_auvplan({"generate", old, "-o", dir, "--json", "--check-limit", "0"});
  CHECK(skipped.exit_code == 0);
  CHECK(skipped.err.empty());
  CHECK(json::parse(skipped.out)["check"]["result"] == "skipped");
  // The original domain (appendix B) solves it, at the repaired domain's cost.
  m["generator"]["deadlock_free"] = false;
  const std::string original = temporary_file("original-combined.json", m.dump());
  const auto s = run_auvplan({"generate", original, "-o", dir, "--json", "--check-limit", limit});
  CHECK(s.exit_code == 0);
  CHECK(json::parse(s.out)["domain"] == "original");
  CHECK(json::parse(s.out)["check"]["cost"].get<double>() == doctest::Approx(1908.436667).epsilon(1e-6));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a check that ends undecided within --check-limit is a warning, not an error") {
  // has_survey on combined-fig-6-4 needs ~49000 expansions (0.17 s in the release build) to exhaust its space; the
  // search gets at least 0.05 s, so a tiny limit leaves it undecided in both builds.
  json m = example("combined-fig-6-4.json");
  m["generator"]["domain"] = "has_survey";
  const std::string mission = temporary_file("undecided-combined.json", m.dump());
  const std::string dir = output_dir("undecided");
  const auto g = run_auvplan({"generate", mission, "-o", dir, "--json", "--check-limit", "0.001"});
  CHECK(g.exit_code == 0);
  CHECK(g.err.find("warning: " + mission + ": the generated problem was neither solved nor proven unsolvable") == 0);
  const json check = json::parse(g.out)["check"];
  CHECK(check["result"] == "undecided");
  CHECK(check["limit_s"] == 0.001);
  CHECK(check["reason"].get<std::string>().find("no plan within the budget") == 0);
  CHECK(run_auvplan({"generate", mission, "-o", dir, "--check-limit", "-1"}).exit_code == 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan's initial problem and domain are generate's, byte for byte (one code path)") {
  const std::string mission = kExamples + "/combined-fig-6-4.json";  // a hand-over: plan added a spare leg before
  const std::string gen = output_dir("same-generate"), plan = output_dir("same-plan");
  REQUIRE(run_auvplan({"generate", mission, "-o", gen}).exit_code == 0);
  const auto p = run_auvplan({"plan", mission, "-o", plan, "--time-limit", "4", "--json"});
  CAPTURE(p.err);
  REQUIRE(p.exit_code == 0);
  CHECK(slurp(plan + "/initial_problem.pddl") == slurp(gen + "/problem.pddl"));
  CHECK(slurp(plan + "/domain.pddl") == slurp(gen + "/domain.pddl"));
  std::filesystem::remove_all(gen);
  std::filesystem::remove_all(plan);
}

TEST_CASE("generate --lanes writes the lane model's domain and problem; solve and validate take them as PDDL") {
  const std::string dir = output_dir("lanes");
  const std::string mission = kExamples + "/coverage-600x350-requirement.json";
  const auto g = run_auvplan(
      {"generate", mission, "-o", dir, "--json", "--lanes", "--lane-split", "parallel", "--lane-extra-legs", "1"});
  CAPTURE(g.err);
  REQUIRE(g.exit_code == 0);
  const json summary = json::parse(g.out);
  CHECK(summary["legs"] == 5);
  CHECK(summary["connections"]["transit"] == 5);  // the way in and the four turns, no other move
  CHECK(summary["check"]["result"] == "solvable");
  CHECK(summary["check"]["cost"].get<double>() == doctest::Approx(4238.04));
  const auto domain = auvplan::model::read_domain(slurp(dir + "/domain.pddl"), "domain.pddl");
  CHECK(domain == auvplan::model::survey_domain(
                      auvplan::model::SurveyDomainOptions{.deadlock_free_repaired = true}.with_lanes()));
  const std::string plan = dir + "/plan.pddl";
  const auto s =
      run_auvplan({"solve", dir + "/domain.pddl", dir + "/problem.pddl", "--optimal", "--plan", plan, "--json"});
  REQUIRE(s.exit_code == 0);
  CHECK(json::parse(s.out)["cost"].get<double>() == doctest::Approx(4238.04));
  CHECK(slurp(plan).find("survey_fix_mid") != std::string::npos);
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", plan, "--json"});
  REQUIRE(v.exit_code == 0);
  CHECK(json::parse(v.out)["valid"] == true);

  // Four legs leave 10 m per gap: proven unsolvable, exit 1 with the reason.
  const auto four = run_auvplan({"generate", mission, "-o", dir, "--lanes"});
  CHECK(four.exit_code == 1);
  CHECK(four.err.find("unsolvable") != std::string::npos);
  const auto bad = run_auvplan({"generate", mission, "-o", dir, "--lanes", "--lane-split", "tilted"});
  CHECK(bad.exit_code != 0);
  CHECK(bad.err.find("--lane-split") != std::string::npos);
  std::filesystem::remove_all(dir);
}
