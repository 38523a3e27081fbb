#pragma once
// The Action Dispatcher's input (section 2-2, 3-2, table 3-1): the path as low-level actions, in time order:
//   goto            reach the start pose at survey depth (t = 0)
//   follow_path     fly a run of path segments (points every few metres with depth and time), at a speed
//   sensor_on/off   side-scan sonar on for survey legs and revisit crossings only
//   surface_gps_fix the part of a GPS transit spent at the surface (from reaching it to leaving it)
//   hold_position   keep position (at a communication area's centre) ...
//   communicate     ... while the data is handed over
// Every action has t_start_s / t_end_s (path time), the plan step it belongs to, and positions in the local frame
// (x east, y north, depth down, metres).
#include <nlohmann/json.hpp>

#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::system {

nlohmann::json dispatcher_actions(const generator::Mission& mission, const generator::Path& path,
                                  double sample_spacing_m = 10.0);

}  // namespace auvplan::system
