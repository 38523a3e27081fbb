#pragma once
// The small mission the cli tests plan: 350 m legs over a 300 m wide area, swath 100 m, 0.05 per m, GPS fixes
// allowed; the leg direction left free.
#include <nlohmann/json.hpp>

namespace auvplan::cli_test {

inline nlohmann::json small_mission_json() {
  return nlohmann::json::parse(R"({
    "name": "small",
    "area": {"polygon": [[0, 0], [350, 0], [350, 300], [0, 300]], "depth_m": 10},
    "start": {"position": [-30, -30], "heading_deg": 90, "uncertainty_m": 4.5},
    "vehicle": {"survey_speed_mps": 1.2, "transit_speed_mps": 1.2, "min_turn_radius_m": 10, "max_pitch_deg": 20},
    "sonar": {"range_per_side_m": 50},
    "navigation": {"growth_straight_per_m": 0.05},
    "gps": {"allowed": true, "surface_distance_m": 20, "surface_time_s": 10, "fix_uncertainty_m": 1.0}
  })");
}

}  // namespace auvplan::cli_test
