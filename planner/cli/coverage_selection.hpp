#pragma once
// A mission's coverage requirement (generator::CoverageRequirement) checked statistically (docs/system.md,
// "Coverage requirement"): the candidate paths are flown `runs` times each in the simulated vehicle, on the
// requirement's seeds (disjoint from `simulate`'s defaults, so the check and a later evaluation do not share runs),
// cheapest planned operation time first, and the first that meets the requirement is selected: the cheapest that
// does. The candidates are certified plans only (issue 15): plans of a survey domain, validated by the exact
// validator against their problem, whose domain's invariants are proven; the planning system's plan (along each
// edge the mission leaves free) and the lane model's. The thesis's model (eq. 4-1) cannot certify such a
// requirement (docs/simulation.md, "What a lane must absorb"); the runs are the evidence that can, with their
// sampling error stated (Clopper-Pearson interval).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "generator/mission.hpp"
#include "generator/path.hpp"
#include "planner/system/planning_system.hpp"
#include "sim/monte_carlo.hpp"

namespace auvplan::cli {

struct CoverageCandidate {
  std::string name;   // "certified_plan", "certified_plan_other_edge", "lane_plan"
  std::string basis;  // what vouches for the path besides the simulation
  generator::Path path;
};

struct CandidateNotApplicable {
  std::string name;
  std::string reason;
};

struct CandidateVerdict {
  std::string name;
  std::string basis;
  generator::Path path;
  double planned_operation_time_s = 0.0;
  sim::MonteCarloSummary summary;  // the requirement's runs and seeds
  int runs_full = 0;               // runs at >= the requirement's full_threshold_percent
  double full_low = 0.0;           // exact 95 % interval of the probability that a run is full
  double full_high = 1.0;
  // The exact one-sided 95 % upper bound on the rate of runs below full_threshold_percent (sim/confidence.hpp).
  double below_rate_upper = 1.0;
  bool meets = false;
  std::string shortfall;  // why not, e.g. "mean 99.124 % < 99.9 %"; empty when it meets
};

struct CoverageSelection {
  generator::CoverageRequirement requirement;
  std::vector<CandidateVerdict> evaluated;  // in the order flown (cheapest planned operation time first)
  std::vector<CandidateNotApplicable> not_applicable;
  std::optional<std::size_t> chosen;  // into `evaluated`: the cheapest that meets the requirement
  bool stopped_by_limit = false;      // a time or memory limit cut the runs short: nothing more is claimed
  // The least planned operation time of the candidates above the requirement's max_operation_time_s, if any.
  std::optional<double> cheapest_over_time_bound_s;
  // The statistical claim asked for: the rate of runs below full_threshold_percent bounded by `target_failure_rate`
  // at 95 % confidence, which needs `runs_needed` runs none of them below (--target-failure-rate, or else
  // 1 - full_runs_percent; absent when that is not in (0, 1)).
  std::optional<double> target_failure_rate;
  std::string target_source;  // "--target-failure-rate" or "full_runs_percent"
  int runs_needed = 0;

  const CandidateVerdict* selected() const { return chosen ? &evaluated[*chosen] : nullptr; }
};

struct CertifiedPath {
  std::string name;  // "certified_plan" (the mission's leg direction), "certified_plan_other_edge", "lane_plan"
  generator::Path path;
  std::string basis;  // what certifies it; empty: a plan of the planning system under the thesis's model
};

// The mission with its legs along the other edge of the bounding rectangle (a candidate when the mission file does
// not say which edge). Planning it may fail where the mission's own direction does not (an area no wider than a
// swath across the new legs): the caller lists that candidate as not applicable.
generator::Mission with_other_orientation(const generator::Mission& mission);

// The mission planned with its legs along the other edge, when the mission file does not fix the edge: a validated
// plan is added to `certified` as "certified_plan_other_edge" and kept in `result`; a failure (no plan, an
// impossible layout) is added to `not_applicable` with the reason.
struct OtherEdgePlan {
  generator::Mission mission;
  std::optional<system::SystemResult> result;
};
OtherEdgePlan plan_other_edge(const generator::Mission& mission, const system::SystemOptions& options,
                              std::vector<CertifiedPath>& certified,
                              std::vector<CandidateNotApplicable>& not_applicable);

// The candidates: the certified plans' paths, each with what vouches for it.
std::vector<CoverageCandidate> coverage_candidates(const std::vector<CertifiedPath>& certified);

// Whether a sample meets the requirement; `shortfall` receives the reasons when not.
bool meets_requirement(const std::vector<sim::RunResult>& runs, const generator::CoverageRequirement& requirement,
                       std::string* shortfall = nullptr);

// Flies the candidates, cheapest planned operation time first, until one meets the requirement. `config` gives the
// threads, progress, deadline, memory bound and ranks; its runs and seed are the requirement's. `target_failure_rate`
// (0 < rate < 1) is the claim to state (CoverageSelection::target_failure_rate); it does not change the selection.
CoverageSelection select_for_coverage(std::vector<CoverageCandidate> candidates,
                                      std::vector<CandidateNotApplicable> not_applicable,
                                      const generator::CoverageRequirement& requirement,
                                      const sim::SurveyScenario& scenario, sim::MonteCarloConfig config,
                                      std::optional<double> target_failure_rate = std::nullopt);

// {"requirement": {...}, "admitted": the rule, "verdict": "met" | "not met" | "stopped", "selected": name | null,
//  "why": the reason for the verdict,
//  "candidates": [{name, basis, planned_operation_time_s, coverage_mean, coverage_mean_stderr, coverage_min,
//  runs, runs_full, runs_full_ci95, runs_below_threshold, below_threshold_upper95, meets, shortfall, and
//  meets_target_bound with a target}], "statistical_claim": {...} with a target, "not_applicable": [{name, reason}]}
nlohmann::json selection_json(const CoverageSelection& selection);

}  // namespace auvplan::cli
