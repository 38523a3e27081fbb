// auvplan campaign CAMPAIGN.json: the missions of a campaign file under every combination of its variations
// (docs/campaign.md). Each mission variant (mission x navigation grade x current) is planned once, as `simulate`
// plans, and its plan kept in the output directory; each cell (variant x noise scale x seed x run count) is flown as
// `simulate VARIANT --noise-scale K --seed S --runs N` flies the planned path, with the same numbers. Every finished
// cell is appended to results.jsonl at once, and a campaign started again over the same directory flies only the
// cells not in it. Under mpirun each cell's runs are spread over the ranks (sim::MonteCarloConfig::ranks); rank 0
// alone plans, writes and prints progress, and sends the plans to the other ranks.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "generator/mission.hpp"
#include "model/error.hpp"
#include "planner/cli/campaign_cells.hpp"
#include "planner/cli/campaign_file.hpp"
#include "planner/cli/campaign_plan_cache.hpp"
#include "planner/cli/campaign_plot.hpp"
#include "planner/cli/campaign_results.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/mpi_ranks.hpp"
#include "planner/cli/output.hpp"
#include "planner/cli/resource_limits.hpp"
#include "planner/cli/sim_scenario.hpp"
#include "planner/system/planning_system.hpp"
#include "sim/monte_carlo.hpp"

