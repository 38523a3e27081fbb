// Grounds every instance of the shared IPC 2023 numeric benchmarks and prints one table row per instance:
//   ground_bench [BENCHMARK_DIR]     (default: AUVPLAN_SHARED_DIR/benchmarks/ipc2023-numeric)
//   ground_bench --survey LEGS...    synthetic survey problems: LEGS legs, every ordered waypoint pair a transit,
//                                    every 3rd a GPS transit, every 5th a revisit, every 7th a communication
// Each row: domain, instance, facts, numeric variables, actions, actions before pruning, static facts, static
// fluents, grounding time (s; parsing excluded), or the error that stopped parsing or grounding.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"

namespace fs = std::filesystem;
using namespace auvplan::model;

namespace {

int instance_number(const fs::path& p) {
  const std::string stem = p.stem().string();
  const auto digits = stem.find_first_of("0123456789");
  return digits == std::string::npos ? 0 : std::stoi(stem.substr(digits));
}

SurveyProblemData synthetic_survey(int legs) {
  SurveyProblemData d;
  d.waypoints.push_back("start");
  for (int i = 0; i < legs; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    d.waypoints.push_back(a);
    d.waypoints.push_back(b);
    d.legs.push_back({a, b});
  }
  d.areas = {"r0", "c0"};
  d.area_width = Number::parse("310.79");
  d.leg_length = Number::parse("356.27");
  d.uncertainty_survey = Number::parse("6.31");
  d.survey_data = Number::parse("31.08");
  d.data_threshold = Number::from_integer(100);
  d.bit_rates = {{"c0", Number::from_integer(10)}};
  const Number t = Number::from_integer(60), u = Number::parse("1.5");
  for (std::size_t i = 0; i < d.waypoints.size(); ++i)
    for (std::size_t j = 1; j < d.waypoints.size(); ++j) {
      if (i == j) continue;
      d.transits.push_back({d.waypoints[i], d.waypoints[j], t, u});
      if ((i + j) % 3 == 0) d.gps_transits.push_back({d.waypoints[i], d.waypoints[j], t, u});
      if ((i + j) % 5 == 0) d.revisits.push_back({d.waypoints[i], d.waypoints[j], "r0", t, u});
      if ((i + j) % 7 == 0) d.comms.push_back({d.waypoints[i], d.waypoints[j], "c0", t, u});
    }
  return d;
}

int survey_scaling(int argc, char** argv) {
  const Domain domain = survey_domain();
  std::printf("| legs | waypoints | facts | vars | actions | before pruning | time (s) | cpu (s) |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int k = 2; k < argc; ++k) {
    const int legs = std::stoi(argv[k]);
    const Problem problem = survey_problem(synthetic_survey(legs));
    const std::clock_t cpu_start = std::clock();
    const GroundTask task = ground(domain, problem);
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const auto& s = task.statistics;
    std::printf("| %d | %d | %zu | %zu | %zu | %zu | %.3f | %.3f |\n", legs, 2 * legs + 1, s.facts, s.numeric_variables,
                s.actions, s.actions_before_pruning, s.time_s, cpu);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--survey") return survey_scaling(argc, argv);
  const fs::path root = argc > 1 ? fs::path(argv[1]) : fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";
  std::vector<fs::path> domains;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() && fs::exists(entry.path() / "domain.pddl")) domains.push_back(entry.path());
  std::sort(domains.begin(), domains.end());

  std::printf(
      "| domain | instance | facts | vars | actions | before pruning | static facts | static fluents | time (s) | cpu "
      "(s) |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  double total = 0, slowest = 0, total_cpu = 0, slowest_cpu = 0;
  std::string slowest_name, slowest_cpu_name;
  struct Summary {
    std::string domain;
    int grounded = 0, failed = 0;
    std::size_t max_facts = 0, max_vars = 0, max_actions = 0, max_before = 0;
    double max_time = 0, max_cpu = 0;
    std::string first_error;
  };
  std::vector<Summary> summaries;
  int grounded = 0, failed = 0;
  for (const auto& dir : domains) {
    std::vector<fs::path> instances;
    for (const auto& entry : fs::directory_iterator(dir / "instances"))
      if (entry.path().extension() == ".pddl") instances.push_back(entry.path());
    std::sort(instances.begin(), instances.end(),
              [](const fs::path& a, const fs::path& b) { return instance_number(a) < instance_number(b); });
    const std::string name = dir.filename().string();
    Summary& sum = summaries.emplace_back();
    sum.domain = name;
    for (const auto& instance : instances) {
      const std::string file = instance.filename().string();
      try {
        const Domain domain = read_domain_file((dir / "domain.pddl").string());
        const Problem problem = read_problem_file(instance.string(), domain);
        const std::clock_t cpu_start = std::clock();
        const GroundTask task = ground(domain, problem);
        const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        const auto& s = task.statistics;
        std::printf("| %s | %s | %zu | %zu | %zu | %zu | %zu | %zu | %.3f | %.3f |%s\n", name.c_str(), file.c_str(),
                    s.facts, s.numeric_variables, s.actions, s.actions_before_pruning, s.static_facts, s.static_fluents,
                    s.time_s, cpu, task.unsolvable.empty() ? "" : (" unsolvable: " + task.unsolvable).c_str());
        total += s.time_s;
        total_cpu += cpu;
        if (cpu > slowest_cpu) slowest_cpu = cpu, slowest_cpu_name = name + "/" + file;
        if (s.time_s > slowest) slowest = s.time_s, slowest_name = name + "/" + file;
        ++grounded;
        ++sum.grounded;
        sum.max_facts = std::max(sum.max_facts, s.facts);
        sum.max_vars = std::max(sum.max_vars, s.numeric_variables);
        sum.max_actions = std::max(sum.max_actions, s.actions);
        sum.max_before = std::max(sum.max_before, s.actions_before_pruning);
        sum.max_time = std::max(sum.max_time, s.time_s);
        sum.max_cpu = std::max(sum.max_cpu, cpu);
      } catch (const std::exception& e) {
        std::printf("| %s | %s | error: %s |\n", name.c_str(), file.c_str(), e.what());
        ++failed;
        if (sum.failed++ == 0) sum.first_error = e.what();
      }
      std::fflush(stdout);
    }
  }
  std::printf(
      "\n| domain | grounded | failed | max facts | max vars | max actions | max before pruning | max time (s) "
      "| max cpu (s) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& m : summaries)
    std::printf("| %s | %d | %d | %zu | %zu | %zu | %zu | %.3f | %.3f |\n", m.domain.c_str(), m.grounded, m.failed,
                m.max_facts, m.max_vars, m.max_actions, m.max_before, m.max_time, m.max_cpu);
  for (const auto& m : summaries)
    if (m.failed > 0) std::printf("\n%s: first failure: %s\n", m.domain.c_str(), m.first_error.c_str());
  std::printf(
      "\ngrounded %d, failed %d; total grounding time %.3f s (cpu %.3f s); slowest %.3f s (%s), cpu %.3f s (%s)\n",
      grounded, failed, total, total_cpu, slowest, slowest_name.c_str(), slowest_cpu, slowest_cpu_name.c_str());
  return 0;
}
