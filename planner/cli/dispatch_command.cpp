// auvplan dispatch: send a plan written by `auvplan plan` to a vehicle over IMC (DUNE's TCP back seat server), start
// it, follow it to its end and write the flown track (docs/dispatch.md). The plan is checked before sending against
// the vehicle limits `plan` wrote beside it (vehicle_limits.json) and, once the vehicle is heard, against where it is.
// The decisions are DispatchSession's (dispatch_session.hpp); this file reads the files, runs the link and reports.
// Exit codes: 0 completed; 1 the plan was refused (by auvplan's checks or by the vehicle), failed, was stopped by
// --time-limit, or the vehicle could not be reached; 2 bad input (a missing or unreadable plan directory).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "generator/imc/codec.hpp"
#include "generator/imc/plan_check.hpp"
#include "generator/imc/plan_limits_json.hpp"
#include "generator/imc/stream_reader.hpp"
#include "generator/mission.hpp"
#include "model/error.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/dispatch_replan.hpp"
#include "planner/cli/dispatch_session.hpp"
#include "planner/cli/flown_track.hpp"
#include "planner/cli/imc_tcp.hpp"
#include "planner/cli/output.hpp"

namespace auvplan::cli {

namespace {

constexpr double kConnectTimeoutS = 10.0;
constexpr double kPollS = 0.05;

struct DispatchOptions {
  std::string plan_dir;
  std::string imc;
  std::string out_dir;  // default: the plan directory
  double time_limit_s = 0.0;
  double max_distance_m = 20000.0;
  bool json = false;
  bool ignore_errors = false;
  std::string replan_mission;  // --replan: the mission the plan was made for
  int max_replans = 3;
  double replan_time_limit_s = 10.0;
  double replan_cross_track_m = 0.0;  // 0: default_replan_cross_track_m
};

// A re-plan sent (or tried) while the plan flew, for --json.
struct ReplanRecord {
  double t_s = 0.0;
  std::string trigger, outcome, plan_id;
  bool sent = false;
  double uncovered_m2 = 0.0, planning_time_s = 0.0;
  int legs = 0;
};

struct PlanFiles {
  std::string plan_file;
  imc::PlanSpecification plan;
  imc::PlanLimits limits;
};

// The plan `plan` selected (selected_vehicle_plan.imc when it chose the lane model's plan), and its limits.
PlanFiles read_plan_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir))
    throw model::InputError(dir + ": not a directory (the output directory of `auvplan plan`)");
  PlanFiles files;
  const fs::path selected = fs::path(dir) / "selected_vehicle_plan.imc";
  files.plan_file = (fs::exists(selected) ? selected : fs::path(dir) / "vehicle_plan.imc").string();
  if (!fs::exists(files.plan_file)) {
    throw model::InputError(files.plan_file +
                            ": missing (`auvplan plan` writes it for a mission with a WGS84 origin "
                            "whose plan passes the checks before sending)");
  }
  const std::string bytes = read_text_file(files.plan_file);
  imc::Packet packet;
  try {
    packet = imc::decode(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  } catch (const model::InputError& e) {
    throw model::InputError(files.plan_file + ": " + e.what());
  }
  const auto* spec = packet.message.get_if<imc::PlanSpecification>();
  if (!spec) {
    throw model::InputError(files.plan_file + ": holds a " + std::string(packet.message.name()) +
                            ", not a PlanSpecification");
  }
  files.plan = *spec;
  const std::string limits_file = (fs::path(dir) / "vehicle_limits.json").string();
  nlohmann::json limits;
  try {
    limits = nlohmann::json::parse(read_text_file(limits_file));
  } catch (const nlohmann::json::parse_error& e) {
    throw model::InputError(limits_file + ": not JSON: " + e.what());
  }
  files.limits = imc::limits_from_json(limits, limits_file);
  return files;
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

int report(const DispatchOptions& o, const PlanFiles& files, const DispatchSession* session, const std::string& status,
           const std::string& reason, double wall_s, const generator::Mission* mission = nullptr,
           const std::vector<ReplanRecord>& replans = {}) {
  namespace fs = std::filesystem;
  nlohmann::json j{{"status", status},
                   {"reason", reason},
                   {"plan_file", files.plan_file},
                   {"plan_id", files.plan.plan_id},
                   {"maneuvers", files.plan.maneuvers.size()},
                   {"wall_time_s", wall_s},
                   {"duration_s", nullptr},
                   {"cross_track_p95_m", nullptr},
                   {"track_file", nullptr}};
  if (session && session->route()) {
    const std::string dir = o.out_dir.empty() ? o.plan_dir : o.out_dir;
    fs::create_directories(dir);
    const std::string csv = (fs::path(dir) / "flown_track.csv").string();
    const std::string geojson = (fs::path(dir) / "flown_track.geojson").string();
    write_text_output(csv, track_csv(session->track()));
    write_text_output(geojson, track_geojson(session->track(), &*session->route()));
    const CrossTrackStats all = cross_track_stats(session->track(), false);
    const CrossTrackStats legs = cross_track_stats(session->track(), true);
    j["duration_s"] = session->duration_s();
    j["cross_track_p95_m"] = optional_number(all.p95_m);
    j["cross_track_max_m"] = optional_number(all.max_m);
    j["straight_legs_cross_track_p95_m"] = optional_number(legs.p95_m);
    j["straight_legs_cross_track_max_m"] = optional_number(legs.max_m);
    j["samples"] = session->track().size();
    nlohmann::json per = nlohmann::json::array();
    for (const ManeuverFlown& m : maneuvers_flown(session->track(), *session->route(), session->duration_s())) {
      per.push_back({{"id", m.id},
                     {"kind", m.kind},
                     {"started_s", m.started_s},
                     {"flown_s", m.flown_s},
                     {"planned_s", optional_number(m.planned_s)},
                     {"cross_track_max_m", optional_number(m.cross_track_max_m)}});
    }
    j["maneuvers_flown"] = per;
    nlohmann::json jumps = nlohmann::json::array();
    for (const PositionJump& p : session->position_jumps()) {
      jumps.push_back({{"t_s", p.t_s},
                       {"maneuver", p.man_id},
                       {"distance_m", p.distance_m()},
                       {"east_m", p.east_m},
                       {"north_m", p.north_m}});
    }
    j["position_jumps"] = jumps;
    j["track_file"] = csv;
    j["track_geojson"] = geojson;
    j["vehicle_address"] = session->vehicle_address() ? nlohmann::json(*session->vehicle_address()) : nlohmann::json();
    if (mission) {
      // What the track imaged of the area, in the planner's model (dispatch_replan.hpp).
      const ImagedGround ground = imaged_ground(*mission, session->track(), session->position_jumps());
      const generator::UncoveredRegion left = generator::uncovered_region(mission->area, ground.swaths, kSliverWidthM);
      j["imaged_percent"] = 100.0 * (1.0 - left.uncovered_m2 / left.area_m2);
      j["uncovered_m2"] = left.uncovered_m2;
      nlohmann::json list = nlohmann::json::array();
      for (const ReplanRecord& r : replans) {
        list.push_back({{"t_s", r.t_s},
                        {"trigger", r.trigger},
                        {"outcome", r.outcome},
                        {"plan_id", r.plan_id},
                        {"sent", r.sent},
                        {"uncovered_m2", r.uncovered_m2},
                        {"legs", r.legs},
                        {"planning_time_s", r.planning_time_s}});
      }
      j["replans"] = list;
    }
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "dispatch: " << status << (reason.empty() ? "" : " (" + reason + ")") << "\n";
    if (!j["duration_s"].is_null()) {
      std::cout << "vehicle time " << j["duration_s"].get<double>() << " s, wall time " << wall_s << " s\n";
      std::cout << "cross-track p95 " << j["cross_track_p95_m"].dump() << " m (straight legs "
                << j["straight_legs_cross_track_p95_m"].dump() << " m)\n";
      std::cout << "track: " << j["track_file"].get<std::string>() << ", " << j["track_geojson"].get<std::string>()
                << "\n";
    }
  }
  if (status != "completed") std::cerr << "auvplan: dispatch " << status << ": " << reason << "\n";
  return status == "completed" ? kSuccess : kNo;
}

int run_dispatch(const DispatchOptions& o) {
  const ImcEndpoint endpoint = parse_imc_endpoint(o.imc, "--imc");
  const PlanFiles files = read_plan_dir(o.plan_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // Our checks before the vehicle's (it accepts plans it then flies wrongly: ../shared/dune/README.md).
  if (const auto issues = imc::check_plan(files.plan, files.limits); !issues.empty()) {
    return report(o, files, nullptr, "failed",
                  "not sent: the plan fails the checks before sending: " + issues.front().where + " " +
                      issues.front().what +
                      (issues.size() > 1 ? " (and " + std::to_string(issues.size() - 1) + " more)" : ""),
                  now());
  }
  DispatchConfig config;
  config.plan = files.plan;
  config.time_limit_s = o.time_limit_s;
  config.max_distance_from_vehicle_m = o.max_distance_m;
  config.ignore_errors = o.ignore_errors;
  config.request_id =
      static_cast<std::uint16_t>(1 + (std::chrono::system_clock::now().time_since_epoch().count() % 60000));
  std::optional<generator::Mission> mission;
  if (!o.replan_mission.empty()) {
    mission = generator::load_mission(o.replan_mission);
    if (!mission->origin) throw model::InputError(o.replan_mission + ": --replan needs a mission with a WGS84 origin");
    if (mission->name != files.plan.plan_id) {
      throw model::InputError(o.replan_mission + ": not the mission of " + files.plan_file + " (its plan id is \"" +
                              files.plan.plan_id + "\", this mission's would be \"" + mission->name + "\")");
    }
    config.replan = true;
    config.initial_uncertainty_m = mission->navigation.initial_uncertainty_m;
    config.growth_straight_per_m = mission->navigation.growth_straight_per_m;
    config.growth_turning_per_m = mission->navigation.growth_turning_per_m;
    config.fix_uncertainty_m = mission->gps.fix_uncertainty_m;
    config.replan_cross_track_m =
        o.replan_cross_track_m > 0.0
            ? o.replan_cross_track_m
            : default_replan_cross_track_m(PlannedRoute(files.plan, *mission->origin), mission->sonar_range_per_side_m);
  }
  std::vector<ReplanRecord> replans;
  DispatchSession session(config);
  std::optional<TcpLink> link;
  try {
    link.emplace(endpoint, kConnectTimeoutS);
  } catch (const LinkError& e) {
    return report(o, files, nullptr, "failed", e.what(), now());
  }
  imc::StreamReader reader;
  const auto send_all = [&](const std::vector<std::vector<std::uint8_t>>& packets) {
    for (const auto& p : packets) link->send(p);
  };
  const auto print = [&] {
    for (const std::string& line : session.take_messages()) std::cerr << "dispatch: " << line << "\n";
  };
  try {
    send_all(session.start(now()));
    while (!session.done()) {
      const std::vector<std::uint8_t> bytes = link->receive(kPollS);
      for (const imc::Packet& p : reader.feed(bytes)) {
        send_all(session.on_packet(p, now()));
        if (session.done()) break;
      }
      if (!session.done() && link->closed()) session.on_disconnect(now());
      send_all(session.on_time(now()));
      if (const std::optional<std::string> why = session.take_replan_request(); why && mission) {
        ReplanRecord record;
        record.trigger = *why;
        record.t_s = session.track().empty() ? 0.0 : session.track().back().t_s;
        record.plan_id = files.plan.plan_id + "_r" + std::to_string(replans.size() + 1);
        if (session.done()) {
          record.outcome = "not re-planned: the plan had ended";
        } else if (static_cast<int>(replans.size()) >= o.max_replans) {
          record.outcome = "not re-planned: --max-replans " + std::to_string(o.max_replans) + " reached";
        } else {
          std::cerr << "dispatch: re-planning: " << *why << "\n";
          const Replan r = replan_remaining(*mission, session.track(), session.position_jumps(), files.limits,
                                            record.plan_id, o.replan_time_limit_s);
          record.outcome = r.outcome;
          record.uncovered_m2 = r.left.uncovered_m2;
          record.planning_time_s = r.planning_time_s;
          record.legs = r.legs;
          if (r.plan) {
            send_all(session.switch_plan(*r.plan, now()));
            record.sent = true;
          }
        }
        std::cerr << "dispatch: re-plan " << record.plan_id << ": " << record.outcome << "\n";
        replans.push_back(std::move(record));
      }
      print();
    }
  } catch (const LinkError& e) {
    if (!session.done()) session.on_disconnect(now());
    std::cerr << "dispatch: " << e.what() << "\n";
  }
  print();
  return report(o, files, &session, to_string(session.status()), session.reason(), now(), mission ? &*mission : nullptr,
                replans);
}

}  // namespace

void register_dispatch_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<DispatchOptions>();
  CLI::App* cmd = app.add_subcommand("dispatch",
                                     "Send the vehicle plan of a `plan` output directory to a vehicle over IMC, start "
                                     "it, follow it and write the flown track");
  cmd->add_option("plan_dir", options->plan_dir, "The output directory of `auvplan plan` (vehicle_plan.imc)")
      ->required();
  cmd->add_option("--imc", options->imc, "The vehicle's IMC link: tcp://HOST:PORT (DUNE's back seat server: 6006)")
      ->required();
  cmd->add_option("-o,--output", options->out_dir,
                  "Directory for flown_track.csv and flown_track.geojson (default: the plan directory)");
  cmd->add_option("--time-limit", options->time_limit_s,
                  "Wall-clock seconds to wait for the plan's end; then the vehicle is told to stop it (status "
                  "stopped). Default: no limit")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-distance-m", options->max_distance_m,
                  "Refuse to send a plan with a maneuver farther than this from the vehicle (default 20000)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--ignore-errors", options->ignore_errors,
                "Start the plan with IMC's FLG_IGNORE_ERRORS: DUNE goes on through errors of entities that are not "
                "vital (for a simulator on a loaded machine, whose CPU monitor aborts plans; not for a real dive)");
  cmd->add_option("--replan", options->replan_mission,
                  "The mission file the plan was made for: re-plan what is left of its area after each GPS fix and "
                  "when a survey leg is flown off its line, and send the new plan (docs/dispatch.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-replans", options->max_replans, "At most this many re-plans (default 3)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--replan-time-limit", options->replan_time_limit_s,
                  "Planning seconds per re-plan (default 10); the vehicle goes on with its plan meanwhile")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--replan-cross-track-m", options->replan_cross_track_m,
                  "Re-plan when a survey leg is flown farther than this off its line (default: the sonar's range less "
                  "half the legs' spacing)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: status (completed / failed / stopped), reason, duration_s, "
                "cross_track_p95_m, track_file and more");
  cmd->callback([options, &selected] { selected = [options] { return run_dispatch(*options); }; });
}

}  // namespace auvplan::cli
