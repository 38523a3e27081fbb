#pragma once
// What a campaign flies (docs/campaign.md): its mission variants (mission x navigation grade x current), each planned
// once, and its cells (variant x noise scale x seed x run count), each one `auvplan simulate` of the variant. The
// cells' order is the canonical order of the tables: the campaign file's lists, missions first.
#include <cstddef>
#include <string>
#include <vector>

#include "planner/cli/campaign_file.hpp"

namespace auvplan::cli {

struct MissionVariant {
  std::size_t mission = 0, grade = 0, current = 0;  // indices into the campaign's lists
  std::string mission_name;                         // the mission file's stem
  std::string grade_label;                          // the grade, or "mission" for the mission's own
  std::string current_label;
  std::string id;  // file-name safe: "<mission>.<grade>.c<current index>"
};

struct CampaignCell {
  std::size_t variant = 0;  // index into variants_of()
  double noise_scale = 1.0;
  std::uint64_t seed = 1;
  int runs = 1;
  std::string key;  // the cell's values, "|"-separated: what the results file names it by
};

std::vector<MissionVariant> variants_of(const Campaign& campaign);
std::vector<CampaignCell> cells_of(const Campaign& campaign, const std::vector<MissionVariant>& variants);

// The variant's mission: the mission file's JSON with /vehicle/navigation_grade and /current set as the variant says
// (left as they are for "mission"), and without its coverage_requirement (a campaign studies the certified plan).
std::string variant_mission_text(const Campaign& campaign, const MissionVariant& variant);

}  // namespace auvplan::cli
