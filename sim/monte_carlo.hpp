#pragma once
// Monte Carlo over seeds: run i of every path uses seed base + i (so the paths meet the same sensor errors and
// currents, a paired comparison), runs are spread over threads, and each result is stored at its run index, so the
// numbers are the same bit for bit on any thread count. Summaries as in table 6-1 of the thesis.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "generator/path.hpp"
#include "sim/coverage.hpp"
#include "sim/rank_group.hpp"
#include "sim/simulation.hpp"
#include "sim/swaths.hpp"

namespace auvplan::sim {

struct SurveyScenario {
  Ring area;
  // The real region to count (issue 16: every area minus its holes minus the grown no-go zones); empty: `area`.
  std::vector<Region> region;
  SwathParams swath;
  SimulationParams simulation;
};

// Coverage of the scenario's region (its area polygon when it has none).
CoverageResult scenario_coverage(const SurveyScenario& scenario, const std::vector<Ring>& swaths,
                                 CoverageMap* map = nullptr);

struct RunResult {
  std::uint64_t seed = 0;
  double coverage = 0.0;            // fraction, from the true trajectory
  double estimated_coverage = 0.0;  // fraction, from the estimated trajectory
  double operation_time_s = 0.0;
  bool completed = false;
  bool aborted = false;         // stopped by a resource limit (not counted, see BoundedMonteCarlo)
  std::size_t trace_bytes = 0;  // the trace's capacity
  double coverage_s = 0.0;      // wall time of the two coverage computations (not interruptible)
};

struct MonteCarloSummary {
  std::string name;
  std::vector<RunResult> runs;
  double coverage_mean = 0.0;  // fractions
  double coverage_min = 0.0;
  double coverage_p5 = 0.0;  // 5th percentile, nearest rank
  double estimated_coverage_mean = 0.0;
  double operation_time_mean_s = 0.0;
  int runs_full = 0;        // coverage >= 99.5 %
  int runs_below_96 = 0;    // coverage < 96 %
  int runs_incomplete = 0;  // stopped by the time limit
  // How far the sample pins the path down: the standard error of coverage_mean (fraction; 0 for one run), and the
  // exact (Clopper-Pearson) two-sided 95 % interval of the probability that a run is full, from runs_full of n.
  double coverage_mean_stderr = 0.0;
  double full_probability_low = 0.0;
  double full_probability_high = 1.0;
  // The exact (Clopper-Pearson) one-sided 95 % upper bound on the rate of runs below 99.5 % (not full): the claim
  // "at most this share of missions miss full coverage" (confidence.hpp).
  double not_full_rate_upper = 1.0;
};

struct MonteCarloCase {
  std::string name;
  generator::Path path;
};

// Called with every run that completes (not one a limit stopped): the case's index, the run's index and its
// trajectory. Called from the worker threads at once: it must write only what belongs to that run.
using RunInspector = std::function<void(std::size_t case_index, std::size_t run, const Trajectory& trajectory)>;

struct MonteCarloConfig {
  int runs = 100;
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: all hardware threads
  bool progress = true;  // a bar on stderr when it is a terminal
  // Resource bounds (issue 7). No run starts after the deadline, and a run in flight there is stopped and dropped.
  // memory_limit_bytes (0: none) bounds what the runs hold: the results array and the traces in flight (each
  // counted with its capacity, checked every 500 steps; a run is started only if the largest trace so far, or the
  // first one's estimate from the path's duration, still fits).
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
  std::size_t memory_limit_bytes = 0;
  RunInspector inspect = nullptr;  // e.g. per-leg diagnostics (leg_diagnostics.hpp), which need the trajectory
  // Several processes (e.g. MPI ranks): run i is flown by the process of rank i % size, on its threads, and the
  // results are exchanged so that every process returns all of them, the same as one process would. The bounds are
  // each process's own; a process's progress bar only on rank 0. Ignored (every process flies every run) with
  // `inspect`, which must see every trajectory in its own process.
  RankGroup* ranks = nullptr;
};

struct BoundedMonteCarlo {
  enum class Stop { None, Timeout, Memory };
  Stop stopped = Stop::None;
  // Runs 0 .. runs_completed-1 of every path completed: the summaries hold exactly those (paired seeds).
  int runs_completed = 0;
  std::size_t peak_accounted_bytes = 0;  // results plus traces in flight, at most memory_limit_bytes
  std::vector<MonteCarloSummary> summaries;
  // Spread over several processes (MonteCarloConfig::ranks): what the exchange of the shares cost, for the
  // scaling estimate of docs/benchmarks.md. Timings only; nothing above depends on them.
  struct Exchange {
    int ranks = 1;
    double own_runs_s = 0.0;      // this process's share of the runs, wall time
    double slowest_runs_s = 0.0;  // the slowest process's share
    double waiting_s = 0.0;       // from the end of this process's share until every process had ended its own
    double exchange_s = 0.0;      // then the all-gather of the shares: the communication proper
    std::size_t bytes = 0;        // every process's share, added up
  };
  std::optional<Exchange> exchange;
};

// One run: simulate, then true and estimated coverage. `trajectory` receives the run if not null. With `abort`
// (simulation.hpp), a stopped run returns at once with `aborted` set.
RunResult evaluate_run(const generator::Path& path, const SurveyScenario& scenario, std::uint64_t seed,
                       Trajectory* trajectory = nullptr, const AbortCheck& abort = {});

MonteCarloSummary summarize(std::string name, std::vector<RunResult> runs);

// All runs of all cases; throws model::InputError for runs < 1 (and whatever a run throws).
std::vector<MonteCarloSummary> run_monte_carlo(const std::vector<MonteCarloCase>& cases, const SurveyScenario& scenario,
                                               const MonteCarloConfig& config);

// The same within config.deadline and config.memory_limit_bytes: the runs completed when a limit stopped it. Runs
// are started in the order run 0 of every case, run 1 of every case, ...
BoundedMonteCarlo run_monte_carlo_bounded(const std::vector<MonteCarloCase>& cases, const SurveyScenario& scenario,
                                          const MonteCarloConfig& config);

}  // namespace auvplan::sim
