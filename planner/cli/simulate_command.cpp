// auvplan simulate: the planning system's path for a mission (and the baseline lawnmower of the same mission) flown
// N times by the simulated vehicle (sim/), with coverage from the true trajectories: table 6-1 of the thesis.
// --time-limit bounds the whole command (planning gets at most half of it), --memory-limit the planning's searches
// (as plan's) and the results and the traces in flight (sim::MonteCarloConfig); a limit that stops the runs reports the
// runs completed so far (runs_completed, stopped_by "timeout" / "memory") and exits 1 (docs/reliability.md).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "generator/lawnmower.hpp"
#include "generator/mission.hpp"
#include "model/error.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/coverage_selection.hpp"
#include "planner/cli/lane_candidate.hpp"
#include "planner/cli/mpi_ranks.hpp"
#include "planner/cli/navigation_summary.hpp"
#include "planner/cli/output.hpp"
#include "planner/cli/resource_limits.hpp"
#include "planner/cli/sim_scenario.hpp"
#include "planner/system/lane_planning.hpp"
#include "planner/system/planning_system.hpp"
#include "sim/confidence.hpp"
#include "sim/leg_diagnostics.hpp"
#include "sim/monte_carlo.hpp"
#include "sim/report.hpp"

namespace auvplan::cli {

namespace {

// The share of --memory-limit kept from the Task Planner's searches for the work after them (the final realisation
// and its validation, the coverage check, the certificate, the outputs), which cannot be interrupted.
constexpr double kAfterSearchReserve = 0.1;

struct SimulateOptions {
  std::string mission;
  int runs = 100;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  std::string baseline = "lawnmower";
  std::string directory;
  bool json = false;
  double noise_scale = 1.0;
  double planning_time_s = 4.0;
  int diagnose = 0;
  bool lanes = false;
  std::optional<double> target_failure_rate;  // --target-failure-rate: the claim to state (sim/confidence.hpp)
  LimitOptions limits{.time_limit_s = 3600.0};
};

// --diagnose K: where the first K runs of each path lost coverage (stderr): per leg the true across-track offset
// against the plan's 3-sigma model and the filter's 3-sigma, the uncovered area by place, and the navigation error's
// 3-sigma against the distance since the start or the last fix over those runs, and the 3-sigma of the lanes' opening
// at their two ends (sim::LaneOpeningProfile).
void print_diagnostics(const generator::Mission& m, const std::vector<sim::MonteCarloCase>& cases,
                       const sim::SurveyScenario& scenario, const SimulateOptions& o) {
  const sim::PlannedUncertaintyModel model{m.navigation.initial_uncertainty_m, m.navigation.growth_straight_per_m,
                                           m.navigation.growth_turning_per_m, m.gps.fix_uncertainty_m};
  for (const auto& c : cases) {
    sim::NavigationErrorProfile profile;
    sim::LaneOpeningProfile lanes;
    sim::LossBreakdown loss;
    int outside_plan = 0, outside_filter = 0, legs = 0;
    for (int i = 0; i < o.diagnose; ++i) {
      sim::Trajectory t;
      const sim::RunResult r = sim::evaluate_run(c.path, scenario, o.seed + static_cast<std::uint64_t>(i), &t);
      sim::CoverageMap map;
      sim::scenario_coverage(scenario, sim::swath_polygons(t, scenario.swath, sim::TrackSource::True), &map);
      const sim::RunDiagnostics d = sim::diagnose_run(c.path, t, map, model);
      std::cerr << c.name << " seed " << r.seed << ": coverage " << 100.0 * r.coverage << " %, "
                << sim::format_diagnostics(d);
      profile.add(c.path, t);
      lanes.add(c.path, d);
      loss.between_legs_m2 += d.loss.between_legs_m2 / o.diagnose;
      loss.outer_edges_m2 += d.loss.outer_edges_m2 / o.diagnose;
      loss.leg_ends_m2 += d.loss.leg_ends_m2 / o.diagnose;
      outside_plan += d.legs_outside_plan;
      outside_filter += d.legs_outside_filter;
      legs += static_cast<int>(d.legs.size());
    }
    std::cerr << c.name << ", " << o.diagnose << " runs: mean uncovered " << loss.total_m2() << " m2 (between legs "
              << loss.between_legs_m2 << ", outer edges " << loss.outer_edges_m2 << ", leg ends " << loss.leg_ends_m2
              << "); legs outside the plan's 3-sigma " << outside_plan << " of " << legs
              << ", outside the filter's 3-sigma at the end " << outside_filter << "\n"
              << profile.format() << lanes.format();
  }
}

// Under mpirun (rank 0, stderr): what spreading the runs cost: the waiting for the slowest rank, then the exchange
// of the shares, given per run for the scaling estimate (docs/benchmarks.md, "Monte Carlo on MPI").
void print_exchange_cost(const sim::BoundedMonteCarlo::Exchange& e, std::size_t runs) {
  std::fprintf(stderr,
               "auvplan: %d ranks: runs %.3f s on rank 0, %.3f s on the slowest; then waiting %.4f s, exchange "
               "%.4f s (%.2f us per run, %zu bytes)\n",
               e.ranks, e.own_runs_s, e.slowest_runs_s, e.waiting_s, e.exchange_s,
               1e6 * e.exchange_s / static_cast<double>(std::max<std::size_t>(runs, 1)), e.bytes);
}

// --target-failure-rate R: the runs a claim "at most R of missions are not full, at 95 % confidence" needs (none of
// them below 99.5 %), and whether each path's sample already supports it.
nlohmann::json claim_json(double target, const std::vector<sim::MonteCarloSummary>& summaries) {
  nlohmann::json paths = nlohmann::json::object();
  for (const auto& s : summaries) {
    if (s.runs.empty()) continue;
    paths[s.name] = {{"runs_not_full", static_cast<int>(s.runs.size()) - s.runs_full},
                     {"runs_not_full_upper95", 100.0 * s.not_full_rate_upper},
                     {"meets_target_bound", s.not_full_rate_upper <= target}};
  }
  return {{"target_failure_rate", target},
          {"confidence", 0.95},
          {"method", "exact (Clopper-Pearson) one-sided upper bound on the rate of runs below 99.5 % coverage"},
          {"runs_needed", sim::runs_needed_for_bound_95(target)},
          {"paths", paths}};
}

int run_simulate(const SimulateOptions& o) {
  const ResourceLimits limits(o.limits);
  const auto t0 = std::chrono::steady_clock::now();
  if (o.runs < 1) throw model::InputError("--runs must be at least 1");
  if (o.baseline != "lawnmower" && o.baseline != "none") {
    throw model::InputError("--baseline must be 'lawnmower' or 'none', not '" + o.baseline + "'");
  }
  if (!(o.noise_scale >= 0.0)) throw model::InputError("--noise-scale must be a non-negative number");
  if (o.target_failure_rate && !(*o.target_failure_rate > 0.0 && *o.target_failure_rate < 1.0))
    throw model::InputError("--target-failure-rate must be a fraction between 0 and 1 (e.g. 0.001)");
  const generator::Mission mission = generator::load_mission(o.mission);
  system::SystemOptions planning;
  planning.time_limit_s = std::min(o.planning_time_s, 0.5 * limits.left_s());
  planning.search_memory_bytes = limits.memory_limit_bytes();
  planning.resident_bytes = resident_bytes;  // the process's RSS: the generation, grounding and realisations count
  planning.process_memory_limit_bytes = limits.memory_before(kAfterSearchReserve);
  const system::SystemResult planned = system::plan_mission(mission, planning);
  if (planned.status != system::SystemResult::Status::Planned || !planned.final) {
    std::cerr << "auvplan: no plan: " << planned.explanation << "\n";
    return kNo;
  }
  // Only the path of a plan the exact validator accepted is flown (docs/reliability.md), as `plan` writes only such.
  const system::Realisation& final = *planned.final;
  if (!final.validation || !final.validation->valid) {
    throw std::logic_error("the final plan " +
                           (final.validation ? "fails the exact validator (" + final.validation->summary() + ")"
                                             : std::string("was not validated")) +
                           "; not simulated");
  }
  const sim::SurveyScenario scenario = scenario_of(mission, o.noise_scale);
  // The lane model's plan (planner/system/lane_planning.hpp): with --lanes flown beside the others, and with a
  // coverage requirement a certified candidate of it, as in `plan`.
  std::optional<system::LanePlan> lanes, lanes_turn_fixes;  // the second without mid-leg fixes, for comparison
  std::vector<CertifiedPath> certified{{"certified_plan", final.path, ""}};
  std::vector<CandidateNotApplicable> not_applicable;
  if (o.lanes || mission.coverage_requirement) {
    lanes = add_lane_candidate(mission, o.planning_time_s / 2.0, certified, not_applicable);
    if (o.lanes && !lanes) throw model::InputError(o.mission + ": --lanes: " + not_applicable.back().reason);
  }
  if (o.lanes) lanes_turn_fixes = system::plan_lanes(mission, o.planning_time_s / 2.0, 8, false);
  // A mission with a coverage requirement flies the path `plan` selects for it (the same runs on the
  // requirement's seeds, under the calibrated noise): the path an operator would fly.
  std::optional<CoverageSelection> selection;
  if (mission.coverage_requirement) {
    plan_other_edge(mission, planning, certified, not_applicable);
    sim::MonteCarloConfig check{mission.coverage_requirement->runs, mission.coverage_requirement->seed,
                                threads_per_process(o.threads), true};
    check.ranks = process_ranks();
    check.deadline = limits.deadline_before(0.03);
    check.memory_limit_bytes = std::max<std::size_t>(limits.memory_left_bytes(), 1);
    selection = select_for_coverage(coverage_candidates(certified), std::move(not_applicable),
                                    *mission.coverage_requirement, scenario_of(mission), check, o.target_failure_rate);
  }
  const CandidateVerdict* selected = selection ? selection->selected() : nullptr;
  const std::string planned_name = selected ? selected->name : "certified_plan";
  std::vector<sim::MonteCarloCase> cases{{"planned", selected ? selected->path : final.path}};
  if (o.baseline == "lawnmower") cases.push_back({"lawnmower", generator::lawnmower_path(mission)});
  if (o.lanes) cases.push_back({"lane_plan", lanes->path.path});
  if (lanes_turn_fixes && lanes_turn_fixes->solved)
    cases.push_back({"lane_plan_turn_fixes", lanes_turn_fixes->path.path});

  sim::MonteCarloConfig config{o.runs, o.seed, threads_per_process(o.threads), true};
  config.ranks = process_ranks();                  // under mpirun: run i on rank i % N, every rank gets every result
  config.deadline = limits.deadline_before(0.03);  // a run ending there still computes its coverage
  config.memory_limit_bytes = limits.memory_left_bytes();
  if (config.memory_limit_bytes == 0) config.memory_limit_bytes = 1;  // none left: no run fits
  const sim::BoundedMonteCarlo bounded = sim::run_monte_carlo_bounded(cases, scenario, config);
  const auto& summaries = bounded.summaries;
  if (bounded.exchange) print_exchange_cost(*bounded.exchange, static_cast<std::size_t>(o.runs) * cases.size());
  const Stop stopped = bounded.stopped == sim::BoundedMonteCarlo::Stop::Timeout  ? Stop::Timeout
                       : bounded.stopped == sim::BoundedMonteCarlo::Stop::Memory ? Stop::Memory
                                                                                 : Stop::None;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json out = {{"runs", o.runs},
                        {"runs_completed", bounded.runs_completed},
                        {"accounted_mib", static_cast<double>(bounded.peak_accounted_bytes) / (1024.0 * 1024.0)},
                        {"seed", o.seed},
                        {"noise_scale", o.noise_scale},
                        {"paths", sim::summaries_json(summaries, false)},
                        {"planned_path", planned_name},
                        {"wall_s", wall}};
  if (selection) out["coverage_requirement"] = selection_json(*selection);
  if (lanes) out["lane_plan"] = lane_plan_json(*lanes);
  if (lanes_turn_fixes) {
    out["lane_plan_turn_fixes"] =
        lanes_turn_fixes->solved ? lane_plan_json(*lanes_turn_fixes) : nlohmann::json{{"solved", false}};
  }
  if (const auto t = system::operation_time_s(final)) out["certified_plan_operation_time_s"] = *t;
  out["certified_plan_legs"] = final.legs.size();
  if (o.target_failure_rate) out["statistical_claim"] = claim_json(*o.target_failure_rate, summaries);
  out["navigation"] = navigation_summary(mission);
  if (!o.directory.empty() && writes_outputs()) {
    std::error_code ec;
    std::filesystem::create_directories(o.directory, ec);
    if (ec) throw model::InputError(o.directory + ": cannot create the output directory: " + ec.message());
    const auto file = [&](const std::string& name) { return (std::filesystem::path(o.directory) / name).string(); };
    nlohmann::json full = out;
    full["paths"] = sim::summaries_json(summaries, true);
    write_text_output(file("simulation.json"), full.dump(2) + "\n");
    write_text_output(file("coverage_histogram.svg"), sim::histogram_svg(summaries));
    for (const auto& c : cases) {  // the first run (seed S) of each path, as figure 6-6 (not after a limit)
      if (stopped != Stop::None) break;
      sim::Trajectory t;
      sim::evaluate_run(c.path, scenario, o.seed, &t);
      sim::CoverageMap map;
      const auto cover =
          sim::scenario_coverage(scenario, sim::swath_polygons(t, scenario.swath, sim::TrackSource::True), &map);
      const std::string title = c.name + ", seed " + std::to_string(o.seed) + ": " +
                                std::to_string(100.0 * cover.fraction()).substr(0, 5) + " % covered";
      write_text_output(file("trajectory_" + c.name + ".svg"),
                        sim::trajectory_svg(scenario.area, c.path, t, map, title));
    }
  }
  if (o.diagnose > 0 && stopped == Stop::None && writes_outputs()) print_diagnostics(mission, cases, scenario, o);
  out.update(limits.report(stopped));
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    // The exit status 1 of a stopped run says why on stderr too (JSON readers may not look at "stopped_by").
    if (stopped != Stop::None)
      std::cerr << "auvplan: simulate: stopped by the " << (stopped == Stop::Timeout ? "time" : "memory")
                << " limit after " << bounded.runs_completed << " of " << o.runs << " runs\n";
  } else {
    if (selection) {
      const std::string why = selected ? "the cheapest candidate meeting the mission's coverage requirement on seeds " +
                                             std::to_string(selection->requirement.seed) + ".."
                              : selection->stopped_by_limit ? "a limit stopped the check of the coverage requirement"
                                                            : "no candidate met the mission's coverage requirement";
      std::cout << "planned = " << planned_name << " (" << why << ")\n";
    }
    std::cout << navigation_line(mission) << "\n"
              << sim::format_table(summaries) << "wall time " << wall << " s for " << bounded.runs_completed
              << " runs of " << cases.size() << " path(s)\n";
    if (o.target_failure_rate) {
      const nlohmann::json claim = claim_json(*o.target_failure_rate, summaries);
      std::cout << "claim: <= " << 100.0 * *o.target_failure_rate << " % of runs below 99.5 % at 95 % confidence needs "
                << claim["runs_needed"].get<int>() << " runs with none below;";
      for (const auto& [name, p] : claim["paths"].items())
        std::cout << " " << name << (p["meets_target_bound"].get<bool>() ? " supports it" : " does not yet");
      std::cout << "\n";
    }
    if (stopped != Stop::None)
      std::cout << "stopped by the " << (stopped == Stop::Timeout ? "time" : "memory") << " limit after "
                << bounded.runs_completed << " of " << o.runs << " runs\n";
  }
  return stopped == Stop::None ? kSuccess : kNo;
}

}  // namespace

