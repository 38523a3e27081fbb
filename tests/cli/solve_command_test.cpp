#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/cli/run_program.hpp"
#include "tests/cli/small_domains.hpp"

using auvplan::cli_test::kHopDomain;
using auvplan::cli_test::kRoadDomain;
using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::slurp;
using auvplan::cli_test::temporary_file;

namespace {

// Roads a-b (1), b-d (5), a-c (2), c-d (2), a-d (10), one way each; the cheapest route a -> d is a-c-d, cost 4.
const char* const kRoadProblem = R"((define (problem to-d)
  (:domain roads)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b d) (road a c) (road c d) (road a d)
         (= (length a b) 1) (= (length b d) 5) (= (length a c) 2) (= (length c d) 2) (= (length a d) 10)
         (= (total-cost) 0))
  (:goal (at d))
  (:metric minimize (total-cost)))
)";

// Fuel 6 with hops x-y (3) and y-z (4): z is reachable in the relaxation (fuel only decreases, 6 >= 4 at the start)
// but not in fact, so only an exhausted search proves it unsolvable.
const char* const kFuelProblem = R"((define (problem short)
  (:domain hops)
  (:objects x y z - place)
  (:init (at x) (link x y) (link y x) (link y z) (= (fuel) 6) (= (cost x y) 3) (= (cost y x) 3) (= (cost y z) 4))
  (:goal (at z)))
)";

}  // namespace

TEST_CASE("auvplan solve finds the cheapest route and proves it optimal") {
  const std::string d = temporary_file("roads-domain.pddl", kRoadDomain);
  const std::string p = temporary_file("roads-problem.pddl", kRoadProblem);
  const auto text = run_auvplan({"solve", d, p});
  CAPTURE(text.out);
  CAPTURE(text.err);
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("; best plan\n(drive a c)\n(drive c d)\n; cost = 4 (2 steps)\n") != std::string::npos);
  CHECK(text.out.find("cost: 4 (proven optimal)") != std::string::npos);
  CHECK(text.out.find("; plan 1 found after ") != std::string::npos);

  const auto r = run_auvplan({"solve", d, p, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["cost"] == 4.0);
  CHECK(j["cost_exact"] == "4");
  CHECK(j["optimal"] == true);
  CHECK(j["plan"] == nlohmann::json::array({"(drive a c)", "(drive c d)"}));
  CHECK(j["expanded"].get<int>() >= 1);
  CHECK(j["generated"].get<int>() >= 2);
  CHECK(j["time_s"].get<double>() >= 0.0);
  // Every improvement is strictly cheaper than the one before, and the last is the best plan.
  const auto& history = j["improvements"];
  REQUIRE(!history.empty());
  for (std::size_t i = 1; i < history.size(); ++i) CHECK(history[i]["cost"] < history[i - 1]["cost"]);
  CHECK(history.back()["cost"] == 4.0);
}

TEST_CASE("auvplan solve --optimal runs A* with an admissible heuristic only") {
  const std::string d = temporary_file("roads-domain.pddl", kRoadDomain);
  const std::string p = temporary_file("roads-problem.pddl", kRoadProblem);
  for (const char* h : {"hmax", "blind"}) {
    CAPTURE(std::string(h));
    const auto r = run_auvplan({"solve", d, p, "--optimal", "--heuristic", h, "--json"});
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["cost"] == 4.0);
    CHECK(j["optimal"] == true);
    CHECK(j["improvements"].back()["cost"] == 4.0);  // goals are recorded when generated, so maybe not the first
  }
  const auto bad = run_auvplan({"solve", d, p, "--optimal", "--heuristic", "hadd"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("admissible") != std::string::npos);
}

TEST_CASE("auvplan solve: unsolvable problems exit 1, bad input exits 2") {
  const std::string d = temporary_file("hops-domain.pddl", kHopDomain);
  const std::string p = temporary_file("hops-problem.pddl", kFuelProblem);
  const auto r = run_auvplan({"solve", d, p, "--json"});
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "unsolvable");
  CHECK(j["plan"].is_null());
  CHECK(j["cost"].is_null());
  CHECK(j["optimal"] == false);
  const auto text = run_auvplan({"solve", d, p});
  CHECK(text.exit_code == 1);
  CHECK(text.out.find("no plan: unsolvable") != std::string::npos);

  const auto unknown = run_auvplan({"solve", d, p, "--heuristic", "nosuch"});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("unknown heuristic 'nosuch'") != std::string::npos);
  CHECK(run_auvplan({"solve", d, p, "--time-limit", "0"}).exit_code == 2);
  CHECK(run_auvplan({"solve", "/nonexistent/d.pddl", p}).exit_code == 2);
}

