// auvplan plan: the planning system end to end (section 3-2, Algorithm 3.1): a mission file in, a validated and
// certified plan out, with its path, the dispatcher's actions and a report (docs/system.md).
// --time-limit is the wall clock of the whole command: the planning system gets 90 % of what is left after reading
// the mission, the certificate's Z3 queries end at the limit; --memory-limit bounds the process: the Task Planner's
// searches stop before its resident memory passes 90 % of it, and the certificate's Z3 queries get what is left
// (docs/reliability.md).
// A mission with a coverage_requirement: the certified plan and the other candidates are flown in simulation on the
// requirement's seeds and the cheapest that meets it is selected (planner/cli/coverage_selection.hpp). The candidates
// are certified plans only: the planning system's (along each free edge) and the lane model's
// (planner/cli/lane_candidate.hpp). A selected lane plan is written as selected_* (its domain, problem and plan as
// PDDL, validated again from the files, its path, actions and vehicle plan) beside the certified plan's outputs.
// The certified plan is flown --model-check N times against the model its certificate rests on
// (planner/cli/model_check.hpp); where the model does not hold, the plan is not certified.
// The vehicle plan (vehicle_plan.imc) is written only if it passes imc::check_plan against the mission's vehicle limits
// (vehicle_limits.json, written beside it); one that fails is reported and the command exits 1.
// Exit codes: 0 certified (and, with a coverage requirement, met); 1 no plan (infeasible, or status "timeout" /
// "memory": the limit stopped the planner before a first plan), a plan that is not certified, or a vehicle plan
// that fails the checks before sending; 2 bad input; 3
// internal error.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "generator/geojson.hpp"
#include "generator/imc/codec.hpp"
#include "generator/imc/error.hpp"
#include "generator/imc/json.hpp"
#include "generator/imc/plan_check.hpp"
#include "generator/imc/plan_limits_json.hpp"
#include "generator/imc_map.hpp"
#include "generator/imc_plan.hpp"
#include "generator/lawnmower.hpp"
#include "generator/mission.hpp"
#include "generator/svg.hpp"
#include "model/error.hpp"
#include "model/pddl_writer.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/coverage_selection.hpp"
#include "planner/cli/lane_candidate.hpp"
#include "planner/cli/model_check.hpp"
#include "planner/cli/mpi_ranks.hpp"
#include "planner/cli/navigation_summary.hpp"
#include "planner/cli/output.hpp"
#include "planner/cli/resource_limits.hpp"
#include "planner/cli/sim_scenario.hpp"
#include "planner/system/certificate_report.hpp"
#include "planner/system/coverage_check.hpp"
#include "planner/system/dispatcher.hpp"
#include "planner/system/outputs.hpp"
#include "planner/system/planning_system.hpp"
#include "sim/monte_carlo.hpp"
#include "sim/report.hpp"

