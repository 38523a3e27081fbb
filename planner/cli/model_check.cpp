#include "planner/cli/model_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "planner/cli/sim_scenario.hpp"
#include "sim/leg_diagnostics.hpp"

namespace auvplan::cli {

std::string to_string(ModelCheck::Verdict v) {
  switch (v) {
    case ModelCheck::Verdict::Holds:
      return "holds";
    case ModelCheck::Verdict::DoesNotHold:
      return "does not hold";
    case ModelCheck::Verdict::Stopped:
      return "stopped";
    case ModelCheck::Verdict::Skipped:
      return "skipped";
  }
  return "skipped";
}

namespace {

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[200];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

// The plan's 3-sigma as the planner has it: the mission's start uncertainty and growth, reset to the fix's
// uncertainty at every GPS hold (generator/navigation_model.hpp fills these from the sensors when they are propagated).
sim::PlannedUncertaintyModel planned_model(const generator::Mission& m) {
  return {m.navigation.initial_uncertainty_m, m.navigation.growth_straight_per_m, m.navigation.growth_turning_per_m,
          m.gps.fix_uncertainty_m};
}

}  // namespace

ModelCheck check_model(const generator::Mission& mission, const generator::Path& path, double planned_time_s, int runs,
                       sim::MonteCarloConfig config, const ModelCheckThresholds& thresholds) {
  ModelCheck out;
  out.runs = runs;
  out.seed = 1;
  out.planned_time_s = planned_time_s;
  out.thresholds = thresholds;
  if (runs <= 0) {
    out.reasons.push_back("not run (--model-check 0)");
    return out;
  }
  std::set<std::string> revisits;
  for (const generator::PathSegment& segment : path.segments)
    if (segment.activity == generator::Activity::Revisit) revisits.insert(segment.action);
  if (!revisits.empty()) {
    out.untested.push_back(
        std::to_string(revisits.size()) + " contact revisit" + (revisits.size() == 1 ? "" : "s") +
        " (SLAM): the plan's model resets the uncertainty there, the simulated vehicle images the contacts but fuses "
        "nothing from them, and its legs are compared with the 3-sigma grown since the last GPS fix");
  }
  config.runs = runs;
  config.seed = out.seed;
  // Per run, how many legs and how many inside the planned 3-sigma: each run writes its own slot.
  struct LegCount {
    int legs = 0, within = 0;
  };
  std::vector<LegCount> counts(static_cast<std::size_t>(runs));
  const sim::PlannedUncertaintyModel model = planned_model(mission);
  config.inspect = [&](std::size_t, std::size_t run, const sim::Trajectory& t) {
    const sim::RunDiagnostics d = sim::diagnose_run(path, t, sim::CoverageMap{}, model);
    counts[run] = {static_cast<int>(d.legs.size()), static_cast<int>(d.legs.size()) - d.legs_outside_plan};
  };
  const sim::BoundedMonteCarlo mc =
      sim::run_monte_carlo_bounded({{"certified_plan", path}}, scenario_of(mission), config);
  out.runs_completed = mc.runs_completed;
  out.stopped_by = mc.stopped == sim::BoundedMonteCarlo::Stop::Timeout  ? "timeout"
                   : mc.stopped == sim::BoundedMonteCarlo::Stop::Memory ? "memory"
                                                                        : "none";
  if (mc.stopped != sim::BoundedMonteCarlo::Stop::None) {
    out.verdict = ModelCheck::Verdict::Stopped;
    out.reasons.push_back("the " + std::string(out.stopped_by == "memory" ? "memory" : "time") +
                          " limit stopped it after " + std::to_string(mc.runs_completed) + " of " +
                          std::to_string(runs) + " runs: it claims nothing");
    return out;
  }
  const sim::MonteCarloSummary& s = mc.summaries.front();
  for (int i = 0; i < out.runs_completed; ++i) {
    out.legs += counts[static_cast<std::size_t>(i)].legs;
    out.legs_within += counts[static_cast<std::size_t>(i)].within;
  }
  out.coverage_mean = s.coverage_mean;
  out.coverage_min = s.coverage_min;
  out.flown_time_mean_s = s.operation_time_mean_s;
  for (const auto& r : s.runs) out.flown_time_max_s = std::max(out.flown_time_max_s, r.operation_time_s);
  out.runs_incomplete = s.runs_incomplete;
  if (out.legs > 0 && out.legs_within_percent() < thresholds.legs_within_percent) {
    out.reasons.push_back(fmt("%.1f %% of the legs (", out.legs_within_percent()) + std::to_string(out.legs_within) +
                          " of " + std::to_string(out.legs) +
                          fmt(") kept their true across-track offset within the planned 3-sigma, below %.0f %%: the "
                              "mission's navigation numbers understate the vehicle's error",
                              thresholds.legs_within_percent));
  }
  if (std::abs(out.time_error_percent()) > thresholds.time_error_percent) {
    out.reasons.push_back(fmt("the flown operation time (%.1f s, mean) is %+.2f %% off the planned ",
                              out.flown_time_mean_s, out.time_error_percent()) +
                          fmt("%.1f s, beyond %.0f %%", planned_time_s, thresholds.time_error_percent));
  }
  if (out.runs_incomplete > 0) {
    out.reasons.push_back(std::to_string(out.runs_incomplete) + " of " + std::to_string(out.runs_completed) +
                          " runs did not finish the path within the simulation's time limit");
  }
  out.verdict = out.reasons.empty() ? ModelCheck::Verdict::Holds : ModelCheck::Verdict::DoesNotHold;
  return out;
}

nlohmann::json model_check_json(const ModelCheck& c) {
  nlohmann::json j{{"verdict", to_string(c.verdict)},
                   {"method",
                    "the certified plan's path flown in the simulated vehicle built from the mission; per "
                    "leg, the true across-track offset from the planned line against the plan's 3-sigma "
                    "(the mission's navigation numbers, reset at GPS fixes; sim/leg_diagnostics.hpp)"},
                   {"runs", c.runs},
                   {"runs_completed", c.runs_completed},
                   {"seed", c.seed},
                   {"stopped_by", c.stopped_by},
                   {"thresholds",
                    {{"legs_within_percent", c.thresholds.legs_within_percent},
                     {"time_error_percent", c.thresholds.time_error_percent}}},
                   {"reasons", c.reasons},
                   {"untested", c.untested}};
  if (c.verdict == ModelCheck::Verdict::Holds || c.verdict == ModelCheck::Verdict::DoesNotHold) {
    j["legs"] = c.legs;
    j["legs_within_3sigma"] = c.legs_within;
    j["legs_within_percent"] = c.legs_within_percent();
    j["coverage_mean_percent"] = 100.0 * c.coverage_mean;
    j["coverage_min_percent"] = 100.0 * c.coverage_min;
    j["planned_operation_time_s"] = c.planned_time_s;
    j["flown_operation_time_mean_s"] = c.flown_time_mean_s;
    j["flown_operation_time_max_s"] = c.flown_time_max_s;
    j["time_error_percent"] = c.time_error_percent();
    j["runs_incomplete"] = c.runs_incomplete;
  }
  return j;
}

std::string model_check_text(const ModelCheck& c) {
  if (c.verdict == ModelCheck::Verdict::Skipped) return "model check: skipped\n";
  if (c.verdict == ModelCheck::Verdict::Stopped) return "model check: stopped (" + c.reasons.front() + ")\n";
  return "model check (" + std::to_string(c.runs_completed) + " runs, seeds 1..): " + std::to_string(c.legs_within) +
         " of " + std::to_string(c.legs) +
         fmt(" legs within the planned 3-sigma (%.1f %%), coverage mean %.2f %%", c.legs_within_percent(),
             100.0 * c.coverage_mean) +
         fmt(", worst %.2f %%; flown %.1f s", 100.0 * c.coverage_min, c.flown_time_mean_s) +
         fmt(" against planned %.1f s (%+.2f %%): ", c.planned_time_s, c.time_error_percent()) + to_string(c.verdict) +
         (c.untested.empty() ? std::string() : "; not tested: " + c.untested.front()) + "\n";
}

}  // namespace auvplan::cli