TEST_CASE("auvplan solve --plan writes a plan the validator accepts") {
  const std::string d = temporary_file("roads-domain.pddl", kRoadDomain);
  const std::string p = temporary_file("roads-problem.pddl", kRoadProblem);
  const std::string plan = temporary_file("roads.plan", "");
  const auto r = run_auvplan({"solve", d, p, "--plan", plan, "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(plan) == "(drive a c)\n(drive c d)\n; cost = 4 (2 steps)\n");
  const auto v = run_auvplan({"validate", d, p, plan, "--json"});
  REQUIRE(v.exit_code == 0);
  const auto j = nlohmann::json::parse(v.out);
  CHECK(j["valid"] == true);
  CHECK(j["cost"] == 4.0);
}

TEST_CASE("auvplan solve on a shared IPC 2023 instance: the plan is valid") {
  const std::string root = std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/counters/";
  const std::string plan = temporary_file("counters1.plan", "");
  const auto r = run_auvplan(
      {"solve", root + "domain.pddl", root + "instances/pfile1.pddl", "--time-limit", "20", "--plan", plan, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  const auto v = run_auvplan({"validate", root + "domain.pddl", root + "instances/pfile1.pddl", plan, "--json"});
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["valid"] == true);
  CHECK(j["cost"] == j["plan"].size());  // no metric: the cost is the plan length
}

TEST_CASE("auvplan solve --json reports the registries' states and bytes per state: packed, not 8 bytes a value") {
  // counters pfile20: no facts, 40 numeric variables (a word and 40 doubles: 336 bytes a state unpacked, with no hash
  // and no table); not solved in 5 s.
  const std::string root = std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/counters/";
  const auto r = run_auvplan({"solve", root + "domain.pddl", root + "instances/pfile20.pddl", "--time-limit", "5",
                              "--memory-limit", "1024", "--json"});
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["status"] == "timeout");
  // Enough states that the per-slot dictionaries' few kilobytes are spread thin (under ASan with the suite beside it:
  // 18,888 in the 5 s once, so the bound is well below what a slow run reaches).
  REQUIRE(j["states"].get<double>() > 5000);
  CHECK(j["bytes_per_state"].get<double>() > 8 + 40);
  CHECK(j["bytes_per_state"].get<double>() < 150);
}

TEST_CASE(
    "auvplan solve on IPC 2023 zenotravel pfile2: its (total-time) metric is the plan length, as the validator's") {
  const std::string root = std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/zenotravel/";
  const std::string plan = temporary_file("zenotravel2.plan", "");
  const auto r = run_auvplan(
      {"solve", root + "domain.pddl", root + "instances/pfile2.pddl", "--time-limit", "20", "--plan", plan, "--json"});
  REQUIRE(r.exit_code == 0);  // exit 3 if the lifted validator disagreed with the planner's cost
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["optimal"] == true);
  CHECK(j["cost"] == 6786.0);  // (+ (* 4 (total-time)) (* 5 (total-fuel-used))) over 6 steps
  CHECK(j["plan"].size() == 6);
  const auto v = run_auvplan({"validate", root + "domain.pddl", root + "instances/pfile2.pddl", plan, "--json"});
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["cost"] == 6786.0);
}

TEST_CASE("auvplan solve on IPC 2023 block-grouping pfile1: a disjunctive goal, no goal action in the plan") {
  const std::string root = std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/block-grouping/";
  const std::string plan = temporary_file("block_grouping1.plan", "");
  const auto r = run_auvplan(
      {"solve", root + "domain.pddl", root + "instances/pfile1.pddl", "--time-limit", "2", "--plan", plan, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["cost"] == j["plan"].size());  // no metric: the plan length, without the goal actions
  for (const auto& step : j["plan"]) CHECK(step.get<std::string>().find("#goal") == std::string::npos);
  const auto v = run_auvplan({"validate", root + "domain.pddl", root + "instances/pfile1.pddl", plan, "--json"});
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["valid"] == true);
}

