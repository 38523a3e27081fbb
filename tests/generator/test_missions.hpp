#pragma once
// Mission texts shared by the generator tests.
#include <string>

#include <nlohmann/json.hpp>

#include "generator/mission.hpp"
#include "model/error.hpp"

namespace auvplan::generator::testing {

// 300 m (x) by 350 m (y), swath 112 m, growth 0.04 m/m everywhere, turning radius 10 m, start 50 m south of the
// first leg heading north. Hand-checked in survey_planner_test.cpp: 5 legs, 60 m apart.
inline nlohmann::json box_mission() {
  return nlohmann::json::parse(R"({
    "name": "box",
    "area": {"polygon": [[0, 0], [300, 0], [300, 350], [0, 350]], "depth_m": 10},
    "start": {"position": [30, -50], "heading_deg": 0, "uncertainty_m": 0},
    "vehicle": {"survey_speed_mps": 1.0, "transit_speed_mps": 2.0, "min_turn_radius_m": 10, "max_pitch_deg": 30},
    "sonar": {"range_per_side_m": 56},
    "navigation": {"growth_straight_per_m": 0.04, "growth_turning_per_m": 0.04},
    "generator": {"nearest_connections": 4}
  })");
}

// The message with which the mission reader rejects `mission` (read as "m.json"); empty when it is accepted.
inline std::string mission_error(const nlohmann::json& mission) {
  try {
    parse_mission(mission.dump(), "m.json");
  } catch (const model::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace auvplan::generator::testing
