#include "planner/cli/sim_scenario.hpp"

namespace auvplan::cli {

// The vehicle flies what the mission says it can; the sensors use the calibrated defaults (docs/simulation.md),
// scaled by noise_scale for robustness checks.
sim::SurveyScenario scenario_of(const generator::Mission& m, double noise_scale) {
  sim::SurveyScenario s;
  for (const auto& p : m.area) s.area.push_back({p.x_m, p.y_m});
  s.swath.range_m = m.sonar_range_per_side_m;
  s.simulation.vehicle.min_turn_radius_m = m.vehicle.min_turn_radius_m;
  s.simulation.vehicle.max_pitch_rad = m.vehicle.max_pitch_rad;
  s.simulation.guidance.default_speed_mps = m.vehicle.transit_speed_mps;
  // The run starts where the mission says, with the mission's start uncertainty (3 sigma) as the navigation error;
  // none given: the GPS fix's 1.5 m per axis.
  if (m.navigation.initial_uncertainty_m > 0.0) s.simulation.initial_position_sigma_m = m.navigation.initial_uncertainty_m / 3.0;
  s.simulation.initial_position_sigma_m *= noise_scale;
  auto& n = s.simulation.sensors;
  n.accel_noise_mps2 *= noise_scale;
  n.accel_bias_initial_mps2 *= noise_scale;
  n.accel_bias_walk_mps2_rts *= noise_scale;
  n.heading_noise_rad *= noise_scale;
  n.heading_bias_initial_rad *= noise_scale;
  n.heading_bias_walk_rad_rts *= noise_scale;
  n.pitch_noise_rad *= noise_scale;
  n.dvl_noise_mps *= noise_scale;
  n.dvl_scale_sigma *= noise_scale;
  n.depth_noise_m *= noise_scale;
  return s;
}

}  // namespace auvplan::cli
