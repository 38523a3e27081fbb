#include "sim/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "model/error.hpp"
#include "sim/progress.hpp"

namespace auvplan::sim {

RunResult evaluate_run(const generator::Path& path, const SurveyScenario& scenario, std::uint64_t seed,
                       Trajectory* trajectory) {
  Trajectory t = simulate(path, scenario.simulation, seed);
  RunResult r;
  r.seed = seed;
  r.operation_time_s = t.operation_time_s;
  r.completed = t.completed;
  r.coverage = compute_coverage(scenario.area, swath_polygons(t, scenario.swath, TrackSource::True)).fraction();
  r.estimated_coverage =
      compute_coverage(scenario.area, swath_polygons(t, scenario.swath, TrackSource::Estimated)).fraction();
  if (trajectory) *trajectory = std::move(t);
  return r;
}

MonteCarloSummary summarize(std::string name, std::vector<RunResult> runs) {
  MonteCarloSummary s;
  s.name = std::move(name);
  s.runs = std::move(runs);
  if (s.runs.empty()) return s;
  std::vector<double> coverage;
  double sum = 0.0, est_sum = 0.0, time_sum = 0.0;
  for (const auto& r : s.runs) {  // summed in run order: the same on any thread count
    coverage.push_back(r.coverage);
    sum += r.coverage;
    est_sum += r.estimated_coverage;
    time_sum += r.operation_time_s;
    s.runs_full += r.coverage >= 0.995 ? 1 : 0;
    s.runs_below_96 += r.coverage < 0.96 ? 1 : 0;
    s.runs_incomplete += r.completed ? 0 : 1;
  }
  const double n = static_cast<double>(s.runs.size());
  s.coverage_mean = sum / n;
  s.estimated_coverage_mean = est_sum / n;
  s.operation_time_mean_s = time_sum / n;
  std::sort(coverage.begin(), coverage.end());
  s.coverage_min = coverage.front();
  const auto rank = static_cast<std::size_t>(std::ceil(0.05 * n));
  s.coverage_p5 = coverage[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

std::vector<MonteCarloSummary> run_monte_carlo(const std::vector<MonteCarloCase>& cases,
                                               const SurveyScenario& scenario, const MonteCarloConfig& config) {
  if (config.runs < 1) throw model::InputError("simulate: the number of runs must be at least 1");
  const auto runs = static_cast<std::size_t>(config.runs);
  const std::size_t jobs = cases.size() * runs;
  std::vector<RunResult> results(jobs);
  unsigned threads = config.threads > 0 ? config.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(jobs, 1)));

  ProgressBar progress(jobs, config.progress);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t job = next++; job < jobs; job = next++) {
      try {
        const std::size_t c = job / runs;
        const std::size_t i = job % runs;
        results[job] = evaluate_run(cases[c].path, scenario, config.seed + i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs;
      }
      progress.tick();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  std::vector<MonteCarloSummary> out;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    out.push_back(summarize(cases[c].name, std::vector<RunResult>(results.begin() + static_cast<long>(c * runs),
                                                                  results.begin() + static_cast<long>((c + 1) * runs))));
  }
  return out;
}

}  // namespace auvplan::sim
