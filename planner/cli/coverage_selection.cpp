#include "planner/cli/coverage_selection.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "model/error.hpp"
#include "sim/confidence.hpp"

namespace auvplan::cli {

namespace {

// Percentages given in decimal (99.9) meet fractions computed in binary (0.999...) within this.
constexpr double kPercentTolerance = 1e-9;

int full_runs(const std::vector<sim::RunResult>& runs, double threshold_percent) {
  const double threshold = threshold_percent / 100.0;
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [&](const sim::RunResult& r) {
    return r.coverage >= threshold - kPercentTolerance / 100.0;
  }));
}

// The least number of full runs of n that is at least `percent` of n.
int required_full_runs(double percent, int n) {
  return static_cast<int>(std::ceil(percent / 100.0 * n - kPercentTolerance));
}

std::string format_percent(double value, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << value;
  return s.str();
}

// "value % < required %" with as many digits as it takes to tell the two apart.
std::string below(double value, double required) {
  int digits = 3;
  while (digits < 9 && format_percent(value, digits) == format_percent(required, digits)) ++digits;
  return format_percent(value, digits) + " % < " + format_percent(required, digits) + " %";
}

}  // namespace

generator::Mission with_other_orientation(const generator::Mission& mission) {
  generator::Mission other = mission;
  using Along = generator::GeneratorParameters::LegsAlong;
  other.parameters.legs_along =
      mission.parameters.legs_along == Along::LongestEdge ? Along::ShortestEdge : Along::LongestEdge;
  other.parameters.legs_along_given = true;
  return other;
}

OtherEdgePlan plan_other_edge(const generator::Mission& mission, const system::SystemOptions& options,
                              std::vector<CertifiedPath>& certified,
                              std::vector<CandidateNotApplicable>& not_applicable) {
  const std::string name = "certified_plan_other_edge";
  OtherEdgePlan out{with_other_orientation(mission), std::nullopt};
  if (mission.parameters.legs_along_given) return out;
  try {
    out.result = system::plan_mission(out.mission, options);
    const auto& r = *out.result;
    if (r.status == system::SystemResult::Status::Planned && r.final && r.final->validation &&
        r.final->validation->valid) {
      certified.push_back({name, r.final->path, ""});
    } else {
      not_applicable.push_back({name, r.explanation.empty() ? "no validated plan" : r.explanation});
      out.result.reset();
    }
  } catch (const model::InputError& e) {
    not_applicable.push_back({name, e.what()});
    out.result.reset();
  }
  return out;
}

std::vector<CoverageCandidate> coverage_candidates(const std::vector<CertifiedPath>& certified) {
  std::vector<CoverageCandidate> candidates;
  for (const auto& c : certified) {
    candidates.push_back(
        {c.name,
         c.basis.empty()
             ? "a plan of the planning system: validated and certified under the thesis's model (certificate)"
             : c.basis,
         c.path});
  }
  return candidates;
}

bool meets_requirement(const std::vector<sim::RunResult>& runs, const generator::CoverageRequirement& requirement,
                       std::string* shortfall) {
  if (runs.empty()) {
    if (shortfall) *shortfall = "no runs";
    return false;
  }
  double sum = 0.0;
  for (const auto& r : runs) sum += r.coverage;
  const double mean_percent = 100.0 * sum / static_cast<double>(runs.size());
  const int n = static_cast<int>(runs.size());
  const int full = full_runs(runs, requirement.full_threshold_percent);
  const int needed = required_full_runs(requirement.full_runs_percent, n);
  std::vector<std::string> reasons;
  if (mean_percent < requirement.mean_percent - kPercentTolerance) {
    reasons.push_back("mean " + below(mean_percent, requirement.mean_percent));
  }
  if (full < needed) {
    reasons.push_back(std::to_string(full) + " of " + std::to_string(n) +
                      " runs at >= " + format_percent(requirement.full_threshold_percent) + " % < the " +
                      std::to_string(needed) + " required (" + format_percent(requirement.full_runs_percent) + " %)");
  }
  if (shortfall) {
    shortfall->clear();
    for (std::size_t i = 0; i < reasons.size(); ++i) *shortfall += (i ? "; " : "") + reasons[i];
  }
  return reasons.empty();
}

