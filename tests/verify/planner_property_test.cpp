// Property test of the promise (issue 7): on many randomly generated small survey problems and on small IPC 2023
// instances, every plan the planner reports is valid for the exact lifted validator with the planner's cost, every
// optimality claim equals the optimum found by exhaustive enumeration of the reachable states (Dijkstra over the whole
// state graph, tests/planner/test_tasks.hpp, independent of the search code), and every "unsolvable" claim is
// confirmed by the same enumeration.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "planner/compiled_task.hpp"
#include "planner/planner.hpp"
#include "tests/planner/test_tasks.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
namespace fs = std::filesystem;

namespace {

// A random survey: 1-3 legs, a start, transits between random pairs of leg ends (and from the start), sometimes GPS
// transits, a revisit area or a communication area with a data threshold; times and uncertainties with 2 decimals.
model::SurveyProblemData random_survey(std::mt19937& rng, int index) {
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto decimal = [&](int lo_cents, int hi_cents) {
    const int c = uniform(lo_cents, hi_cents);
    return model::Number::parse(std::to_string(c / 100) + "." + (c % 100 < 10 ? "0" : "") + std::to_string(c % 100));
  };
  model::SurveyProblemData d;
  d.name = "random" + std::to_string(index);
  const int legs = uniform(1, 3);
  d.waypoints = {"start"};
  for (int l = 0; l < legs; ++l) {
    const std::string a = "l" + std::to_string(l) + "a", b = "l" + std::to_string(l) + "b";
    d.waypoints.push_back(a);
    d.waypoints.push_back(b);
    d.legs.push_back({a, b});
  }
  d.leg_length = decimal(10000, 40000);
  d.uncertainty_survey = decimal(100, 1500);
  d.sonar_range = model::Number::from_integer(uniform(20, 60));
  // Sometimes the legs cannot cover the area: those problems are unsolvable.
  d.area_width = model::Number::from_integer(uniform(legs, legs + 1) * 2 * 40);
  d.initial_uncertainty = decimal(0, 1000);
  const int n = static_cast<int>(d.waypoints.size());
  std::vector<std::pair<int, int>> used;
  for (int k = 0; k < 2 * n; ++k) {
    const int from = uniform(0, n - 1), to = uniform(1, n - 1);
    if (from == to || std::find(used.begin(), used.end(), std::pair{from, to}) != used.end()) continue;
    used.emplace_back(from, to);
    d.transits.push_back({d.waypoints[from], d.waypoints[to], decimal(1000, 20000), decimal(50, 1500)});
    if (uniform(0, 3) == 0)
      d.gps_transits.push_back({d.waypoints[from], d.waypoints[to], decimal(5000, 30000), decimal(10, 200)});
  }
  const int feature = uniform(0, 2);
  if (feature == 1 && n >= 3) {
    d.areas = {"r0"};
    d.revisits.push_back({d.waypoints[1], d.waypoints[n - 1], "r0", decimal(5000, 20000), decimal(100, 800)});
  } else if (feature == 2) {
    d.areas = {"c0"};
    d.survey_data = decimal(1000, 5000);
    d.data_threshold = model::Number::from_integer(uniform(60, 200));
    d.bit_rates.push_back({"c0", model::Number::from_integer(uniform(5, 20))});
    d.comms.push_back({d.waypoints[n - 1], d.waypoints[0], "c0", decimal(5000, 25000), decimal(100, 900)});
  }
  d.require_data_handover = feature == 2;
  return d;
}

struct Tally {
  int solved = 0, optimal = 0, unsolvable = 0;
};

// Runs the planner (anytime, or A* with hmax) and checks every reported plan and the final claim.
// `exhaustive`: also check the final claim against the enumeration of every reachable state (small state spaces only).
void check_promise(const model::Domain& domain, const model::Problem& problem, planner::Algorithm algorithm,
                   Tally& tally, bool exhaustive = true) {
  const model::GroundTask ground = model::ground(domain, problem);
  const planner::CompiledTask task(ground);
  planner::PlannerOptions o;
  o.algorithm = algorithm;
  if (algorithm == planner::Algorithm::AStar) o.heuristic = "hmax";
  o.limits.time_limit_s = 10.0;
  std::vector<planner::Plan> reported;
  o.on_plan = [&](const planner::Plan& p) { reported.push_back(p); };
  const planner::SearchResult r = planner::solve(task, o);
  if (exhaustive) REQUIRE(r.stopped == planner::SearchStatus::Solved);  // small problems: never a limit
  if (r.plan) reported.push_back(*r.plan);
  for (const planner::Plan& p : reported) {
    std::vector<std::string> actions;
    for (int a : p.actions) actions.push_back(ground.actions[a].to_string());
    const verify::ValidationResult v = verify::validate(domain, problem, verify::plan_from_action_strings(actions));
    CAPTURE(v.summary());
    REQUIRE(v.valid);
    const double metric = v.metric_value().value_or(static_cast<double>(actions.size()));
    CHECK(p.cost == doctest::Approx(metric).epsilon(1e-9));
  }
  if (!exhaustive) {
    if (r.plan) ++tally.solved;
    return;
  }
  const planner::test::ExhaustiveResult all = planner::test::solve_exhaustively(task);
  const double best_g = all.cost_to_go.at(0);  // state 0 is the initial state
  if (r.status == planner::SearchStatus::Unsolvable) {
    CHECK(std::isinf(best_g));
    ++tally.unsolvable;
    return;
  }
  REQUIRE(r.status == planner::SearchStatus::Solved);
  REQUIRE(std::isfinite(best_g));
  ++tally.solved;
  const double optimum = task.metric_value(best_g);
  if (r.optimal) {
    ++tally.optimal;
    CHECK(r.plan->cost == doctest::Approx(optimum).epsilon(1e-9));
  } else {
    CHECK(r.plan->cost >= optimum - 1e-9 * std::max(1.0, std::abs(optimum)));
  }
}

}  // namespace

