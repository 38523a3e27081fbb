#pragma once
// The campaign file of `auvplan campaign` (docs/campaign.md): the missions and the variations to study. Grades and
// currents change the vehicle the mission describes, so each (mission, grade, current) is a mission variant planned
// once; noise scales, seeds and run counts fly that one plan. Every bad field is a model::InputError naming the file
// and the JSON pointer (generator/json_reader.hpp), as a mission's errors are.
#include <optional>
#include <string>
#include <vector>

#include "generator/vehicle_model.hpp"

namespace auvplan::cli {

struct CampaignCurrent {
  std::string label;  // "mission" (the mission's own) or "E,N" (m/s)
  std::optional<generator::CurrentDescription> current;
  friend bool operator==(const CampaignCurrent&, const CampaignCurrent&) = default;
};

struct Campaign {
  std::string source;                          // the campaign file, as given
  std::vector<std::string> missions;           // mission files, resolved against the campaign file's directory
  std::vector<std::string> navigation_grades;  // "" stands for the mission's own
  std::vector<CampaignCurrent> currents;
  std::vector<double> noise_scales;
  std::vector<std::uint64_t> seeds;
  std::vector<int> runs;
  double planning_time_s = 4.0;
};

Campaign parse_campaign(const std::string& text, const std::string& source);
Campaign load_campaign(const std::string& path);

}  // namespace auvplan::cli
