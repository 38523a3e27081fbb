#pragma once
// The navigation error of a flown path at chosen instants, jointly (issue 15): the error-state model of
// navigation_error.hpp (the simulated vehicle's filter) propagated along the path's segments, with a GPS fix at
// every reading the vehicle gets at the surface, and the position error of each marked instant kept as it was then.
// A sonar image is placed with the estimate of its own instant, never revised later, so what decides whether two
// swaths overlap is the difference of their two errors. Its covariance comes from the joint covariance: a heading
// bias displaces two legs joined by a turn together, and the relative error of neighbours can be far smaller than
// either absolute one, or (across a fix: the estimate jumps) about their root sum of squares.
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "generator/navigation_error.hpp"
#include "generator/path.hpp"
#include "generator/vehicle_model.hpp"

namespace auvplan::generator {

// Pairs of marks whose joint errors are wanted (indices into the marks as given).
using MarkPairs = std::vector<std::pair<std::size_t, std::size_t>>;

struct PathErrors {
  std::vector<Eigen::Matrix2d> own;  // each mark's position error covariance (east, north)
  // The cross-covariance E[e_a e_b^T] of each wanted pair (a, b), a < b.
  std::map<std::pair<std::size_t, std::size_t>, Eigen::Matrix2d> cross;
  std::vector<double> mark_times_s;  // as given
  std::size_t fixes = 0;             // GPS readings fused along the path
  // Without a DVL the current is not observed: its variation over the time between two marks adds its integrated
  // variance per axis and its mean the drift over that time (as navigation_model.hpp's straight propagation).
  CurrentDescription current;
  bool velocity_over_ground = true;

  // 3-sigma of the difference of marks a and b along the unit `direction`; throws std::out_of_range for a pair
  // that was not asked for.
  double relative_three_sigma(std::size_t a, std::size_t b, const Eigen::Vector2d& direction) const;
  // 3-sigma of mark a's error along `direction`.
  double absolute_three_sigma(std::size_t a, const Eigen::Vector2d& direction) const;
};

// The errors at `mark_times_s` (seconds from the path's start, any order) of a vehicle flying `path` from `start`,
// jointly for the `pairs` asked for (nullptr: every pair; memory and time linear in the marks and pairs). The vehicle
// reads GPS while the path's depth is within the antenna's, from gps_time_to_fix_s after reaching the surface and then
// every gps_period_s (sim/sensors.hpp). Steps of at most 1 s.
PathErrors propagate_path_errors(const NavigationSensors& sensors, const CurrentDescription& current,
                                 const ErrorCovariance& start, const Path& path,
                                 const std::vector<double>& mark_times_s, const MarkPairs* pairs = nullptr);

}  // namespace auvplan::generator
