#pragma once
// The results of a campaign (docs/campaign.md): one row per cell, appended to the results file (JSON lines) as each
// cell finishes, so an interrupted campaign resumes where it stopped; the tables (CSV, JSON) are made from that file
// in the cells' canonical order, so a resumed campaign writes the same bytes as one never interrupted. A row's wall
// time is kept in the results file only, never in the tables.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/cli/campaign_cells.hpp"
#include "sim/monte_carlo.hpp"

namespace auvplan::cli {

struct CellRow {
  std::string key;  // CampaignCell::key
  std::string mission, navigation_grade, current;
  double noise_scale = 1.0;
  std::uint64_t seed = 1;
  int runs = 0;
  bool planned = false;     // false: the variant has no plan (`explanation` says why); no statistic then
  std::string explanation;  // why not planned
  double planned_time_s = 0.0;
  // The planned path's Monte Carlo summary (sim::MonteCarloSummary), percent as in `simulate --json`'s paths.planned.
  double coverage_mean = 0.0, coverage_min = 0.0, coverage_mean_stderr = 0.0;
  int runs_full = 0;
  double runs_full_low = 0.0, runs_full_high = 0.0;  // two-sided 95 % Clopper-Pearson interval of the full rate
  double runs_not_full_upper95 = 0.0;                // one-sided 95 % Clopper-Pearson bound of the rate not full
  double operation_time_mean_s = 0.0;
  double wall_s = 0.0;  // the cell's wall time: results file only
  friend bool operator==(const CellRow&, const CellRow&) = default;
};

// The row of a flown cell (the summary of its planned path) and of a variant without a plan.
CellRow flown_row(const MissionVariant& variant, const CampaignCell& cell, double planned_time_s,
                  const sim::MonteCarloSummary& summary, double wall_s);
CellRow unplanned_row(const MissionVariant& variant, const CampaignCell& cell, const std::string& explanation);

// One line of the results file, and back (nullopt for a line that is not a whole row, e.g. cut by a kill).
std::string row_line(const CellRow& row);
std::optional<CellRow> parse_row_line(const std::string& line);

// The rows of the results file at `path` by key (none when it does not exist). A last line without its newline, or
// any line that is not a whole row, is dropped, and the file is cut back to the lines kept, so appending continues
// it cleanly.
std::map<std::string, CellRow> read_and_repair_results(const std::string& path);

// Appends one line and flushes it to the file (fsync) before returning.
void append_result(const std::string& path, const CellRow& row);

// The tables, rows in the order of `cells` (rows of cells not in it are left out).
std::vector<CellRow> ordered_rows(const std::vector<CampaignCell>& cells, const std::map<std::string, CellRow>& rows);
std::string table_csv(const std::vector<CellRow>& rows);
std::string table_json(const std::vector<CellRow>& rows);

}  // namespace auvplan::cli
