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
#include "sim/run_exchange.hpp"

namespace auvplan::sim {

CoverageResult scenario_coverage(const SurveyScenario& scenario, const std::vector<Ring>& swaths, CoverageMap* map) {
  return scenario.region.empty() ? compute_coverage(scenario.area, swaths, map)
                                 : compute_coverage(scenario.region, swaths, map);
}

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
  r.coverage = scenario_coverage(scenario, swath_polygons(t, scenario.swath, TrackSource::True)).fraction();
  r.estimated_coverage =
      scenario_coverage(scenario, swath_polygons(t, scenario.swath, TrackSource::Estimated)).fraction();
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
  s.not_full_rate_upper =
      clopper_pearson_upper_95(static_cast<int>(s.runs.size()) - s.runs_full, static_cast<int>(s.runs.size()));
  std::sort(coverage.begin(), coverage.end());
  s.coverage_min = coverage.front();
  const auto rank = static_cast<std::size_t>(std::ceil(0.05 * n));
  s.coverage_p5 = coverage[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

namespace {

// Sends this process's completed runs (and its failure, if a run threw) to the others and takes theirs, so that
// every process holds every completed run. A failure elsewhere becomes this process's too (model::InputError stays
// one); processes that flew different Monte Carlos all throw std::runtime_error.
BoundedMonteCarlo::Exchange exchange_shares(RankGroup& group, std::uint64_t key, double runs_s,
                                            std::exception_ptr& failure, bool& out_of_memory, std::size_t& peak,
                                            std::vector<RunResult>& results, std::vector<char>& done) {
  BoundedMonteCarlo::Exchange cost{group.size(), runs_s, runs_s, 0.0, 0.0, 0};
  // First the keys: every process is done with its share, and all flew the same Monte Carlo (else all say so).
  const auto wait_start = std::chrono::steady_clock::now();
  const std::vector<std::string> keys = group.all_gather(encode_key(key));
  cost.waiting_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wait_start).count();
  for (std::size_t r = 0; r < keys.size(); ++r) {
    const std::optional<std::uint64_t> theirs = decode_key(keys[r]);
    if (!theirs) {
      throw std::runtime_error("rank " + std::to_string(r) +
                               " did not fly this Monte Carlo: the ranks took different paths through the command");
    }
    if (*theirs != key) {
      throw std::runtime_error("rank " + std::to_string(r) + " flew other paths, runs or seeds than rank " +
                               std::to_string(group.rank()) +
                               ": the ranks planned differently (e.g. a planning time limit hit on one of them)");
    }
  }
  RankShare mine;
  mine.runs_s = runs_s;
  mine.key = key;
  mine.out_of_memory = out_of_memory;
  mine.peak_accounted_bytes = peak;
  if (failure) {
    mine.failed = true;
    try {
      std::rethrow_exception(failure);
    } catch (const model::InputError& e) {
      mine.input_error = true;
      mine.failure = e.what();
    } catch (const std::exception& e) {
      mine.failure = e.what();
    } catch (...) {
      mine.failure = "a run failed";
    }
  }
  for (std::size_t slot = 0; slot < done.size(); ++slot)
    if (done[slot]) mine.runs.emplace_back(slot, results[slot]);
  const auto exchange_start = std::chrono::steady_clock::now();
  const std::vector<std::string> shares = group.all_gather(encode_share(mine));
  cost.exchange_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - exchange_start).count();
  for (const auto& s : shares) cost.bytes += s.size();
  for (std::size_t r = 0; r < shares.size(); ++r) {
    if (static_cast<int>(r) == group.rank()) continue;
    RankShare theirs;
    try {
      theirs = decode_share(shares[r]);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("rank " + std::to_string(r) + " sent no share of the runs (" + e.what() + ")");
    }
    if (theirs.key != key) throw std::runtime_error("rank " + std::to_string(r) + " sent a share of another key");
    if (theirs.failed && !failure) {
      const std::string what = "rank " + std::to_string(r) + ": " + theirs.failure;
      failure = theirs.input_error ? std::make_exception_ptr(model::InputError(theirs.failure))
                                   : std::make_exception_ptr(std::runtime_error(what));
    }
    cost.slowest_runs_s = std::max(cost.slowest_runs_s, theirs.runs_s);
    out_of_memory = out_of_memory || theirs.out_of_memory;
    peak = std::max(peak, theirs.peak_accounted_bytes);
    for (const auto& [slot, run] : theirs.runs) {
      if (slot >= results.size()) throw std::runtime_error("rank " + std::to_string(r) + " sent a run out of range");
      results[slot] = run;
      done[slot] = 1;
    }
  }
  return cost;
}

}  // namespace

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
  // This process's runs: every run, or every size-th from its rank when spread over processes.
  RankGroup* const group = config.ranks && config.ranks->size() > 1 && !config.inspect ? config.ranks : nullptr;
  const std::size_t first_run = group ? static_cast<std::size_t>(group->rank()) : 0;
  const std::size_t run_stride = group ? static_cast<std::size_t>(group->size()) : 1;
  const std::size_t own_runs = first_run < runs ? (runs - first_run + run_stride - 1) / run_stride : 0;
  const std::size_t own_jobs = cases.size() * own_runs;
  unsigned threads = config.threads > 0 ? config.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(own_jobs, 1)));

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

  const auto runs_start = Clock::now();
  ProgressBar progress(own_jobs, config.progress && (!group || group->rank() == 0));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto past_deadline = [&] { return config.deadline && Clock::now() + coverage_reserve >= *config.deadline; };
  auto worker = [&] {
    for (std::size_t job = next++; job < own_jobs; job = next++) {
      // Run i of every case before run i + 1 (paired seeds complete together); stored at case * runs + i.
      const std::size_t c = job % cases.size();
      const std::size_t i = first_run + run_stride * (job / cases.size());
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
          next = own_jobs;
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
        next = own_jobs;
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
  if (group) {
    const double runs_s = std::chrono::duration<double>(Clock::now() - runs_start).count();
    out.exchange = exchange_shares(*group, monte_carlo_key(cases, config.runs, config.seed), runs_s, failure,
                                   out_of_memory, peak, results, done);
  }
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