namespace auvplan::cli {

namespace {

namespace fs = std::filesystem;

struct CampaignOptions {
  std::string file;
  std::string directory;
  unsigned threads = 0;
  bool json = false;
};

// Rank 0's bytes, on every rank (as they are without mpirun).
std::string from_rank_zero(const std::string& mine) {
  sim::RankGroup* ranks = process_ranks();
  if (!ranks) return mine;
  return ranks->all_gather(ranks->rank() == 0 ? mine : std::string())[0];
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The variant's plan, as `simulate` makes it (the planning system with the campaign's planning time and simulate's
// memory bounds; only a plan the exact validator accepted), or why there is none.
CachedPlan plan_variant(const std::string& mission_text, const std::string& source, double planning_time_s) {
  std::optional<generator::Mission> mission;
  try {
    mission = generator::parse_mission(mission_text, source);
  } catch (const model::InputError& e) {
    return {false, e.what(), {}, false};
  }
  const ResourceLimits limits(LimitOptions{.time_limit_s = 3600.0});
  system::SystemOptions planning;
  planning.time_limit_s = planning_time_s;
  planning.search_memory_bytes = limits.memory_limit_bytes();
  planning.resident_bytes = resident_bytes;
  planning.process_memory_limit_bytes = limits.memory_before(0.1);
  system::SystemResult planned;
  try {
    planned = system::plan_mission(*mission, planning);
  } catch (const model::InputError& e) {  // a mission the planning system cannot plan (simulate: exit 2)
    return {false, e.what(), {}, false};
  }
  if (planned.status != system::SystemResult::Status::Planned || !planned.final)
    return {false, "no plan: " + planned.explanation, {}, planned.stopped_by_time};
  if (!planned.final->validation || !planned.final->validation->valid)
    return {false, "the final plan was not accepted by the exact validator", {}, planned.stopped_by_time};
  return {true, "", planned.final->path, planned.stopped_by_time};
}

// The cached plan of the variant (rank 0 reads it, or plans and writes it), on every rank.
CachedPlan variant_plan(const std::string& mission_text, const std::string& mission_file, const std::string& cache,
                        double planning_time_s, int& planned_now) {
  std::string text;
  if (writes_outputs()) {
    if (fs::exists(cache)) {
      text = read_text_file(cache);
    } else {
      const CachedPlan plan = plan_variant(mission_text, mission_file, planning_time_s);
      if (plan.time_limited)
        std::fprintf(stderr,
                     "campaign: the planning time (%g s) cut the planning of %s short: planning it again may give "
                     "another plan (this one is kept in %s)\n",
                     planning_time_s, mission_file.c_str(), cache.c_str());
      text = plan_cache_text(plan);
      write_text_output(cache + ".tmp", text);
      fs::rename(cache + ".tmp", cache);
      ++planned_now;
    }
  }
  return parse_plan_cache(from_rank_zero(text), cache);
}

std::string cell_label(const MissionVariant& v, const CampaignCell& c) {
  std::ostringstream out;
  out << v.mission_name << " " << v.grade_label << " current " << v.current_label << " noise x" << c.noise_scale
      << " seed " << c.seed << " " << c.runs << " runs";
  return out.str();
}

int run_campaign(const CampaignOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Campaign campaign = load_campaign(o.file);
  // A malformed mission is the campaign's input error (exit 2) before any work; what only a variant's grade or
  // current makes unplannable is a row without a plan.
  for (const std::string& m : campaign.missions) generator::load_mission(m);
  const std::vector<MissionVariant> variants = variants_of(campaign);
  const std::vector<CampaignCell> cells = cells_of(campaign, variants);
  const std::string dir = o.directory.empty() ? fs::path(o.file).stem().string() + "-campaign" : o.directory;
  const fs::path root(dir);
  const std::string results = (root / "results.jsonl").string();
  const bool writer = writes_outputs();

  std::map<std::string, CellRow> rows;
  std::string done_keys;
  if (writer) {
    std::error_code ec;
    for (const char* sub : {"plans", "missions"}) fs::create_directories(root / sub, ec);
    if (ec) throw model::InputError(dir + ": cannot create the campaign's directory: " + ec.message());
    rows = read_and_repair_results(results);
    for (const auto& [key, row] : rows) done_keys += key + "\n";
  }
  std::set<std::string> done;  // on every rank: the cells rank 0 found finished
  {
    std::istringstream keys(from_rank_zero(done_keys));
    for (std::string key; std::getline(keys, key);) done.insert(key);
  }
  const std::size_t resumed = static_cast<std::size_t>(
      std::count_if(cells.begin(), cells.end(), [&](const CampaignCell& c) { return done.count(c.key) > 0; }));
  if (writer)
    std::fprintf(stderr, "campaign: %zu cells (%zu mission variants); %zu already in %s, %zu to fly\n", cells.size(),
                 variants.size(), resumed, results.c_str(), cells.size() - resumed);

  int planned_now = 0, flown = 0;
  std::size_t finished = resumed;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const bool any = std::any_of(cells.begin(), cells.end(),
                                 [&](const CampaignCell& c) { return c.variant == v && !done.count(c.key); });
    if (!any) continue;
    const MissionVariant& variant = variants[v];
    const std::string mission_text = variant_mission_text(campaign, variant);
    // Named relative to the campaign's directory in what the tables keep (an error's explanation), so the tables do
    // not depend on where the directory is.
    const std::string mission_name = "missions/" + variant.id + ".json";
    if (writer) write_text_output((root / mission_name).string(), mission_text);
    const CachedPlan plan = variant_plan(mission_text, mission_name, (root / "plans" / (variant.id + ".json")).string(),
                                         campaign.planning_time_s, planned_now);
    std::optional<generator::Mission> mission;
    if (plan.planned) mission = generator::parse_mission(mission_text, mission_name);
    for (const CampaignCell& cell : cells) {
      if (cell.variant != v || done.count(cell.key)) continue;
      const auto c0 = std::chrono::steady_clock::now();
      CellRow row;
      if (!plan.planned) {
        row = unplanned_row(variant, cell, plan.explanation);
      } else {
        // As simulate: run i of seed + i, the mission's scenario under the noise scale, the runs over the ranks.
        sim::MonteCarloConfig config{cell.runs, cell.seed, threads_per_process(o.threads), true};
        config.ranks = process_ranks();
        const sim::BoundedMonteCarlo flight =
            sim::run_monte_carlo_bounded({{"planned", plan.path}}, scenario_of(*mission, cell.noise_scale), config);
        if (flight.stopped != sim::BoundedMonteCarlo::Stop::None)
          throw model::InputError("campaign: a cell's runs were stopped by a limit (" + cell.key + ")");
        row = flown_row(variant, cell, plan.path.duration_s(), flight.summaries.front(), seconds_since(c0));
        ++flown;
      }
      ++finished;
      if (writer) {
        append_result(results, row);
        const double elapsed = seconds_since(t0);
        const double per_cell = elapsed / static_cast<double>(std::max(1, flown));
        if (row.planned)
          std::fprintf(stderr,
                       "campaign: [%zu/%zu] %s: mean %.3f %%, full %d/%d, %.1f s (elapsed %.0f s, ~%.0f s left)\n",
                       finished, cells.size(), cell_label(variant, cell).c_str(), row.coverage_mean, row.runs_full,
                       row.runs, row.wall_s, elapsed, per_cell * static_cast<double>(cells.size() - finished));
        else
          std::fprintf(stderr, "campaign: [%zu/%zu] %s: %s\n", finished, cells.size(),
                       cell_label(variant, cell).c_str(), row.explanation.c_str());
      }
      rows[row.key] = row;
    }
  }

  const double wall = seconds_since(t0);
  if (!writer) return kSuccess;
  const std::vector<CellRow> table = ordered_rows(cells, rows);
  const auto file = [&](const std::string& name) { return (root / name).string(); };
  write_text_output(file("campaign.csv"), table_csv(table));
  write_text_output(file("campaign.json"), table_json(table));
  write_text_output(file("campaign.svg"), campaign_svg(table));
  const nlohmann::json out = {{"cells", cells.size()},
                              {"cells_resumed", resumed},
                              {"cells_flown", flown},
                              {"variants", variants.size()},
                              {"plans_made", planned_now},
                              {"directory", dir},
                              {"table_csv", file("campaign.csv")},
                              {"table_json", file("campaign.json")},
                              {"plot_svg", file("campaign.svg")},
                              {"wall_s", wall}};
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "campaign: " << cells.size() << " cells (" << resumed << " resumed, " << flown << " flown, "
              << planned_now << " plans made) in " << wall << " s\n"
              << "tables: " << file("campaign.csv") << ", " << file("campaign.json")
              << "; plot: " << file("campaign.svg") << "\n";
  }
  return kSuccess;
}

}  // namespace

void register_campaign_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<CampaignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "campaign", "Plan each mission of a campaign once and fly every combination of its variations (resumable)");
  cmd->add_option("campaign", options->file, "Campaign JSON (docs/campaign.md)")->required();
  cmd->add_option("-o,--output", options->directory,
                  "The campaign's directory: results, plans, tables, plot (default: <campaign>-campaign); an "
                  "interrupted campaign is resumed from it");
  cmd->add_option("--threads", options->threads,
                  "Worker threads (default: all cores; under mpirun, per rank: the cores over the node's ranks)");
  cmd->add_flag("--json", options->json, "Print the summary as JSON");
  cmd->callback([options, &selected] { selected = [options] { return run_campaign(*options); }; });
}

}  // namespace auvplan::cli
