#include "sim/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "model/error.hpp"
#include "sim/confidence.hpp"
#include "sim/progress.hpp"

namespace auvplan::sim {

RunResult evaluate_run(const generator::Path& path, const SurveyScenario& scenario, std::uint64_t seed,
                       Trajectory* trajectory, const AbortCheck& abort) {
  Trajectory t = simulate(path, scenario.simulation, seed, abort);
  RunResult r;
  r.seed = seed;
  r.trace_bytes = t.samples.capacity() * sizeof(TrajectorySample);
  if (t.aborted || (abort && abort(r.trace_bytes))) {  // no coverage computed past a limit either
    r.aborted = true;
    return r;
  }
  r.operation_time_s = t.operation_time_s;
  r.completed = t.completed;
  const auto coverage_start = std::chrono::steady_clock::now();
  r.coverage = compute_coverage(scenario.area, swath_polygons(t, scenario.swath, TrackSource::True)).fraction();
  r.estimated_coverage =
      compute_coverage(scenario.area, swath_polygons(t, scenario.swath, TrackSource::Estimated)).fraction();
  r.coverage_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - coverage_start).count();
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
  double squares = 0.0;
  for (const auto& r : s.runs) squares += (r.coverage - s.coverage_mean) * (r.coverage - s.coverage_mean);
  s.coverage_mean_stderr = s.runs.size() > 1 ? std::sqrt(squares / (n - 1.0) / n) : 0.0;
  const auto interval = clopper_pearson_95(s.runs_full, static_cast<int>(s.runs.size()));
  s.full_probability_low = interval.first;
  s.full_probability_high = interval.second;
  std::sort(coverage.begin(), coverage.end());
  s.coverage_min = coverage.front();
  const auto rank = static_cast<std::size_t>(std::ceil(0.05 * n));
  s.coverage_p5 = coverage[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

std::vector<MonteCarloSummary> run_monte_carlo(const std::vector<MonteCarloCase>& cases, const SurveyScenario& scenario,
                                               const MonteCarloConfig& config) {
  return run_monte_carlo_bounded(cases, scenario, config).summaries;
}

BoundedMonteCarlo run_monte_carlo_bounded(const std::vector<MonteCarloCase>& cases, const SurveyScenario& scenario,
                                          const MonteCarloConfig& config) {
  if (config.runs < 1) throw model::InputError("simulate: the number of runs must be at least 1");
  using Clock = std::chrono::steady_clock;
  const auto runs = static_cast<std::size_t>(config.runs);
  const std::size_t jobs = cases.size() * runs;
  BoundedMonteCarlo out;
  // Memory: the results array first, then the traces in flight.
  const std::size_t results_bytes = jobs * sizeof(RunResult);
  const std::size_t budget = config.memory_limit_bytes;
  if (budget > 0 && results_bytes > budget) {
    out.stopped = BoundedMonteCarlo::Stop::Memory;
    for (const auto& c : cases) out.summaries.push_back(summarize(c.name, {}));
    return out;
  }
  std::vector<RunResult> results(jobs);
  std::vector<char> done(jobs, 0);
  unsigned threads = config.threads > 0 ? config.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(jobs, 1)));

  // The first trace's estimate: one sample per record interval of the path's duration, twice for vector growth.
  std::size_t largest_trace = 0;
  for (const auto& c : cases) {
    double duration = 0.0;
    for (const auto& seg : c.path.segments) duration += seg.duration_s;
    const double samples = duration / std::max(1e-3, scenario.simulation.record_interval_s) +
                           2.0 * static_cast<double>(c.path.segments.size()) + 16.0;
    largest_trace = std::max(largest_trace, static_cast<std::size_t>(2.0 * samples) * sizeof(TrajectorySample));
  }
  std::size_t in_flight = 0;  // bytes reserved or held by the runs in flight
  std::size_t peak = results_bytes;
  bool out_of_time = false, out_of_memory = false;
  // A run must end by the deadline: its coverage (not interruptible) takes up to the longest seen so far.
  Clock::duration coverage_reserve{0};
  std::mutex memory_mutex;

  ProgressBar progress(jobs, config.progress);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto past_deadline = [&] { return config.deadline && Clock::now() + coverage_reserve >= *config.deadline; };
  auto worker = [&] {
    for (std::size_t job = next++; job < jobs; job = next++) {
      // Run i of every case before run i + 1 (paired seeds complete together); stored at case * runs + i.
      const std::size_t c = job % cases.size();
      const std::size_t i = job / cases.size();
      const std::size_t slot = c * runs + i;
      std::size_t reserved = 0;
      {
        const std::lock_guard<std::mutex> lock(memory_mutex);
        if (past_deadline()) out_of_time = true;
        if (budget > 0 && !out_of_time) {
          reserved = largest_trace;
          if (results_bytes + in_flight + reserved > budget)
            out_of_memory = true;
          else
            in_flight += reserved;
        }
        if (out_of_time || out_of_memory) {
          next = jobs;
          break;
        }
        peak = std::max(peak, results_bytes + in_flight);
      }
      // Every 500 steps: the deadline, and the trace against its reservation (grown if the budget allows).
      const AbortCheck abort = [&](std::size_t trace_bytes) {
        const std::lock_guard<std::mutex> lock(memory_mutex);
        if (out_of_time || out_of_memory) return true;
        if (past_deadline()) return out_of_time = true;
        if (budget > 0 && trace_bytes > reserved) {
          const std::size_t more = trace_bytes - reserved;
          if (results_bytes + in_flight + more > budget) return out_of_memory = true;
          in_flight += more;
          reserved = trace_bytes;
          peak = std::max(peak, results_bytes + in_flight);
        }
        return false;
      };
      try {
        Trajectory trajectory;
        results[slot] = evaluate_run(cases[c].path, scenario, config.seed + i, config.inspect ? &trajectory : nullptr,
                                     config.deadline || budget > 0 ? abort : AbortCheck{});
        if (!results[slot].aborted) {
          if (config.inspect) config.inspect(c, i, trajectory);
          done[slot] = 1;
        }
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs;
      }
      {
        const std::lock_guard<std::mutex> lock(memory_mutex);
        in_flight -= reserved;
        largest_trace = std::max(largest_trace, results[slot].trace_bytes);
        coverage_reserve = std::max(coverage_reserve, std::chrono::duration_cast<Clock::duration>(
                                                          std::chrono::duration<double>(results[slot].coverage_s)));
      }
      progress.tick();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  // The completed prefix of runs: run i counts when every case's run i completed.
  std::size_t completed = 0;
  while (completed < runs && std::all_of(cases.begin(), cases.end(), [&](const MonteCarloCase& k) {
           return done[static_cast<std::size_t>(&k - cases.data()) * runs + completed] != 0;
         }))
    ++completed;
  out.runs_completed = static_cast<int>(completed);
  out.stopped = completed == runs ? BoundedMonteCarlo::Stop::None
                : out_of_memory   ? BoundedMonteCarlo::Stop::Memory
                                  : BoundedMonteCarlo::Stop::Timeout;
  out.peak_accounted_bytes = peak;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto first = results.begin() + static_cast<long>(c * runs);
    out.summaries.push_back(
        summarize(cases[c].name, std::vector<RunResult>(first, first + static_cast<long>(completed))));
  }
  return out;
}

}  // namespace auvplan::sim
