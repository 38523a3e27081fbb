#pragma once
// The certificate checks its model (issue 14): the certified plan's path flown in the simulated vehicle (the
// mission's, sim_scenario.hpp) on seeds 1..N, as `auvplan simulate --runs N --seed 1`, and per leg whether the true
// across-track offset from the planned line stayed within the plan's 3-sigma (the mission's navigation numbers,
// sim/leg_diagnostics.hpp), with the coverage and the flown against the planned operation time. The certificate's
// coverage claim rests on that model: where it does not hold (fewer than 99 % of the legs within the planned
// 3-sigma, or the flown time off by more than 2 %), the plan is not certified, with the reason. A check a limit cut
// short claims nothing either way. It flies a path to decide something, so it sits in planner/cli
// (docs/architecture.md); planner/system only writes what it found.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator/mission.hpp"
#include "generator/path.hpp"
#include "sim/monte_carlo.hpp"

namespace auvplan::cli {

struct ModelCheckThresholds {
  double legs_within_percent = 99.0;  // at least this share of legs inside the planned 3-sigma
  double time_error_percent = 2.0;    // the mean flown operation time within this of the planned
};

struct ModelCheck {
  enum class Verdict { Holds, DoesNotHold, Stopped, Skipped };
  Verdict verdict = Verdict::Skipped;
  int runs = 0;            // asked
  int runs_completed = 0;  // before a limit, if one stopped them
  std::uint64_t seed = 1;
  std::string stopped_by = "none";  // "timeout" / "memory"
  int legs = 0;                     // sonar-on legs over all completed runs
  int legs_within = 0;              // of them, inside the planned 3-sigma all along
  double coverage_mean = 0.0;       // fractions
  double coverage_min = 0.0;
  double planned_time_s = 0.0;
  double flown_time_mean_s = 0.0;
  double flown_time_max_s = 0.0;
  int runs_incomplete = 0;  // runs the simulation's own time limit stopped
  ModelCheckThresholds thresholds;
  std::vector<std::string> reasons;  // why it does not hold, or why it claims nothing
  // Parts of the plan's model the simulated vehicle does not test (the contact revisits: it images the contacts
  // but fuses nothing from them), said beside the verdict rather than left to be assumed.
  std::vector<std::string> untested;
  double legs_within_percent() const { return legs > 0 ? 100.0 * legs_within / legs : 0.0; }
  double time_error_percent() const {
    return planned_time_s > 0.0 ? 100.0 * (flown_time_mean_s - planned_time_s) / planned_time_s : 0.0;
  }
};

std::string to_string(ModelCheck::Verdict v);

// `runs` 0: skipped. `config`'s deadline and memory bound the runs (its runs and seed are set here).
ModelCheck check_model(const generator::Mission& mission, const generator::Path& path, double planned_time_s, int runs,
                       sim::MonteCarloConfig config, const ModelCheckThresholds& thresholds = {});

nlohmann::json model_check_json(const ModelCheck& check);

// One line for the terminal: the figures and the verdict.
std::string model_check_text(const ModelCheck& check);

}  // namespace auvplan::cli