TEST_CASE("auvplan solve with a disjunctive goal: no printed plan has a goal action, each one validates") {
  // Goal (or (at d) (and (at e) (visited e))): the grounder compiles it into a goal proposition reached by one
  // auxiliary action "(#goal 0 k)" per alternative. The anytime planner first finds a-e (7), then a-c-d (4).
  const std::string d = temporary_file("roads-or-domain.pddl", R"((define (domain roads)
  (:requirements :strips :typing :fluents :disjunctive-preconditions)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (visited ?p - place))
  (:functions (length ?a ?b - place) (total-cost))
  (:action drive
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (visited ?b) (increase (total-cost) (length ?a ?b)))))
)");
  const std::string p = temporary_file("roads-or-problem.pddl", R"((define (problem to-d-or-e)
  (:domain roads)
  (:objects a b c d e - place)
  (:init (at a) (road a b) (road b d) (road a c) (road c d) (road a d) (road a e)
         (= (length a b) 1) (= (length b d) 5) (= (length a c) 2) (= (length c d) 2) (= (length a d) 10)
         (= (length a e) 7) (= (total-cost) 0))
  (:goal (or (at d) (and (at e) (visited e))))
  (:metric minimize (total-cost)))
)");
  const auto ground = run_auvplan({"ground", d, p, "--json"});
  REQUIRE(ground.exit_code == 0);
  CHECK(nlohmann::json::parse(ground.out)["actions"] == 8);  // 6 drives and 2 goal actions, one per alternative

  const std::string plan = temporary_file("roads-or.plan", "");
  const auto r = run_auvplan({"solve", d, p, "--plan", plan});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("#goal") == std::string::npos);
  // Every plan printed (each improvement and the best) is one block of steps closed by "; cost = C (N steps)".
  std::vector<std::pair<std::string, std::string>> printed;  // (steps, cost line)
  std::istringstream lines(r.out);
  std::string line, steps;
  while (std::getline(lines, line)) {
    if (line.starts_with("(")) steps += line + "\n";
    if (line.starts_with("; cost = ")) {
      printed.emplace_back(steps, line);
      steps.clear();
    }
  }
  // The first plan comes from two greedy searches sharing the time (planner/lazy_search.hpp): the eager one's
  // (drive a e), improved to the optimum, or the lazy one's optimum directly.
  REQUIRE(printed.size() >= 2);
  REQUIRE(printed.size() <= 3);
  const std::pair<std::string, std::string> best{"(drive a c)\n(drive c d)\n", "; cost = 4 (2 steps)"};
  std::vector<double> costs{4.0, 4.0};
  if (printed.size() == 3) {
    CHECK(printed[0] == std::pair<std::string, std::string>{"(drive a e)\n", "; cost = 7 (1 steps)"});
    costs.insert(costs.begin(), 7.0);
  }
  CHECK(printed[printed.size() - 2] == best);
  CHECK(printed.back() == best);  // the best plan
  CHECK(r.out.find("cost: 4 (proven optimal)") != std::string::npos);
  for (std::size_t i = 0; i < printed.size(); ++i) {
    const std::string file = temporary_file("roads-or-" + std::to_string(i) + ".plan", printed[i].first);
    const auto v = run_auvplan({"validate", d, p, file, "--json"});
    CHECK(v.exit_code == 0);
    CHECK(nlohmann::json::parse(v.out)["cost"] == costs[i]);
  }
  CHECK(slurp(plan) == "(drive a c)\n(drive c d)\n; cost = 4 (2 steps)\n");
  const auto v = run_auvplan({"validate", d, p, plan, "--json"});
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["valid"] == true);
}