void register_simulate_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "Fly the planned path (and the baseline lawnmower) N times in simulation");
  cmd->add_option("mission", options->mission, "Mission JSON (docs/mission-format.md)")->required();
  cmd->add_option("--runs", options->runs, "Number of runs per path (default 100)");
  cmd->add_option("--seed", options->seed, "Seed of run 0; run i uses seed + i (default 1)");
  cmd->add_option("--threads", options->threads,
                  "Worker threads (default: all cores; under mpirun, per rank: the cores over the node's ranks)");
  cmd->add_option("--baseline", options->baseline, "Baseline path: lawnmower (default) or none");
  cmd->add_option("--noise-scale", options->noise_scale,
                  "Multiply every sensor noise and the start position error by this (default 1)");
  cmd->add_option("--planning-time", options->planning_time_s, "Planning budget in seconds (default 4)");
  add_limit_options(*cmd, options->limits,
                    "Wall-clock limit in seconds for the whole command (planning gets at most half); the runs "
                    "completed so far are reported",
                    "Memory limit in MiB: the Task Planner's search and the runs' results and traces in flight get "
                    "what is left after reading the mission");
  cmd->add_option("-o,--output", options->directory, "Write simulation.json and SVG plots to this directory");
  cmd->add_option("--diagnose", options->diagnose,
                  "Print where the first K runs of each path lost coverage, per leg, to stderr (default 0)");
  cmd->add_flag("--lanes", options->lanes,
                "Also fly the lane model's plan (issue 15; docs/verification.md), the cheapest validated plan over "
                "its layouts within --planning-time, as path lane_plan, and the same without mid-leg fixes as "
                "lane_plan_turn_fixes");
  cmd->add_option("--target-failure-rate", options->target_failure_rate,
                  "State the claim 'at most this fraction of runs below 99.5 % (and below the coverage requirement's "
                  "threshold) at 95 % confidence': the runs it needs and whether each path supports it (e.g. 0.001)");
  cmd->add_flag("--json", options->json, "Print the summary as JSON");
  cmd->callback([options, &selected] { selected = [options] { return run_simulate(*options); }; });
}

}  // namespace auvplan::cli
