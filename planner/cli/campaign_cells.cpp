#include "planner/cli/campaign_cells.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "model/error.hpp"

namespace auvplan::cli {

namespace {

std::string number_label(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace

std::vector<MissionVariant> variants_of(const Campaign& c) {
  std::vector<MissionVariant> out;
  std::set<std::string> names;
  for (std::size_t m = 0; m < c.missions.size(); ++m) {
    const std::string name = std::filesystem::path(c.missions[m]).stem().string();
    if (!names.insert(name).second)
      throw model::InputError(c.source + ": /missions/" + std::to_string(m) + ": a second mission named " + name +
                              " (the tables name missions by their file's stem)");
    for (std::size_t g = 0; g < c.navigation_grades.size(); ++g) {
      for (std::size_t k = 0; k < c.currents.size(); ++k) {
        MissionVariant v{
            m, g, k, name, c.navigation_grades[g].empty() ? "mission" : c.navigation_grades[g], c.currents[k].label,
            ""};
        v.id = name + "." + v.grade_label + ".c" + std::to_string(k);
        out.push_back(std::move(v));
      }
    }
  }
  return out;
}

std::vector<CampaignCell> cells_of(const Campaign& c, const std::vector<MissionVariant>& variants) {
  std::vector<CampaignCell> out;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (const double noise : c.noise_scales) {
      for (const std::uint64_t seed : c.seeds) {
        for (const int runs : c.runs) {
          const MissionVariant& x = variants[v];
          const std::string key = x.mission_name + "|" + x.grade_label + "|" + x.current_label + "|" +
                                  number_label(noise) + "|" + std::to_string(seed) + "|" + std::to_string(runs);
          out.push_back({v, noise, seed, runs, key});
        }
      }
    }
  }
  return out;
}

std::string variant_mission_text(const Campaign& c, const MissionVariant& v) {
  const std::string& file = c.missions[v.mission];
  std::ifstream in(file);
  if (!in) throw model::InputError(file + ": cannot open the mission file");
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json mission;
  try {
    mission = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw model::InputError(file + ": not valid JSON: " + e.what());
  }
  if (!mission.is_object()) throw model::InputError(file + ": /: expected an object");
  mission.erase("coverage_requirement");
  const std::string& grade = c.navigation_grades[v.grade];
  if (!grade.empty()) {
    if (!mission.contains("vehicle") || !mission["vehicle"].is_object())
      throw model::InputError(file + ": /vehicle: expected an object");
    mission["vehicle"]["navigation_grade"] = grade;
  }
  if (const auto& current = c.currents[v.current].current) {
    mission["current"] = {{"east_mps", current->east_mps},
                          {"north_mps", current->north_mps},
                          {"variation_sigma_mps", current->variation_sigma_mps},
                          {"variation_time_constant_s", current->variation_time_constant_s}};
  }
  return mission.dump(2) + "\n";
}

}  // namespace auvplan::cli