TEST_CASE("auvplan solve: a condition that holds only by rounding is not used (0.1 added three times is 0.3)") {
  // Before the comparison tolerance the search took (> x 0.3) as true after three increments (0.30000000000000004),
  // the exact validator rejected that plan and solve exited 3 without a plan.
  const std::string d = temporary_file("rounding-domain.pddl", R"((define (domain rounding) (:requirements :fluents)
  (:predicates (done)) (:functions (x))
  (:action inc :precondition (< (x) 1) :effect (increase (x) 0.1))
  (:action fin :precondition (> (x) 0.3) :effect (done))))");
  const std::string p = temporary_file("rounding-problem.pddl",
                                       "(define (problem r) (:domain rounding) (:init (= (x) 0)) (:goal (done)))");
  const auto r = run_auvplan({"solve", d, p, "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["plan"] == nlohmann::json::array({"(inc)", "(inc)", "(inc)", "(inc)", "(fin)"}));
  CHECK(j["optimal"] == true);
}

// IPC 2023 block-grouping with 150 blocks: 4 x 11 175 goal actions, one numeric pseudo-fact each, so that building
// hadd's achiever tables takes about 0.6 s (release) after about 0.25 s of reading, grounding and compiling.
std::string blocks150_problem() {
  std::string text = "(define (problem blocks150) (:domain mt-block-grouping) (:objects";
  for (int i = 1; i <= 150; ++i) text += " b" + std::to_string(i);
  text += " - block) (:init (= (max_x) 40) (= (min_x) 1) (= (max_y) 40) (= (min_y) 1)";
  for (int i = 1; i <= 150; ++i)
    text += " (= (x b" + std::to_string(i) + ") " + std::to_string(7 * i % 40 + 1) + ") (= (y b" + std::to_string(i) +
            ") " + std::to_string(13 * i % 40 + 1) + ")";
  text += ") (:goal (and";
  for (int i = 1; i <= 150; ++i)
    for (int k = i + 1; k <= 150; ++k) {
      const std::string a = "b" + std::to_string(i), b = "b" + std::to_string(k);
      text += " (or (not (= (x " + a + ") (x " + b + "))) (not (= (y " + a + ") (y " + b + "))))";
    }
  text += ")))";
  return temporary_file("blocks150.pddl", text);
}

const std::string kBlockGroupingDomain =
    std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/block-grouping/domain.pddl";

// `solve` of the 150-block task with the time limit raised by 12 % at a time, from `limit`, until it no longer falls in
// the grounding or the compilation: on a slower or loaded machine every phase takes longer alike, and one of the
// steps then falls in the phase after them. (A limit that falls in the reading of this task's 700 KB is noticed when
// the reading ends: docs/reliability.md.) A step that overshoots the phase after them too (the search expanded
// states: a fast machine builds the tables in less than 12 % of the limit) is bisected against the last step that
// fell in the compilation (or against 0 when the first step already overshot). The JSON of the step that fell in the
// tables' phase, and its limit.
std::pair<nlohmann::json, double> solve_past_compilation(const std::vector<std::string>& options, double limit) {
  const std::string problem = blocks150_problem();
  const auto solve_with = [&](double l) {
    CAPTURE(l);
    std::vector<std::string> args{"solve", kBlockGroupingDomain, problem, "--time-limit", std::to_string(l), "--json"};
    args.insert(args.end(), options.begin(), options.end());
    const auto r = run_auvplan(args);
    CHECK(r.exit_code == 1);
    nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "timeout");
    CHECK(j["plan"].is_null());
    return j;
  };
  const auto past_tables = [](const nlohmann::json& j) { return j.value("expanded", 0) > 0; };
  double in_compilation = 0.0;
  nlohmann::json j;
  for (int step = 0;; ++step) {
    j = solve_with(limit);
    if (!j.contains("stopped_in") && !past_tables(j)) return {j, limit};
    if (!j.contains("stopped_in")) break;
    if (step == 12) return {j, limit};
    in_compilation = limit;
    limit *= 1.12;
  }
  double past = limit;
  for (int halving = 0; halving < 6; ++halving) {
    limit = (in_compilation + past) / 2;
    j = solve_with(limit);
    if (j.contains("stopped_in"))
      in_compilation = limit;
    else if (past_tables(j))
      past = limit;
    else
      break;
  }
  return {j, limit};
}

#if defined(AUVPLAN_SANITIZED)
constexpr double kBlocksFirstLimit = 2.5;  // reading and grounding alone take 1.7 s under the sanitizers
#else
constexpr double kBlocksFirstLimit = 0.4;
#endif

TEST_CASE("auvplan solve: a time limit the reading of the files used up is reported before the grounding") {
  // Reading the 150-block problem (700 KB) takes about 0.07 s (release, since the lexer streams its tokens); the
  // grounding takes twice as long.
  const auto r = run_auvplan({"solve", kBlockGroupingDomain, blocks150_problem(), "--time-limit", "0.02", "--json"});
  CHECK(r.exit_code == 1);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "timeout");
  CHECK(j["stopped_in"] == "reading");
  CHECK(j["plan"].is_null());
  CHECK(j["expanded"] == 0);
}

TEST_CASE("auvplan solve --time-limit holds while the heuristics' tables of a large task are built") {
  const auto [j, limit] = solve_past_compilation({}, kBlocksFirstLimit);
  CHECK(j["stopped_by"] == "timeout");
  CHECK_FALSE(j.contains("stopped_in"));  // not in the grounding or the compilation: while the tables are built
  CHECK(j["expanded"] == 0);
  // Reported within 0.3 s of the limit.
  CHECK(j["time_s"].get<double>() >= limit);
  CHECK(j["time_s"].get<double>() <= limit + 0.3);
}

TEST_CASE("auvplan solve --optimal --time-limit holds while the root state's operator-counting LP is solved") {
  // The root's LP over 45,300 actions takes about 1.3 s in GLPK's simplex, which the search's clock does not
  // interrupt: its time limit comes from the budget (GLPK's tm_lim). Before, every limit from 1.0 to 2.0 s ended at
  // 2.5 s.
  const auto [j, limit] = solve_past_compilation({"--optimal"}, kBlocksFirstLimit * 1.3);
  CHECK(j["stopped_by"] == "timeout");
  CHECK_FALSE(j.contains("stopped_in"));
  CHECK(j["time_s"].get<double>() >= limit);
  CHECK(j["time_s"].get<double>() <= limit + 0.3);
}
