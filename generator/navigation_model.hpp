#pragma once
// The planner's uncertainty numbers, propagated from the vehicle's sensors (issue 14). The error-state model of
// navigation_error.hpp, the one the simulated vehicle's filter carries, is propagated along a straight flown at the
// mission's slowest speed; its 3-sigma position error r(d), d the distance flown since a fix, bounds the error along
// any path of the same length, since a turn only makes the heading-error contributions partly cancel. The heading
// bias walks, so r(d) grows like d^1.5: no one linear rate holds everywhere. The planner's linear model
// u(d) = u_fix + g d is made to hold up to a horizon H: g is the largest secant slope (r(d) - r(0)) / d on (0, H], so
// u(d) >= r(d) there, and the domain enforces H as total_uncertainty <= max_uncertainty = u_min + g H (u_min the
// smallest value any reset assigns), which no stretch longer than H can satisfy. H is chosen by the estimated
// operation time of the lawnmower it leads to (docs/mission-format.md, "Navigation model").
#include <vector>

#include "generator/mission.hpp"
#include "generator/navigation_error.hpp"

namespace auvplan::generator {

// The error covariance the run starts with: the mission's start 3-sigma, the grade's turn-on heading bias and scale.
ErrorCovariance start_covariance(const NavigationSensors& sensors, double start_three_sigma_m);

// The error covariance after a GPS fix at the surface: `surface_run_m` flown at `speed_mps` on an arc of
// `turn_radius_m` (0: straight) turning left from east, then `hold_s` held, with a fix every gps_period_s from
// gps_time_to_fix_s after reaching the surface. Returned in the frame of the heading the surface run ends with.
ErrorCovariance covariance_after_surface_fix(const NavigationSensors& sensors, ErrorCovariance before, double speed_mps,
                                             double surface_run_m, double hold_s, double turn_radius_m = 0.0);

struct PropagatedError {
  double distance_m = 0.0;
  double across_track_sigma_m = 0.0;  // 1-sigma across a straight track
  // The bound the planner uses: 3 sqrt(the initial error's largest eigenvalue + the growth of the covariance's
  // trace), + the mean current's drift without a DVL.
  double radial_three_sigma_m = 0.0;
};

// The error after each of `distances_m` (increasing) flown straight at `speed_mps` from `initial`. With a velocity
// through the water (no DVL) the current's variation adds its integrated variance and its mean drifts the estimate.
std::vector<PropagatedError> propagate_straight(const NavigationSensors& sensors, const CurrentDescription& current,
                                                const ErrorCovariance& initial, double speed_mps,
                                                const std::vector<double>& distances_m);

// The linear model over a horizon.
struct LinearNavigationModel {
  double horizon_m = 0.0;
  double growth_per_m = 0.0;       // the largest secant slope on (0, horizon]
  double fix_uncertainty_m = 0.0;  // r(0) after a fix (0 without GPS)
  double max_uncertainty_m = 0.0;  // u_min + growth * horizon
};

// The model for horizon H, from the fix state a vehicle reaches when it fixes every H metres.
LinearNavigationModel linear_model(const Mission& mission, const NavigationSensors& sensors, double horizon_m);

// Fills mission.navigation's derived fields (source, sensors, growth, horizon, cap, simulated noise scale) and, for a
// propagated model, raises gps.fix_uncertainty_m to the propagated fix. Called by the mission reader; throws
// model::InputError naming /navigation when no horizon lets a lawnmower cover the area.
void derive_navigation(Mission& mission);

}  // namespace auvplan::generator
