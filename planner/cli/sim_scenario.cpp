#include "planner/cli/sim_scenario.hpp"

#include <algorithm>

#include "generator/area_decomposition.hpp"

namespace auvplan::cli {

// The simulated vehicle is the mission's (issue 14): its sensors (the named grade with the mission's overrides, or
// for a growth-only mission the calibrated grade scaled to its numbers, generator/navigation_model.hpp), its limits
// (a maximum speed only where the mission states one: no hidden cap on what it asks), its current, and its start
// error, its response (surge, yaw and pitch time constants: the ones the plan times its climbs with), and the
// manoeuvres' constants (climb and dive rates, the speed a hold is reached at). `noise_scale` multiplies
// every sensor noise and the start error (not the GPS) for robustness runs.
sim::SurveyScenario scenario_of(const generator::Mission& m, double noise_scale) {
  sim::SurveyScenario s;
  for (const auto& p : m.area) s.area.push_back({p.x_m, p.y_m});
  // A real area (holes, no-go zones, several areas): only what is to be imaged counts.
  if (m.areas.size() > 1 || !m.no_go.empty() || (!m.areas.empty() && !m.areas.front().holes.empty())) {
    for (const generator::SurveyArea& piece : generator::surveyed_region(m)) {
      sim::Region r;
      for (const auto& p : piece.outline) r.outer.push_back({p.x_m, p.y_m});
      for (const auto& hole : piece.holes) {
        r.holes.emplace_back();
        for (const auto& p : hole) r.holes.back().push_back({p.x_m, p.y_m});
      }
      s.region.push_back(std::move(r));
    }
  }
  s.swath.range_m = m.sonar_range_per_side_m;
  s.simulation.vehicle.min_turn_radius_m = m.vehicle.min_turn_radius_m;
  s.simulation.vehicle.max_pitch_rad = m.vehicle.max_pitch_rad;
  s.simulation.vehicle.speed_time_constant_s = m.vehicle.response.speed_time_constant_s;
  s.simulation.vehicle.yaw_time_constant_s = m.vehicle.response.yaw_time_constant_s;
  s.simulation.vehicle.pitch_time_constant_s = m.vehicle.response.pitch_time_constant_s;
  s.simulation.vehicle.max_speed_mps =
      m.vehicle.limits.max_speed_mps.value_or(std::max(m.vehicle.survey_speed_mps, m.vehicle.transit_speed_mps));
  if (m.vehicle.limits.max_climb_rate_mps)
    s.simulation.vehicle.max_climb_rate_mps = *m.vehicle.limits.max_climb_rate_mps;
  if (m.vehicle.limits.max_dive_rate_mps) s.simulation.vehicle.max_dive_rate_mps = *m.vehicle.limits.max_dive_rate_mps;
  // Manoeuvres without a speed of their own (reaching a hold's depth) fly at the transit speed; a GPS hold's clock
  // starts where the sensors' antenna is out of the water; a helix is flown again only past the pitch response's lag.
  s.simulation.guidance.default_speed_mps = m.vehicle.transit_speed_mps;
  s.simulation.guidance.surface_depth_m = m.navigation.sensors.gps_antenna_depth_m;
  s.simulation.guidance.depth_lag_s = m.vehicle.response.depth_lag_s();
  // After a GPS fix the vehicle re-plans its way to the next leg from the corrected estimate, within its limits.
  s.simulation.guidance.rejoin_turn_radius_m = m.vehicle.min_turn_radius_m;
  s.simulation.guidance.rejoin_max_pitch_rad = m.vehicle.max_pitch_rad;
  s.simulation.initial_position_sigma_m = noise_scale * m.navigation.initial_uncertainty_m / 3.0;
  s.simulation.sensors = generator::scaled(m.navigation.sensors, noise_scale, false);
  s.simulation.current.mean_mps = Eigen::Vector2d(m.current.east_mps, m.current.north_mps);
  s.simulation.current.variation_sigma_mps = m.current.variation_sigma_mps;
  s.simulation.current.variation_time_constant_s = m.current.variation_time_constant_s;
  return s;
}

}  // namespace auvplan::cli
