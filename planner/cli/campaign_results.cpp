#include "planner/cli/campaign_results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/error.hpp"

namespace auvplan::cli {

namespace {

using nlohmann::json;

CellRow base_row(const MissionVariant& v, const CampaignCell& c) {
  CellRow r;
  r.key = c.key;
  r.mission = v.mission_name;
  r.navigation_grade = v.grade_label;
  r.current = v.current_label;
  r.noise_scale = c.noise_scale;
  r.seed = c.seed;
  r.runs = c.runs;
  return r;
}

// The row's values (without key and wall time: the tables' object), statistics null without a plan.
json values_json(const CellRow& r) {
  json j = {{"mission", r.mission}, {"navigation_grade", r.navigation_grade},
            {"current", r.current}, {"noise_scale", r.noise_scale},
            {"seed", r.seed},       {"runs", r.runs},
            {"planned", r.planned}};
  if (!r.planned) {
    j["explanation"] = r.explanation;
    return j;
  }
  j.update({{"planned_time_s", r.planned_time_s},
            {"coverage_mean", r.coverage_mean},
            {"coverage_min", r.coverage_min},
            {"coverage_mean_stderr", r.coverage_mean_stderr},
            {"runs_full", r.runs_full},
            {"runs_full_ci95", {r.runs_full_low, r.runs_full_high}},
            {"runs_not_full_upper95", r.runs_not_full_upper95},
            {"operation_time_mean_s", r.operation_time_mean_s}});
  return j;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string fixed(double x, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

std::string system_error(const std::string& path, const std::string& what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

}  // namespace

CellRow flown_row(const MissionVariant& v, const CampaignCell& c, double planned_time_s,
                  const sim::MonteCarloSummary& s, double wall_s) {
  CellRow r = base_row(v, c);
  r.planned = true;
  r.planned_time_s = planned_time_s;
  r.coverage_mean = 100.0 * s.coverage_mean;
  r.coverage_min = 100.0 * s.coverage_min;
  r.coverage_mean_stderr = 100.0 * s.coverage_mean_stderr;
  r.runs_full = s.runs_full;
  r.runs_full_low = 100.0 * s.full_probability_low;
  r.runs_full_high = 100.0 * s.full_probability_high;
  r.runs_not_full_upper95 = 100.0 * s.not_full_rate_upper;
  r.operation_time_mean_s = s.operation_time_mean_s;
  r.wall_s = wall_s;
  return r;
}

CellRow unplanned_row(const MissionVariant& v, const CampaignCell& c, const std::string& explanation) {
  CellRow r = base_row(v, c);
  r.explanation = explanation;
  return r;
}

std::string row_line(const CellRow& r) {
  json j = values_json(r);
  j["key"] = r.key;
  j["wall_s"] = r.wall_s;
  return j.dump() + "\n";
}

std::optional<CellRow> parse_row_line(const std::string& line) {
  try {
    const json j = json::parse(line);
    CellRow r;
    r.key = j.at("key").get<std::string>();
    r.mission = j.at("mission").get<std::string>();
    r.navigation_grade = j.at("navigation_grade").get<std::string>();
    r.current = j.at("current").get<std::string>();
    r.noise_scale = j.at("noise_scale").get<double>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.runs = j.at("runs").get<int>();
    r.planned = j.at("planned").get<bool>();
    r.wall_s = j.at("wall_s").get<double>();
    if (!r.planned) {
      r.explanation = j.at("explanation").get<std::string>();
      return r;
    }
    r.planned_time_s = j.at("planned_time_s").get<double>();
    r.coverage_mean = j.at("coverage_mean").get<double>();
    r.coverage_min = j.at("coverage_min").get<double>();
    r.coverage_mean_stderr = j.at("coverage_mean_stderr").get<double>();
    r.runs_full = j.at("runs_full").get<int>();
    r.runs_full_low = j.at("runs_full_ci95").at(0).get<double>();
    r.runs_full_high = j.at("runs_full_ci95").at(1).get<double>();
    r.runs_not_full_upper95 = j.at("runs_not_full_upper95").get<double>();
    r.operation_time_mean_s = j.at("operation_time_mean_s").get<double>();
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

std::map<std::string, CellRow> read_and_repair_results(const std::string& path) {
  std::map<std::string, CellRow> rows;
  if (!std::filesystem::exists(path)) return rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError(path + ": cannot read the campaign's results");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  std::string kept;
  bool dropped = false;
  std::size_t begin = 0;
  while (begin < all.size()) {
    const std::size_t end = all.find('\n', begin);
    if (end == std::string::npos) {  // cut mid-line: the cell is flown again
      dropped = true;
      break;
    }
    const std::string line = all.substr(begin, end - begin);
    begin = end + 1;
    const auto row = parse_row_line(line);
    if (!row || rows.count(row->key)) {
      dropped = true;
      continue;
    }
    rows.emplace(row->key, *row);
    kept += line + "\n";
  }
  if (dropped) {
    const std::string tmp = path + ".repair";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << kept;
      if (!out.flush()) throw model::InputError(tmp + ": cannot write");
    }
    std::filesystem::rename(tmp, path);
  }
  return rows;
}

void append_result(const std::string& path, const CellRow& row) {
  const std::string line = row_line(row);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw model::InputError(system_error(path, "cannot open the results file"));
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string message = system_error(path, "cannot append a result");
      ::close(fd);
      throw model::InputError(message);
    }
    written += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
}

std::vector<CellRow> ordered_rows(const std::vector<CampaignCell>& cells, const std::map<std::string, CellRow>& rows) {
  std::vector<CellRow> out;
  for (const auto& c : cells)
    if (const auto it = rows.find(c.key); it != rows.end()) out.push_back(it->second);
  return out;
}

std::string table_csv(const std::vector<CellRow>& rows) {
  std::string out =
      "mission,navigation_grade,current,noise_scale,seed,runs,planned,planned_time_s,coverage_mean_percent,"
      "coverage_min_percent,coverage_mean_stderr_percent,runs_full,runs_full_low95_percent,"
      "runs_full_high95_percent,runs_not_full_upper95_percent,operation_time_mean_s,explanation\n";
  for (const auto& r : rows) {
    out += csv_field(r.mission) + "," + csv_field(r.navigation_grade) + "," + csv_field(r.current) + "," +
           csv_field(json(r.noise_scale).dump()) + "," + std::to_string(r.seed) + "," + std::to_string(r.runs) + "," +
           (r.planned ? "yes" : "no") + ",";
    if (r.planned) {
      out += fixed(r.planned_time_s, 1) + "," + fixed(r.coverage_mean, 4) + "," + fixed(r.coverage_min, 4) + "," +
             fixed(r.coverage_mean_stderr, 4) + "," + std::to_string(r.runs_full) + "," + fixed(r.runs_full_low, 3) +
             "," + fixed(r.runs_full_high, 3) + "," + fixed(r.runs_not_full_upper95, 3) + "," +
             fixed(r.operation_time_mean_s, 1) + ",\n";
    } else {
      out += ",,,,,,,,," + csv_field(r.explanation) + "\n";
    }
  }
  return out;
}

std::string table_json(const std::vector<CellRow>& rows) {
  json out = json::array();
  for (const auto& r : rows) out.push_back(values_json(r));
  return json{{"cells", out}}.dump(2) + "\n";
}

}  // namespace auvplan::cli