namespace auvplan::cli {

namespace {

// The share of --memory-limit kept from the Task Planner's searches for the work after them (the final realisation
// and its validation, the coverage check, the certificate, the outputs), which cannot be interrupted.
constexpr double kAfterSearchReserve = 0.1;
// The whole command's wall clock for a mission with a coverage requirement when --time-limit is not given.
constexpr double kRequirementDefaultLimitS = 60.0;

struct PlanOptions {
  std::string mission;
  std::string out_dir = "out";
  LimitOptions limits{.time_limit_s = 4.0};
  bool json = false;
  bool single_pass = false;
  bool check_certificates = false;  // --check-optimality-certificates
  bool time_limit_given = false;
  int simulate_runs = 0;      // --simulate N: fly the plan and the lawnmower N times (0: not)
  int model_check_runs = 20;  // --model-check N: fly the certified plan N times against its model (0: not)
  std::optional<double> target_failure_rate;  // --target-failure-rate: the claim the coverage check states
  unsigned threads = 0;  // --threads: the Task Planner calls of an iteration and the simulated runs (0: all cores)
  bool lanes = false;    // --lanes: the lane model's plan is the one to fly (without a coverage requirement)
};

// --simulate N: the certified path and the lawnmower baseline flown N times (seeds 1..N, calibrated noise, as
// `auvplan simulate`), within what is left of --time-limit and --memory-limit. A limit that stops the runs leaves
// the plan as it is (its certificate does not depend on them); the result says how many runs completed.
nlohmann::json simulated_coverage(const generator::Mission& mission, const generator::Path& planned,
                                  const generator::Path& lawnmower, int runs, unsigned threads,
                                  const ResourceLimits& limits) {
  const std::vector<sim::MonteCarloCase> cases{{"planned", planned}, {"lawnmower", lawnmower}};
  sim::MonteCarloConfig config{runs, 1, threads_per_process(threads), isatty(STDERR_FILENO) != 0};
  config.ranks = process_ranks();
  config.deadline = limits.deadline_before(0.02);
  config.memory_limit_bytes = std::max<std::size_t>(limits.memory_left_bytes(), 1);
  const sim::BoundedMonteCarlo mc = sim::run_monte_carlo_bounded(cases, scenario_of(mission), config);
  const char* stopped = mc.stopped == sim::BoundedMonteCarlo::Stop::Timeout  ? "timeout"
                        : mc.stopped == sim::BoundedMonteCarlo::Stop::Memory ? "memory"
                                                                             : "none";
  return {{"runs", runs},
          {"runs_completed", mc.runs_completed},
          {"seed", 1},
          {"stopped_by", stopped},
          {"paths", sim::summaries_json(mc.summaries, false)},
          {"table", sim::format_table(mc.summaries)}};
}

// One line per candidate flown, then the verdict: what the operator reads before the certificate.
std::string requirement_text(const CoverageSelection& s) {
  std::ostringstream out;
  const auto& q = s.requirement;
  out << "coverage requirement: mean >= " << q.mean_percent << " %, >= " << q.full_runs_percent
      << " % of runs at >= " << q.full_threshold_percent << " % (" << q.runs << " runs, seeds " << q.seed << "..)\n";
  for (const auto& v : s.evaluated) {
    out << "  " << v.name << ": planned " << v.planned_operation_time_s << " s, mean "
        << 100.0 * v.summary.coverage_mean << " %, " << v.runs_full << " of " << v.summary.runs.size()
        << " full, below the threshold <= " << 100.0 * v.below_rate_upper << " % of runs (95 % one-sided)"
        << ": " << (v.meets ? "meets it" : v.shortfall) << "\n";
  }
  if (s.target_failure_rate) {
    out << "  claim: <= " << 100.0 * *s.target_failure_rate << " % of runs below the threshold at 95 % confidence ("
        << s.target_source << ") needs " << s.runs_needed << " runs with none below; " << q.runs << " were flown\n";
  }
  for (const auto& n : s.not_applicable) out << "  " << n.name << ": not applicable (" << n.reason << ")\n";
  const CandidateVerdict* chosen = s.selected();
  out << "  verdict: "
      << (chosen               ? "met by " + chosen->name
          : s.stopped_by_limit ? std::string("stopped by a limit")
                               : "not met")
      << "\n";
  return out.str();
}

int run_plan(const PlanOptions& o) {
  const generator::Mission mission = generator::load_mission(o.mission);
  // A coverage requirement's runs take seconds: without --time-limit the command gets a minute, the planning
  // system still the 4 s (90 %) it gets by default; with one, the planning system gets half of it.
  LimitOptions limit_options = o.limits;
  const bool requirement = mission.coverage_requirement.has_value();
  if (requirement && !o.time_limit_given) limit_options.time_limit_s = kRequirementDefaultLimitS;
  const ResourceLimits limits(limit_options);
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [&](const std::string& stage) {
    if (!terminal) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r\033[K[%6.2f s] %s", t, stage.c_str());
    if (stage == "done") std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  system::SystemOptions so;
  so.time_limit_s = std::max(0.05, 0.9 * limits.left_s());  // the rest: coverage check, certificate, outputs
  if (requirement) {  // the planning may run twice, with the legs along each edge of the rectangle
    so.time_limit_s = o.time_limit_given ? 0.5 * limits.left_s() : 0.9 * o.limits.time_limit_s;
    if (o.time_limit_given && !mission.parameters.legs_along_given) so.time_limit_s /= 2.0;
    so.time_limit_s = std::max(0.05, so.time_limit_s);
  }
  so.search_memory_bytes = limits.memory_limit_bytes();
  so.resident_bytes = resident_bytes;  // the process's RSS: the generation, grounding and realisations count
  so.process_memory_limit_bytes = limits.memory_before(kAfterSearchReserve);
  limits.bound_solver(0.1);  // the certificate's queries: the last 10 % are for the report and the outputs
  so.iterate = !o.single_pass;
  so.workers = o.threads;
  so.check_optimality_certificates = o.check_certificates;
  so.progress = progress;
  const system::SystemResult result = system::plan_mission(mission, so);
  if (result.status != system::SystemResult::Status::Planned) {
    if (terminal) std::fputc('\n', stderr);
    nlohmann::json summary = system::summary_json(result);
    // A Task Planner stopped by a limit before its first plan: status "timeout" / "memory", as solve's.
    Stop stopped = Stop::None;
    if (!result.sub_plans.empty() && result.sub_plans.back().result.status == system::TaskPlanResult::Status::Timeout)
      stopped = result.sub_plans.back().result.memory_limited ? Stop::Memory : Stop::Timeout;
    if (stopped != Stop::None) summary["status"] = to_string(stopped);
    summary.update(limits.report(stopped));
    if (o.json) std::cout << summary.dump(2) << "\n";
    std::cerr << "auvplan: no plan: " << result.explanation << "\n";
    return kNo;
  }
  // Every plan auvplan outputs has passed the exact validator (docs/reliability.md): never write an unchecked one.
  const auto validated = [](const system::Realisation& plan) { return plan.validation && plan.validation->valid; };
  if (!validated(*result.final)) {
    const auto& v = result.final->validation;
    throw std::logic_error("the final plan " +
                           (v ? "fails the exact validator (" + v->summary() + ")" : std::string("was not validated")) +
                           "; not output");
  }
  // The coverage requirement decides which plan is output: its candidates are flown before anything is written.
  std::optional<OtherEdgePlan> other;  // the plan with the legs along the other edge
  std::optional<CoverageSelection> selection;
  std::optional<system::LanePlan> lanes;  // the lane model's plan, a candidate when the lane model covers the mission
  std::vector<CertifiedPath> certified{{"certified_plan", result.final->path, ""}};
  std::vector<CandidateNotApplicable> not_applicable;
  if (requirement || o.lanes) {
    progress("planning with the lane model");
    lanes = add_lane_candidate(mission, std::clamp(0.25 * limits.left_s(), 0.5, 4.0), certified, not_applicable);
    if (o.lanes && !lanes) throw model::InputError(o.mission + ": --lanes: " + not_applicable.back().reason);
  }
  if (requirement) {
    if (!mission.parameters.legs_along_given) progress("planning with the legs along the other edge");
    other = plan_other_edge(mission, so, certified, not_applicable);
    progress("checking the coverage requirement");
    std::vector<CoverageCandidate> candidates = coverage_candidates(certified);
    sim::MonteCarloConfig config{mission.coverage_requirement->runs, mission.coverage_requirement->seed,
                                 threads_per_process(o.threads), terminal};
    config.ranks = process_ranks();  // under mpirun: the candidates' runs spread over the ranks
    config.deadline = limits.deadline_before(0.05);
    config.memory_limit_bytes = std::max<std::size_t>(limits.memory_left_bytes(), 1);
    selection = select_for_coverage(std::move(candidates), std::move(not_applicable), *mission.coverage_requirement,
                                    scenario_of(mission), config, o.target_failure_rate);
  }
  const CandidateVerdict* selected = selection ? selection->selected() : nullptr;
  const bool other_selected = selected && selected->name == "certified_plan_other_edge" && other && other->result;
  const system::SystemResult& chosen = other_selected ? *other->result : result;  // the certified plan written
  const generator::Mission& chosen_mission = other_selected ? other->mission : mission;
  const system::Realisation& r = *chosen.final;
  // The lane model's plan is flown when the requirement selects it or, without a requirement, when --lanes asks.
  const bool fly_lanes = lanes && (selection ? selected && selected->name == "lane_plan" : o.lanes);
  const generator::Path& flown = fly_lanes ? lanes->path.path : r.path;
  const std::string flown_name = fly_lanes ? "lane_plan" : selected ? selected->name : "certified_plan";

  std::filesystem::create_directories(o.out_dir);
  const auto path = [&](const std::string& name) { return (std::filesystem::path(o.out_dir) / name).string(); };
  std::vector<std::string> written;
  const auto write = [&](const std::string& name, const std::string& text) {
    write_text_output(path(name), text);
    written.push_back(path(name));
  };
  write("domain.pddl", model::write_domain(r.domain));
  write("problem.pddl", model::write_problem(r.problem, r.domain));
  write("initial_problem.pddl", model::write_problem(chosen.initial.problem, r.domain));
  write("plan.pddl", system::ipc_plan_text(r));
  progress("checking coverage");
  const system::CoverageCheck coverage = system::check_coverage(chosen_mission, r);
  write("actions.json", system::dispatcher_actions(chosen_mission, r.path).dump(1) + "\n");
  write("path.geojson", generator::to_geojson(chosen_mission, r.layout, &r.path));
  // Outputs of an earlier run in the same directory must not be taken for this one's selection.
  for (const char* stale : {"selected_domain.pddl", "selected_problem.pddl", "selected_plan.pddl",
                            "selected_actions.json", "selected_path.geojson", "selected_path.svg"}) {
    std::filesystem::remove(path(stale));
  }
  std::optional<LanePlanFiles> lane_files;
  if (fly_lanes) {
    lane_files = lane_plan_files(*lanes);
    if (!lane_files->valid) {  // never: plan_lanes keeps only validated plans; the files are checked again
      throw std::logic_error("the selected lane plan fails the exact validator from its files (" +
                             lane_files->validation + "); not output");
    }
    write("selected_domain.pddl", lane_files->domain);
    write("selected_problem.pddl", lane_files->problem);
    write("selected_plan.pddl", lane_files->plan);
    write("selected_actions.json", system::dispatcher_actions(mission, flown).dump(1) + "\n");
    write("selected_path.geojson", generator::to_geojson(mission, lanes->problem.layout, &flown));
    write("selected_path.svg", generator::to_svg(mission, lanes->problem.layout, &flown));
  }
  std::string vehicle_plan = "not written: a local_m mission without /origin has no WGS84 position (IMC needs one)";
  std::vector<imc::PlanIssue> vehicle_plan_issues;
  std::string console_map = "not written: a local_m mission without /origin has no WGS84 position";
  if (mission.origin) {
    // The binary IMC packet for DUNE and Neptus, and auvplan's JSON form of the same PlanSpecification, written only
    // when it passes the checks a vehicle does not make (generator/imc/plan_check.hpp); the limits go beside it for
    // `dispatch` to check it again.
    const imc::PlanLimits plan_limits = generator::vehicle_plan_limits(mission);
    const auto write_plan = [&](const std::string& stem, const generator::Mission& m, const generator::Path& p) {
      const imc::PlanSpecification spec = generator::imc_plan(m, p, mission.name);
      std::vector<imc::PlanIssue> issues = imc::check_plan(spec, plan_limits);
      if (!issues.empty()) {
        for (imc::PlanIssue& i : issues) i.where = stem + ".imc: " + i.where;
        vehicle_plan_issues.insert(vehicle_plan_issues.end(), issues.begin(), issues.end());
        return false;
      }
      const std::vector<std::uint8_t> packet = imc::encode(spec);
      write(stem + ".imc", std::string(packet.begin(), packet.end()));
      write(stem + ".imc.json", imc::to_json(spec).dump(1) + "\n");
      return true;
    };
    // A vehicle plan left from an earlier run in the same directory must not be taken for this one's (dispatch sends
    // what it finds).
    for (const char* stale :
         {"vehicle_plan.imc", "vehicle_plan.imc.json", "selected_vehicle_plan.imc", "selected_vehicle_plan.imc.json"}) {
      std::filesystem::remove(path(stale));
    }
    write("vehicle_limits.json", imc::limits_to_json(plan_limits).dump(1) + "\n");
    // The areas, zones and cells as an IMC Map for the console beside the plan (Neptus draws its features); a map
    // beyond IMC's 65535-byte payload (thousands of vertices) is left out and said, the plan is not.
    std::filesystem::remove(path("map.imc"));
    std::filesystem::remove(path("map.imc.json"));
    const imc::Map map = generator::imc_map(chosen_mission, r.layout, mission.name);
    try {
      const std::vector<std::uint8_t> map_packet = imc::encode(map);
      write("map.imc", std::string(map_packet.begin(), map_packet.end()));
      write("map.imc.json", imc::to_json(map).dump(1) + "\n");
      console_map = path("map.imc");
    } catch (const imc::EncodeError& e) {
      console_map = std::string("not written: ") + e.what();
    }
    if (write_plan("vehicle_plan", chosen_mission, r.path)) vehicle_plan = path("vehicle_plan.imc");
    if (fly_lanes && write_plan("selected_vehicle_plan", mission, flown)) {
      vehicle_plan = path("selected_vehicle_plan.imc");
    }
    if (!vehicle_plan_issues.empty()) vehicle_plan = "not written: it fails the checks before sending";
  } else if (terminal) {
    std::fprintf(stderr,
                 "\r\033[Kno vehicle plan: the mission has local coordinates without an origin (IMC plans "
                 "need WGS84; add /origin)\n");
  }
  progress("certifying");
  nlohmann::json certificate = system::certificate_json(chosen, coverage);
  system::record_no_go(certificate, system::check_no_go(chosen_mission, r.path));
  // A second opinion on the growth numbers: the swaths' lanes under the vehicle's own error-state model.
  const system::LaneErrorCheck error_check = system::check_lane_errors(chosen_mission, r.layout, r.path);
  certificate["error_model_check"] = lane_error_json(error_check);
  // The certificate checks its model: the certified plan flown against the 3-sigma and the time it was planned with.
  if (o.model_check_runs > 0) progress("checking the model");
  sim::MonteCarloConfig check_config{o.model_check_runs, 1, o.threads, terminal};
  check_config.deadline = limits.deadline_before(0.05);
  check_config.memory_limit_bytes = std::max<std::size_t>(limits.memory_left_bytes(), 1);
  const ModelCheck model_check =
      check_model(chosen_mission, r.path, system::operation_time_s(r).value_or(0.0), o.model_check_runs, check_config);
  system::record_model_check(certificate, model_check_json(model_check));
  nlohmann::json simulated;
  nlohmann::json certificate_file = certificate;
  const generator::Path lawnmower = generator::lawnmower_path(mission);
  if (selection) {
    nlohmann::json requirement = selection_json(*selection);
    requirement["flown_path"] = flown_name;
    requirement["flown_outputs"] =
        fly_lanes ? nlohmann::json::array({"selected_domain.pddl", "selected_problem.pddl", "selected_plan.pddl",
                                           "selected_path.geojson", "selected_path.svg", "selected_actions.json"})
                  : nlohmann::json::array({"path.geojson", "actions.json"});
    certificate_file["coverage_requirement"] = requirement;  // statistical evidence, beside the model's verdict
  }
  if (lanes) {  // the lane model's plan, its own evidence: the certified plan's verdict above is not about it
    nlohmann::json& lane = certificate_file["lane_plan"] = lane_plan_json(*lanes);
    lane["basis"] = kLanePlanBasis;
    lane["flown"] = fly_lanes;
    if (lane_files) {
      lane["validation"] = {{"files", {"selected_domain.pddl", "selected_problem.pddl", "selected_plan.pddl"}},
                            {"validator", "auvplan's exact validator (rational arithmetic), on the files as written"},
                            {"result", lane_files->validation}};
    }
  }
  if (!selection) certificate_file["flown_path"] = flown_name;
  if (o.simulate_runs > 0) {
    progress("simulating");
    simulated = simulated_coverage(mission, flown, lawnmower, o.simulate_runs, o.threads, limits);
    simulated["planned_path"] = flown_name;
    certificate_file["simulated_coverage"] = simulated;  // evidence beside the certificate, not part of its verdict
  }
  write("certificate.json", certificate_file.dump(2) + "\n");
  write("report.svg", system::report_svg(chosen_mission, chosen, coverage, certificate_file));
  progress("done");

  nlohmann::json summary = system::summary_json(chosen);
  summary["certified"] = certificate["verdict"] == "certified";
  summary["model_check"] = {{"verdict", certificate["model_check"]["verdict"]},
                            {"reasons", certificate["model_check"]["reasons"]}};
  for (const char* key :
       {"legs_within_percent", "coverage_mean_percent", "coverage_min_percent", "planned_operation_time_s",
        "flown_operation_time_mean_s", "time_error_percent", "untested"}) {
    if (certificate["model_check"].contains(key)) summary["model_check"][key] = certificate["model_check"][key];
  }
  summary["optimality"] = system::optimality_summary(certificate);
  // The second opinion is shown where the verdict is, so that a certified plan it disagrees with is seen as such.
  summary["error_model_check"] = {{"applicable", error_check.applicable}};
  if (error_check.applicable) {
    summary["error_model_check"].update({{"holds", error_check.holds},
                                         {"violations", error_check.violations},
                                         {"sections_checked", error_check.sections_checked},
                                         {"least_margin_m", error_check.least_margin_m}});
  }
  // The baseline of table 6-1: a plain lawnmower (swath spacing, no compensation, no fixes) of the same rectangle.
  summary["lawnmower_operation_time_s"] = lawnmower.duration_s();
  if (selection) {
    summary["coverage_requirement"] = {{"verdict", certificate_file["coverage_requirement"]["verdict"]},
                                       {"selected", certificate_file["coverage_requirement"]["selected"]},
                                       {"flown_path", certificate_file["coverage_requirement"]["flown_path"]}};
  }
  summary["flown_path"] = flown_name;
  if (lanes) {
    summary["lane_plan"] = {
        {"operation_time_s", lanes->cost},
        {"legs", lanes->problem.data.legs.size()},
        {"lane_geometry", lanes->geometry.holds},
        {"error_model_check_holds",
         lanes->error_model.applicable ? nlohmann::json(lanes->error_model.holds) : nlohmann::json(nullptr)},
        {"validation", lane_files ? nlohmann::json(lane_files->validation) : nlohmann::json(nullptr)},
        {"flown", fly_lanes}};
  }
  summary["navigation"] = navigation_summary(chosen_mission);
  summary["outputs"] = written;
  if (!simulated.is_null()) summary["simulated_coverage"] = simulated;
  summary["vehicle_plan"] = vehicle_plan;
  summary["map"] = console_map;
  if (!vehicle_plan_issues.empty()) {
    summary["vehicle_plan_issues"] = nlohmann::json::array();
    for (const imc::PlanIssue& i : vehicle_plan_issues)
      summary["vehicle_plan_issues"].push_back(i.where + ": " + i.what);
  }
  // Did a limit cut the work short? The plan written is the best validated one so far.
  const bool certificate_timed_out = certificate.dump().find("\"time limit") != std::string::npos;
  const bool certificate_memory = certificate.dump().find("\"memory limit") != std::string::npos;
  const Stop stopped = chosen.stopped_by_memory || certificate_memory                             ? Stop::Memory
                       : chosen.stopped_by_time || certificate_timed_out || limits.left_s() < 0.0 ? Stop::Timeout
                                                                                                  : Stop::None;
  summary.update(limits.report(stopped));
  if (o.json) {
    std::cout << summary.dump(2) << "\n";
  } else {
    std::cout << "plan: " << r.steps.size() << " steps, " << summary["legs"] << " legs; "
              << (r.validation ? r.validation->summary() : "not validated") << "\n"
              << navigation_line(chosen_mission) << "\n"
              << "planning time: " << chosen.planning_time_s << " s\n"
              << "outputs in " << o.out_dir << "/\n";
    if (!simulated.is_null()) {
      std::cout << "simulated, " << simulated["runs_completed"] << " of " << o.simulate_runs << " runs (seeds 1..):\n"
                << simulated["table"].get<std::string>();
    }
    if (lanes) {
      std::cout << "lane plan: " << lanes->cost << " s, " << lanes->problem.data.legs.size() << " legs ("
                << lanes->fixes_mid_leg << " mid-leg fixes; " << lanes->fixes_in_turns << " GPS fixes and "
                << lanes->revisits << " revisits between the legs, the way in included); overlaps against the layout: "
                << (lanes->geometry.holds ? "hold" : lanes->geometry.first_violation);
      if (lane_files) std::cout << "; selected_plan.pddl: " << lane_files->validation;
      std::cout << (fly_lanes ? "; flown" : "") << "\n";
      std::cout << "lane plan under the vehicle's error model: " << lane_error_text(lanes->error_model) << "\n";
    }
    if (selection) std::cout << requirement_text(*selection);
    if (fly_lanes)
      std::cout << "the model check below is the certified plan's, not the lane plan's (certificate.json)\n";
    std::cout << model_check_text(model_check);
    std::cout << "certified plan under the vehicle's error model (a second opinion, not part of the certificate): "
              << lane_error_text(error_check) << "\n";
    if (stopped != Stop::None)
      std::cout << "stopped by the " << (stopped == Stop::Timeout ? "time" : "memory")
                << " limit: the best validated plan so far\n";
  }
  if (model_check.verdict == ModelCheck::Verdict::DoesNotHold) {
    std::cerr << "auvplan: not certified for coverage: the plan's model does not hold in the simulated vehicle";
    for (const auto& reason : model_check.reasons) std::cerr << "; " << reason;
    std::cerr << " (certificate.json, model_check)\n";
  }
  if (!vehicle_plan_issues.empty()) {
    std::cerr << "auvplan: the vehicle plan is not written: it fails the checks before sending (vehicle_limits.json):\n"
              << imc::issues_text(vehicle_plan_issues);
    return kNo;
  }
  if (selection && !selected) {
    std::cerr << "auvplan: the coverage requirement is "
              << (selection->stopped_by_limit ? "unchecked: a limit stopped the runs" : "not met by any candidate")
              << "; the certified plan's outputs are written (certificate.json, coverage_requirement)\n";
    return kNo;
  }
  return summary["certified"].get<bool>() ? kSuccess : kNo;
}

}  // namespace

void register_plan_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan a survey mission end to end: PDDL, plan, path, actions, report");
  cmd->add_option("mission", options->mission, "Mission file (JSON, docs/mission-format.md)")->required();
  cmd->add_option("-o,--output", options->out_dir, "Directory for the outputs (created if missing)");
  add_limit_options(*cmd, options->limits,
                    "Wall-clock limit in seconds for the whole command (planning gets 90 % of it; half of it for a "
                    "mission with a coverage_requirement, whose default is 60); the best validated plan so far is "
                    "written",
                    "Memory limit in MiB: each Task Planner search gets what is left after reading the mission, and "
                    "the certificate's Z3 queries are bounded by it");
  cmd->add_flag("--single-pass", options->single_pass, "Plan once, without Algorithm 3.1's iteration");
  cmd->add_flag("--check-optimality-certificates", options->check_certificates,
                "Each Task Planner call proven optimal writes its optimality certificate and has it checked by the "
                "independent checker (certificate.json: optimality_certificate per call; docs/verification.md)");
  cmd->add_option("--simulate", options->simulate_runs,
                  "Fly the certified path and the lawnmower N times in simulation (seeds 1..N, as `auvplan "
                  "simulate`) and add the coverage statistics to the certificate and the summary")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--model-check", options->model_check_runs,
                  "Fly the certified plan N times (seeds 1..N) against its model: the share of legs within the "
                  "planned 3-sigma (>= 99 %) and the flown operation time (within 2 %); a plan whose model does not "
                  "hold is not certified (default 20, 0 to skip)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--target-failure-rate", options->target_failure_rate,
                  "For a mission with a coverage_requirement: the claim 'at most this fraction of runs below its "
                  "full_threshold_percent at 95 % confidence' to state in the certificate (default: 1 - "
                  "full_runs_percent), with the runs it needs (e.g. 0.001: 2995)");
  cmd->add_option("--threads", options->threads,
                  "Worker threads for the Task Planner calls of each iteration and for the simulated runs (default: "
                  "all cores); the plan does not depend on it unless the time limit cuts the planning short");
  cmd->add_flag(
      "--lanes", options->lanes,
      "Also plan with the lane model (issue 15; docs/system.md) and, without a coverage_requirement, make its "
      "plan the one to fly: selected_domain.pddl, selected_problem.pddl, selected_plan.pddl (validated), "
      "selected_path.geojson, selected_actions.json and selected_vehicle_plan.imc beside the certified "
      "plan's files; certificate.json's lane_plan holds its evidence");
  cmd->add_flag("--json", options->json, "Print the summary as one JSON object");
  cmd->callback([options, cmd, &selected] {
    options->time_limit_given = cmd->get_option("--time-limit")->count() > 0;
    selected = [options] { return run_plan(*options); };
  });
}

}  // namespace auvplan::cli