CoverageSelection select_for_coverage(std::vector<CoverageCandidate> candidates,
                                      std::vector<CandidateNotApplicable> not_applicable,
                                      const generator::CoverageRequirement& requirement,
                                      const sim::SurveyScenario& scenario, sim::MonteCarloConfig config,
                                      std::optional<double> target_failure_rate) {
  CoverageSelection selection;
  selection.requirement = requirement;
  if (target_failure_rate) {
    if (!(*target_failure_rate > 0.0 && *target_failure_rate < 1.0))
      throw model::InputError("--target-failure-rate must be a fraction between 0 and 1 (e.g. 0.001)");
    selection.target_failure_rate = target_failure_rate;
    selection.target_source = "--target-failure-rate";
  } else if (const double implied = 1.0 - requirement.full_runs_percent / 100.0; implied > 0.0 && implied < 1.0) {
    selection.target_failure_rate = implied;
    selection.target_source = "full_runs_percent";
  }
  if (selection.target_failure_rate)
    selection.runs_needed = sim::runs_needed_for_bound_95(*selection.target_failure_rate);
  selection.not_applicable = std::move(not_applicable);
  // Cheapest planned operation time first; equal times keep the given order (the certified plan first).
  std::stable_sort(candidates.begin(), candidates.end(), [](const CoverageCandidate& a, const CoverageCandidate& b) {
    return a.path.duration_s() < b.path.duration_s();
  });
  config.runs = requirement.runs;
  config.seed = requirement.seed;
  for (auto& candidate : candidates) {
    if (requirement.max_operation_time_s && candidate.path.duration_s() > *requirement.max_operation_time_s) {
      selection.not_applicable.push_back(
          {candidate.name, "planned " + format_percent(candidate.path.duration_s(), 1) + " s > max_operation_time_s " +
                               format_percent(*requirement.max_operation_time_s, 1) + " s"});
      if (!selection.cheapest_over_time_bound_s) selection.cheapest_over_time_bound_s = candidate.path.duration_s();
      continue;  // the later ones are longer still, but each is listed with its time
    }
    const sim::BoundedMonteCarlo mc =
        sim::run_monte_carlo_bounded({{candidate.name, candidate.path}}, scenario, config);
    if (mc.stopped != sim::BoundedMonteCarlo::Stop::None) {
      selection.stopped_by_limit = true;  // a partial sample proves nothing about the requirement
      break;
    }
    CandidateVerdict v;
    v.name = candidate.name;
    v.basis = candidate.basis;
    v.planned_operation_time_s = candidate.path.duration_s();
    v.path = std::move(candidate.path);
    v.summary = mc.summaries.front();
    v.runs_full = full_runs(v.summary.runs, requirement.full_threshold_percent);
    const int n = static_cast<int>(v.summary.runs.size());
    std::tie(v.full_low, v.full_high) = sim::clopper_pearson_95(v.runs_full, n);
    v.below_rate_upper = sim::clopper_pearson_upper_95(n - v.runs_full, n);
    v.meets = meets_requirement(v.summary.runs, requirement, &v.shortfall);
    selection.evaluated.push_back(std::move(v));
    if (selection.evaluated.back().meets) {
      selection.chosen = selection.evaluated.size() - 1;
      break;
    }
  }
  return selection;
}

namespace {

nlohmann::json claim_json(const CoverageSelection& s) {
  if (!s.target_failure_rate) return nullptr;
  return {{"target_failure_rate", *s.target_failure_rate},
          {"target_from", s.target_source},
          {"confidence", 0.95},
          {"method",
           "exact (Clopper-Pearson) one-sided upper bound on the rate of runs below full_threshold_percent; "
           "runs_needed: the least number of runs, none of them below, whose bound is at most the target"},
          {"runs_needed", s.runs_needed},
          {"runs_flown", s.requirement.runs}};
}

// Why the verdict is what it is, in one sentence for the report.
std::string verdict_reason(const CoverageSelection& s) {
  if (const CandidateVerdict* chosen = s.selected()) {
    return chosen->name + ": the cheapest certified candidate by planned operation time (" +
           format_percent(chosen->planned_operation_time_s, 1) + " s) that meets the requirement on its " +
           std::to_string(s.requirement.runs) + " runs";
  }
  if (s.stopped_by_limit) return "a time or memory limit stopped the runs: nothing is claimed";
  std::string why =
      s.evaluated.empty() ? "no certified candidate was flown" : "no certified candidate flown meets the requirement";
  if (s.cheapest_over_time_bound_s) {
    why += "; the cheapest above max_operation_time_s " + format_percent(*s.requirement.max_operation_time_s, 1) +
           " s is planned at " + format_percent(*s.cheapest_over_time_bound_s, 1) + " s";
  }
  return why;
}

}  // namespace

nlohmann::json selection_json(const CoverageSelection& s) {
  const auto& q = s.requirement;
  nlohmann::json candidates = nlohmann::json::array();
  for (const auto& v : s.evaluated) {
    candidates.push_back({{"name", v.name},
                          {"basis", v.basis},
                          {"planned_operation_time_s", v.planned_operation_time_s},
                          {"operation_time_mean_s", v.summary.operation_time_mean_s},
                          {"coverage_mean", 100.0 * v.summary.coverage_mean},
                          {"coverage_mean_stderr", 100.0 * v.summary.coverage_mean_stderr},
                          {"coverage_min", 100.0 * v.summary.coverage_min},
                          {"runs", v.summary.runs.size()},
                          {"runs_full", v.runs_full},
                          {"runs_full_ci95", {100.0 * v.full_low, 100.0 * v.full_high}},
                          {"runs_below_threshold", v.summary.runs.size() - static_cast<std::size_t>(v.runs_full)},
                          {"below_threshold_upper95", 100.0 * v.below_rate_upper},
                          {"meets", v.meets},
                          {"shortfall", v.shortfall}});
    if (s.target_failure_rate) candidates.back()["meets_target_bound"] = v.below_rate_upper <= *s.target_failure_rate;
  }
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& n : s.not_applicable) skipped.push_back({{"name", n.name}, {"reason", n.reason}});
  const CandidateVerdict* chosen = s.selected();
  return {{"requirement",
           {{"mean_percent", q.mean_percent},
            {"full_runs_percent", q.full_runs_percent},
            {"full_threshold_percent", q.full_threshold_percent},
            {"runs", q.runs},
            {"seed", q.seed},
            {"max_operation_time_s",
             q.max_operation_time_s ? nlohmann::json(*q.max_operation_time_s) : nlohmann::json(nullptr)}}},
          {"method",
           "Monte Carlo in the simulated vehicle (docs/simulation.md), seeds seed .. seed + runs - 1, "
           "cheapest planned operation time first"},
          {"admitted",
           "certified plans only: plans of a survey domain validated by the exact validator against their problem, "
           "the domain's invariants proven"},
          {"verdict", chosen               ? "met"
                      : s.stopped_by_limit ? "stopped"
                                           : "not met"},
          {"selected", chosen ? nlohmann::json(chosen->name) : nlohmann::json(nullptr)},
          {"why", verdict_reason(s)},
          {"candidates", candidates},
          {"statistical_claim", claim_json(s)},
          {"not_applicable", skipped}};
}

}  // namespace auvplan::cli
