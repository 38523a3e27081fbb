#pragma once
// What the planner's navigation numbers are and where they come from (issue 14): written by generate, plan and
// simulate, so that the planner and the simulator never disagree silently.
#include <nlohmann/json.hpp>

#include "generator/mission.hpp"

namespace auvplan::cli {

nlohmann::json navigation_summary(const generator::Mission& mission);

// One line for stderr / the report: "navigation: propagated from grade mems_ahrs_dvl: 0.0312 per m up to 1840 m".
std::string navigation_line(const generator::Mission& mission);

}  // namespace auvplan::cli
