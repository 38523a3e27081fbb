// auvplan generate: a mission file through the Problem Generator (generator/) into problem.pddl, domain.pddl,
// layout.geojson, layout.svg and a summary; with --plan, the Path Planner's outputs for that plan as well. The
// problem written is then tried with the Task Planner (--check-limit): proven unsolvable is exit 1.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "generator/geojson.hpp"
#include "generator/imc/codec.hpp"
#include "generator/imc/json.hpp"
#include "generator/imc_plan.hpp"
#include "generator/lane_problem.hpp"
#include "generator/lawnmower.hpp"
#include "generator/path_planner.hpp"
#include "generator/problem_generator.hpp"
#include "generator/svg.hpp"
#include "model/error.hpp"
#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/navigation_summary.hpp"
#include "planner/cli/output.hpp"
#include "planner/system/solvability_check.hpp"

namespace auvplan::cli {

namespace {

struct GenerateOptions {
  std::string mission;
  std::string directory = ".";
  std::string plan;
  bool json = false;
  bool lawnmower = false;
  bool lanes = false;
  std::string lane_split = "joined";
  int lane_extra_legs = 0;
  double check_limit_s = 2.0;  // the Task Planner's try of the problem written; 0 skips it
};

nlohmann::json to_json(const system::SolvabilityCheck& c) {
  nlohmann::json j{{"result", system::to_string(c.result)}, {"limit_s", c.limit_s}, {"time_s", c.time_s}};
  if (c.result == system::SolvabilityCheck::Result::Solvable) {
    j["cost"] = c.cost;
    j["optimal"] = c.optimal;
    j["plan_steps"] = c.steps;
    j["validated"] = true;  // plan_task returns only plans the exact validator accepted
  }
  if (!c.reason.empty()) j["reason"] = c.reason;
  return j;
}

nlohmann::json summary(const generator::GeneratedProblem& g, const generator::Mission& m, double seconds) {
  const auto& d = g.data;
  return {{"mission", m.name},
          {"legs", d.legs.size()},
          {"waypoints", d.waypoints.size()},
          {"assumed_gps_fixes_in_leg_count", g.leg_count.assumed_fixes},
          {"leg_length_m", d.leg_length.canonical()},
          {"area_width_m", d.area_width.canonical()},
          {"leg_spacing_m", g.layout.spacing_m},
          {"uncertainty_survey_m", d.uncertainty_survey.canonical()},
          {"revisit_areas", g.layout.revisit_areas.size()},
          {"communication_areas", g.layout.comm_centres.size()},
          {"connections",
           {{"survey", 2 * d.legs.size()},
            {"transit", d.transits.size()},
            {"transit_gps", d.gps_transits.size()},
            {"transit_revisit", d.revisits.size()},
            {"transit_comm", d.comms.size()}}},
          {"helix_gps_fixes", std::count_if(g.layout.gps_transits.begin(), g.layout.gps_transits.end(),
                                            [](const generator::Move& mv) { return mv.helix; })},
          {"domain", model::name(model::variant_of(g.options))},
          {"comm_guard", g.options.comm_guard},
          {"navigation", navigation_summary(m)},
          {"coordinates", m.origin ? "wgs84" : "local_m"},
          {"generation_time_s", seconds}};
}

generator::LaneLayoutOptions lane_options(const GenerateOptions& o) {
  generator::LaneLayoutOptions l;
  if (o.lane_split == "parallel") {
    l.split = generator::LaneLayoutOptions::Split::Parallel;
  } else if (o.lane_split != "joined") {
    throw model::InputError("--lane-split: expected \"joined\" or \"parallel\", got '" + o.lane_split + "'");
  }
  l.extra_legs = o.lane_extra_legs;
  return l;
}

int run_generate(const GenerateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const generator::Mission mission = generator::load_mission(o.mission);
  const generator::GeneratedProblem g =
      o.lanes ? generator::generate_lane_problem(mission, lane_options(o)) : generator::generate_problem(mission);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const model::Domain domain = model::survey_domain(g.options);

  std::error_code ec;
  std::filesystem::create_directories(o.directory, ec);
  if (ec) throw model::InputError(o.directory + ": cannot create the output directory: " + ec.message());
  const auto out = [&](const std::string& name) { return (std::filesystem::path(o.directory) / name).string(); };
  std::vector<std::string> written{out("problem.pddl"), out("domain.pddl"), out("layout.geojson"), out("layout.svg"),
                                   out("summary.json")};
  write_text_output(out("problem.pddl"), model::write_problem(g.problem, domain));
  write_text_output(out("domain.pddl"), model::write_domain(domain));
  write_text_output(out("layout.geojson"), generator::to_geojson(mission, g.layout));
  write_text_output(out("layout.svg"), generator::to_svg(mission, g.layout));

  nlohmann::json s = summary(g, mission, seconds);
  const auto write_path = [&](const generator::Path& path, const generator::SurveyLayout& layout,
                              const std::string& stem) {
    write_text_output(out(stem + ".geojson"), generator::to_geojson(mission, layout, &path));
    write_text_output(out(stem + ".svg"), generator::to_svg(mission, layout, &path));
    written.push_back(out(stem + ".geojson"));
    written.push_back(out(stem + ".svg"));
    if (mission.origin) {
      const imc::PlanSpecification spec = generator::imc_plan(mission, path, mission.name + "_" + stem);
      const std::vector<std::uint8_t> packet = imc::encode(spec);
      write_text_output(out(stem + ".imc"), std::string(packet.begin(), packet.end()));
      write_text_output(out(stem + ".imc.json"), imc::to_json(spec).dump(1) + "\n");
      written.push_back(out(stem + ".imc"));
      written.push_back(out(stem + ".imc.json"));
    }
    s[stem] = {{"length_m", path.length_m()}, {"duration_s", path.duration_s()}, {"segments", path.segments.size()}};
  };
  if (!o.plan.empty()) {
    const auto steps = generator::parse_plan_text(read_text_file(o.plan));
    const generator::PlannedPath p = generator::plan_path(steps, g, mission);
    write_path(p.path, p.layout, "path");
    s["path"]["predicted_width_m"] = p.predicted_width_m;
  }
  if (o.lawnmower) write_path(generator::lawnmower_path(mission), g.layout, "lawnmower");
  s["files"] = written;
  // After the files are written: a problem found unsolvable is still there to inspect.
  const system::SolvabilityCheck check = system::check_solvable(g, o.check_limit_s);
  s["check"] = to_json(check);
  write_text_output(out("summary.json"), s.dump(2) + "\n");
  const int code = check.result == system::SolvabilityCheck::Result::Unsolvable ? kNo : kSuccess;
  if (check.result == system::SolvabilityCheck::Result::Unsolvable) {
    std::cerr << o.mission << ": the generated problem " << out("problem.pddl") << " is unsolvable (the Task Planner "
              << "proved it in " << check.time_s << " s): " << check.reason << "\n";
  } else if (check.result == system::SolvabilityCheck::Result::Undecided) {
    std::cerr << "warning: " << o.mission << ": the generated problem was neither solved nor proven unsolvable "
              << "within --check-limit " << o.check_limit_s << " s: " << check.reason << "\n";
  }

  if (o.json) {
    std::cout << s.dump(2) << "\n";
    return code;
  }
  const auto& c = s["connections"];
  std::cout << "mission " << mission.name << ": " << g.data.legs.size() << " legs, " << g.data.waypoints.size()
            << " waypoints (leg " << g.data.leg_length.canonical() << " m, width " << g.data.area_width.canonical()
            << " m, spacing " << g.layout.spacing_m << " m)\n"
            << "connections: transit " << c["transit"] << ", transit_gps " << c["transit_gps"] << " ("
            << s["helix_gps_fixes"] << " helix), transit_revisit " << c["transit_revisit"] << ", transit_comm "
            << c["transit_comm"] << "\n"
            << "generated in " << seconds << " s; wrote";
  for (const std::string& f : written) std::cout << " " << f;
  std::cout << "\n";
  if (check.result == system::SolvabilityCheck::Result::Solvable) {
    std::cout << "check: solvable, a validated plan of " << check.steps << " steps, cost " << check.cost
              << (check.optimal ? " (optimal)" : "") << ", in " << check.time_s << " s\n";
  }
  return code;
}

}  // namespace

void register_generate_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate the survey problem (PDDL) and layout from a mission file");
  cmd->add_option("mission", options->mission, "Mission JSON (docs/mission-format.md)")->required();
  cmd->add_option("-o,--output", options->directory, "Output directory (default: .)");
  cmd->add_option("--plan", options->plan, "A plan (one ground action per line): also write its path outputs");
  cmd->add_flag("--lawnmower", options->lawnmower, "Also write the baseline lawnmower path");
  cmd->add_flag("--lanes", options->lanes,
                "Write the lane model's problem (issue 15, docs/verification.md): a fixed boustrophedon layout whose "
                "lanes must stay closed, with GPS fixes in the turns or in the middle of the legs");
  cmd->add_option("--lane-split", options->lane_split,
                  "With --lanes: joined (default; a lane's overlap split between its ends by what it absorbs there) "
                  "or parallel");
  cmd->add_option("--lane-extra-legs", options->lane_extra_legs,
                  "With --lanes: legs beyond the least that leaves swath to spare (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--check-limit", options->check_limit_s,
                  "Seconds for the Task Planner to try the problem written (default 2; 0: no check). Proven "
                  "unsolvable: exit 1; undecided: a warning")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", options->json, "Print the summary as JSON");
  cmd->callback([options, &selected] { selected = [options] { return run_generate(*options); }; });
}

}  // namespace auvplan::cli
