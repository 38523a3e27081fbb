#pragma once
// Reports of a Monte Carlo batch: a text table like the thesis's table 6-1, JSON, and SVG plots (one run's planned,
// true and estimated trajectories over the covered and uncovered parts of the area, as figure 6-6; a histogram of
// the coverage of every path).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator/path.hpp"
#include "sim/coverage.hpp"
#include "sim/monte_carlo.hpp"

namespace auvplan::sim {

std::string format_table(const std::vector<MonteCarloSummary>& summaries);

// {"name": {coverage_mean, coverage_min, coverage_p5 (percent), estimated_coverage_mean, runs_full, runs_below_96,
//  runs_incomplete, operation_time_mean_s, coverage_mean_stderr (percent points), runs_full_ci95 ([low, high] percent
//  of runs, Clopper-Pearson), runs: [{seed, coverage, estimated_coverage, operation_time_s}]}}
nlohmann::json summaries_json(const std::vector<MonteCarloSummary>& summaries, bool with_runs);

std::string trajectory_svg(const Ring& area, const generator::Path& planned, const Trajectory& run,
                           const CoverageMap& map, const std::string& title);

std::string histogram_svg(const std::vector<MonteCarloSummary>& summaries);

}  // namespace auvplan::sim
