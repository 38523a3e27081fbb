// Planner benchmark (not a test): survey problems in the thesis's shape and the shared IPC 2023 numeric instances.
//   planner_bench survey [TIME_LIMIT_S] [LEGS,...]     (default 60 s; legs 5,8,16,30)
//   planner_bench ipc [TIME_LIMIT_S] [BENCHMARK_DIR]   (default AUVPLAN_SHARED_DIR/benchmarks/ipc2023-numeric)
//   planner_bench bounds [LEGS,...]  (oc's initial-state bound: relaxed bounds / application bounds / + producers)
// Each row: problem, domain variant, ground actions, first plan (time, cost), best cost, proven optimal, total time,
// nodes expanded / generated, peak search memory, and whether the validator (verify/) accepts the plan.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "planner/compiled_task.hpp"
#include "planner/operator_counting.hpp"
#include "planner/planner.hpp"
#include "survey_bench_problems.hpp"
#include "verify/validator.hpp"

namespace fs = std::filesystem;
using namespace auvplan;

namespace {

struct Row {
  std::string status;
  std::size_t actions = 0;
  double first_time = -1, first_cost = -1, cost = -1;
  bool optimal = false;
  double time = 0;
  std::uint64_t expanded = 0, generated = 0;
  double peak_mb = 0;
  std::string valid = "-";
  double bound = -1;  // the best proven lower bound of the optimum (the cost itself when proven optimal)
  double cpu = 0;     // process CPU time of this run (grounding, search, validation): the budget actually used on a
                      // loaded machine, where the wall-clock limit buys less
};

Row run(const model::Domain& domain, const model::Problem& problem, double limit,
        const std::string& algorithm = "anytime") {
  Row row;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const model::GroundTask ground = model::ground(domain, problem);
  row.actions = ground.actions.size();
  const planner::CompiledTask task(ground, planner::CompileOptions{.comparison_tolerance = 1e-9});  // as solve does
  planner::PlannerOptions o;
  if (algorithm == "greedy") o.algorithm = planner::Algorithm::Greedy;
  if (const char* w = std::getenv("PLANNER_BENCH_WEIGHTS")) {  // e.g. "" (no restarts) or "5,2"
    o.anytime_weights.clear();
    std::stringstream ss(w);
    for (std::string t; std::getline(ss, t, ',');) o.anytime_weights.push_back(std::stod(t));
  }
  if (std::getenv("PLANNER_BENCH_NO_IMPROVE")) o.improve_plans = false;
  if (std::getenv("PLANNER_BENCH_NO_DOMINANCE")) o.dominance_pruning = false;  // the baseline of docs/benchmarks.md
  if (const char* n = std::getenv("PLANNER_BENCH_BLIND_PROOF")) o.blind_proof_max_expansions = std::stoull(n);
  if (const char* n = std::getenv("PLANNER_BENCH_EARLY_PROOF")) o.early_proof_max_expansions = std::stoull(n);
  if (const char* n = std::getenv("PLANNER_BENCH_LNS_CAP")) o.neighbourhood_max_expansions = std::stoull(n);
  if (const char* h = std::getenv("PLANNER_BENCH_LNS_HEURISTIC")) o.neighbourhood_heuristic = h;
  if (const char* w = std::getenv("PLANNER_BENCH_LNS_WEIGHT")) o.neighbourhood_weight = std::stod(w);
  if (const char* h = std::getenv("PLANNER_BENCH_HEURISTIC")) o.heuristic = h;
  if (const char* h = std::getenv("PLANNER_BENCH_ADMISSIBLE")) o.admissible_heuristic = h;
  if (const char* h = std::getenv("PLANNER_BENCH_RESTART")) o.restart_heuristic = h;
  if (const char* v = std::getenv("PLANNER_BENCH_FIRST")) {  // eager, lazy or portfolio (the default)
    const std::string f = v;
    o.first_plan = f == "eager"  ? planner::PlannerOptions::FirstPlan::Eager
                   : f == "lazy" ? planner::PlannerOptions::FirstPlan::Lazy
                                 : planner::PlannerOptions::FirstPlan::Portfolio;
  }
  if (const char* v = std::getenv("PLANNER_BENCH_LAZY_PLUS_ONE")) o.lazy_plus_one = std::string(v) != "0";
  if (const char* v = std::getenv("PLANNER_BENCH_PREFERRED")) o.preferred_operators = std::string(v) != "0";
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.limits.time_limit_s = std::max(0.0, limit - spent);
  const bool trace = std::getenv("PLANNER_BENCH_TRACE") != nullptr;  // every improvement on stderr
  o.on_plan = [&](const planner::Plan& p) {
    if (trace)
      std::fprintf(stderr, "  %s: %.3f s cost %.2f (%zu steps)\n", problem.name.c_str(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), p.cost,
                   p.actions.size());
    if (row.first_time < 0) {
      row.first_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      row.first_cost = p.cost;
    }
  };
  const auto r = planner::solve(task, o);
  row.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.status = std::string(planner::to_string(r.status));
  if (r.status == planner::SearchStatus::Solved && r.stopped != planner::SearchStatus::Solved)
    row.status += "/" + std::string(planner::to_string(r.stopped));
  row.optimal = r.optimal;
  if (r.lower_bound) row.bound = *r.lower_bound;
  row.expanded = r.expanded;
  row.generated = r.generated;
  row.peak_mb = static_cast<double>(r.peak_bytes) / (1024.0 * 1024.0);
  if (r.plan) {
    row.cost = r.plan->cost;
    std::vector<verify::PlanStep> steps;
    for (int a : r.plan->actions) {
      if (ground.actions[a].auxiliary) continue;  // a goal action of the grounder: no step of the PDDL plan
      verify::PlanStep s;
      s.action = ground.actions[a].schema;
      s.arguments = ground.actions[a].arguments;
      steps.push_back(s);
    }
    const auto v = verify::validate(domain, problem, steps);
    if (trace)
      for (int a : r.plan->actions)
        if (!ground.actions[a].auxiliary) std::fprintf(stderr, "    %s\n", ground.actions[a].to_string().c_str());
    row.valid = v.valid ? "yes" : "NO: " + v.summary();
  }
  row.cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  if (row.optimal) row.bound = row.cost;
  return row;
}

void print(const std::string& name, const std::string& variant, const Row& r) {
  auto num = [](double v, const char* fmt) {
    if (v < 0) return std::string("-");
    char b[64];
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  const std::string gap = r.cost > 0 && r.bound >= 0 ? num(100.0 * (r.cost - r.bound) / r.cost, "%.2f") : "-";
  std::printf("| %s | %s | %s | %zu | %s | %s | %s | %s | %.3f | %llu | %llu | %.1f | %s | %.2f | %s | %s |\n",
              name.c_str(), variant.c_str(), r.status.c_str(), r.actions, num(r.first_time, "%.3f").c_str(),
              num(r.first_cost, "%.2f").c_str(), num(r.cost, "%.2f").c_str(), r.optimal ? "yes" : "no", r.time,
              static_cast<unsigned long long>(r.expanded), static_cast<unsigned long long>(r.generated), r.peak_mb,
              r.valid.c_str(), r.cpu, num(r.bound, "%.2f").c_str(), gap.c_str());
  std::fflush(stdout);
}

void header() {
  std::printf(
      "| problem | variant | status | actions | first plan (s) | first cost | best cost | optimal | time (s) | "
      "expanded | generated | peak MiB | valid | cpu (s) | lower bound | gap (%%) "
      "|\n|---|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|---:|---:|\n");
}

int survey(double limit, const std::vector<int>& legs) {
  header();
  for (int n : legs) {
    for (auto [g, r, c] :
         {std::tuple{false, false, false}, std::tuple{true, false, false}, std::tuple{true, true, false},
          std::tuple{true, false, true}, std::tuple{true, true, true}}) {
      const bench::SurveyShape shape{n, g, r, c};
      if (const char* only = std::getenv("PLANNER_BENCH_ONLY"); only && shape.name() != only) continue;
      const auto data = bench::survey_bench_problem(shape);
      for (bool deadlock_free : {false, true}) {
        model::SurveyDomainOptions options;
        options.deadlock_free = deadlock_free;
        const model::Domain domain = model::survey_domain(options);
        const model::Problem problem = model::survey_problem(data, options);
        const std::string variant = deadlock_free ? "has_survey" : "original";
        print(shape.name(), variant, run(domain, problem, limit));
        if (n >= 16 && !deadlock_free)
          print(shape.name(), "original, greedy only", run(domain, problem, limit, "greedy"));
        if (std::getenv("PLANNER_BENCH_ORIGINAL_ONLY")) break;
      }
    }
  }
  return 0;
}

// oc's bound in the initial state (metric value) with and without the application bounds, per survey row.
int bounds(const std::vector<int>& legs) {
  std::printf(
      "| problem | variant | oc root bound, relaxed bounds | application bounds | and producer contexts | build (s) |\n"
      "|---|---|---:|---:|---:|---:|\n");
  for (int n : legs)
    for (auto [g, r, c] :
         {std::tuple{false, false, false}, std::tuple{true, false, false}, std::tuple{true, true, false},
          std::tuple{true, false, true}, std::tuple{true, true, true}}) {
      const bench::SurveyShape shape{n, g, r, c};
      const auto data = bench::survey_bench_problem(shape);
      for (bool deadlock_free : {false, true}) {
        model::SurveyDomainOptions options;
        options.deadlock_free = deadlock_free;
        const model::Domain domain = model::survey_domain(options);
        const model::Problem problem = model::survey_problem(data, options);
        const model::GroundTask ground = model::ground(domain, problem);
        const planner::CompiledTask task(ground, planner::CompileOptions{.comparison_tolerance = 1e-9});
        const planner::StateView s0{task.initial_bits().data(), task.initial_values().data()};
        planner::OperatorCountingHeuristic plain(task, {}, false, false), applies(task, {}, true, false);
        const auto start = std::chrono::steady_clock::now();
        planner::OperatorCountingHeuristic at(task, {}, true, true);
        const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("| %s | %s | %.2f | %.2f | %.2f | %.3f |\n", shape.name().c_str(),
                    deadlock_free ? "has_survey" : "original", task.metric_value(plain.evaluate(s0)),
                    task.metric_value(applies.evaluate(s0)), task.metric_value(at.evaluate(s0)), build);
        std::fflush(stdout);
      }
    }
  return 0;
}

// Instances with a best cost in an earlier `planner_bench ipc` output (its table rows).
std::set<std::string> solved_in(const std::string& file) {
  std::set<std::string> solved;
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    // "", problem, variant, status, actions, first time, first cost, best cost, ...
    if (cells.size() > 7 && !cells[7].empty() && cells[7] != "-" && cells[7] != "best cost" &&
        cells[7].find_first_not_of("0123456789.-e") == std::string::npos)
      solved.insert(cells[1]);
  }
  return solved;
}

int ipc(double limit, const fs::path& root) {
  // PLANNER_BENCH_SKIP_SOLVED=FILE: instances solved in that earlier run are not run again (counted apart).
  std::set<std::string> skip;
  const char* skip_file = std::getenv("PLANNER_BENCH_SKIP_SOLVED");
  if (skip_file) skip = solved_in(skip_file);
  int skipped = 0;
  header();
  std::vector<fs::path> domains;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory() && fs::exists(e.path() / "domain.pddl")) domains.push_back(e.path());
  std::sort(domains.begin(), domains.end());
  int solved = 0, optimal = 0, total = 0, valid = 0;
  double cpu = 0;
  for (const auto& dir : domains) {
    std::vector<fs::path> instances;
    for (const auto& e : fs::directory_iterator(dir / "instances"))
      if (e.path().extension() == ".pddl") instances.push_back(e.path());
    std::sort(instances.begin(), instances.end(), [](const fs::path& a, const fs::path& b) {
      auto num = [](const fs::path& p) {
        const auto s = p.stem().string();
        const auto d = s.find_first_of("0123456789");
        return d == std::string::npos ? 0 : std::stoi(s.substr(d));
      };
      return num(a) < num(b);
    });
    for (const auto& inst : instances) {
      ++total;
      const std::string name = dir.filename().string() + "/" + inst.stem().string();
      if (skip.count(name)) {
        ++skipped;
        std::printf("| %s | - | skipped (solved in %s) | | | | | | | | | | |\n", name.c_str(), skip_file);
        continue;
      }
      try {
        const model::Domain domain = model::read_domain_file((dir / "domain.pddl").string());
        const model::Problem problem = model::read_problem_file(inst.string(), domain);
        const char* algorithm = std::getenv("PLANNER_BENCH_ALGORITHM");  // "greedy": stop at the first plan
        const Row r = run(domain, problem, limit, algorithm ? algorithm : "anytime");
        if (r.cost >= 0 || r.status.rfind("solved", 0) == 0) ++solved;
        if (r.optimal) ++optimal;
        if (r.valid == "yes") ++valid;
        cpu += r.cpu;
        print(name, "-", r);
      } catch (const std::exception& e) {
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        std::printf("| %s | - | error: %s | | | | | | | | | | |\n", name.c_str(), what.substr(0, 100).c_str());
      }
    }
  }
  std::printf("\nsolved %d of %d run (%d proven optimal, %d plans accepted by the validator), %.0f s limit each",
              solved, total - skipped, optimal, valid, limit);
  std::printf("; %.1f s CPU in all", cpu);
  if (skip_file) std::printf("; %d more skipped as solved in %s", skipped, skip_file);
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "survey";
  const double limit = argc > 2 ? std::stod(argv[2]) : 60.0;
  if (mode == "survey") {
    std::vector<int> legs = {5, 8, 16, 30};
    if (argc > 3) {
      legs.clear();
      std::stringstream ss(argv[3]);
      for (std::string t; std::getline(ss, t, ',');) legs.push_back(std::stoi(t));
    }
    return survey(limit, legs);
  }
  if (mode == "bounds") {
    std::vector<int> legs = {5, 8, 12, 16, 30};
    if (argc > 2) {
      legs.clear();
      std::stringstream ss(argv[2]);
      for (std::string t; std::getline(ss, t, ',');) legs.push_back(std::stoi(t));
    }
    return bounds(legs);
  }
  if (mode == "ipc")
    return ipc(limit, argc > 3 ? fs::path(argv[3]) : fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric");
  std::fprintf(stderr, "usage: planner_bench survey|ipc [TIME_LIMIT_S] [LEGS,...|DIR]\n");
  return 2;
}
