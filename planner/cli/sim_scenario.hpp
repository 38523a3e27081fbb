#pragma once
// The simulated survey of a mission (docs/simulation.md): the area, the swath, the vehicle's limits from the mission
// and the calibrated sensor noise, scaled by `noise_scale` (robustness runs). Shared by `simulate` and `plan --simulate`.
#include "generator/mission.hpp"
#include "sim/monte_carlo.hpp"

namespace auvplan::cli {

sim::SurveyScenario scenario_of(const generator::Mission& mission, double noise_scale = 1.0);

}  // namespace auvplan::cli
