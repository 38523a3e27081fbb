#pragma once
// Side-scan swaths from a recorded trajectory: one strip per survey or revisit leg, taken while the tracker executes a
// sonar-on straight (no imaging on turns, helices or at the surface). The strip reaches `range_m` to each side of the
// track, perpendicular to the vehicle's heading (so a crabbing vehicle images a sheared strip), minus the nadir gap
// below the vehicle when the mission gives one. Computed from the TRUE track (what was imaged) or from the
// ESTIMATED one (what the vehicle believes it imaged).
#include <vector>

#include "sim/simulation.hpp"

namespace auvplan::sim {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};
using Ring = std::vector<Point2>;  // a closed polygon boundary, last vertex not repeated

struct SwathParams {
  double range_m = 50.0;         // per side
  double nadir_gap_m = 0.0;      // per side, directly below the vehicle
  double sample_spacing_m = 5.0;  // track points closer than this are thinned
};

enum class TrackSource { True, Estimated };

// One polygon per leg (two with a nadir gap), vertices counter-clockwise.
std::vector<Ring> swath_polygons(const Trajectory& trajectory, const SwathParams& params, TrackSource source);

// The swath of one straight leg flown exactly from a to b (for tests and for planned-path coverage).
std::vector<Ring> straight_swath(Point2 a, Point2 b, const SwathParams& params);

}  // namespace auvplan::sim