TEST_CASE("random small survey problems: every plan validates, every optimal or unsolvable claim is exact") {
  std::mt19937 rng(20240607);
  Tally anytime, astar;
  for (int i = 0; i < 60; ++i) {
    const model::SurveyProblemData data = random_survey(rng, i);
    model::SurveyDomainOptions options;
    options.deadlock_free = i % 2 == 0;
    const model::Domain domain = model::survey_domain(options);
    const model::Problem problem = model::survey_problem(data, options);
    CAPTURE(i);
    check_promise(domain, problem, planner::Algorithm::Anytime, anytime);
    check_promise(domain, problem, planner::Algorithm::AStar, astar);
  }
  MESSAGE("anytime: " << anytime.solved << " solved (" << anytime.optimal << " proven optimal), " << anytime.unsolvable
                      << " unsolvable; A*: " << astar.solved << " solved (" << astar.optimal << " optimal), "
                      << astar.unsolvable << " unsolvable");
  // The generator makes both kinds, so neither branch is vacuous; A* with an admissible heuristic proves every plan.
  CHECK(anytime.solved >= 10);
  CHECK(anytime.unsolvable >= 5);
  CHECK(astar.optimal == astar.solved);
}

TEST_CASE("small IPC 2023 instances: every plan the planner reports validates with its cost") {
  const fs::path ipc = fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";
  Tally tally;
  int instances = 0;
  for (const char* name : {"counters", "fo-counters", "sailing", "farmland"}) {
    if (!fs::exists(ipc / name / "domain.pddl")) continue;
    const model::Domain d = model::read_domain_file((ipc / name / "domain.pddl").string());
    const model::Problem p = model::read_problem_file((ipc / name / "instances/pfile1.pddl").string(), d);
    CAPTURE(name);
    check_promise(d, p, planner::Algorithm::Anytime, tally, /*exhaustive=*/false);
    ++instances;
  }
  MESSAGE(instances << " IPC instances: " << tally.solved << " solved, " << tally.optimal << " proven optimal");
  CHECK(tally.solved == instances);
}
