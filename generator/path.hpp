#pragma once
// The path the vehicle flies: typed segments (straight, arc, helix, surface hold) in a local east-north frame.
// Produced by the Path Planner (generator/), executed by the simulated vehicle (sim/), exported to GeoJSON and
// vehicle plans. Angles in radians, heading measured counter-clockwise from east (x) like atan2(dy, dx);
// depth positive down, metres.
#include <string>
#include <vector>

namespace auvplan::generator {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

// What the vehicle is doing on a segment; the sonar images only on Survey and Revisit straights.
enum class Activity { Transit, Survey, Revisit, GpsFix, Communicate };

struct PathSegment {
  enum class Kind { Straight, Arc, Helix, SurfaceHold };
  Kind kind = Kind::Straight;
  Activity activity = Activity::Transit;
  Pose2 start;
  Pose2 end;
  double start_depth_m = 0.0;
  double end_depth_m = 0.0;
  // Arc / Helix: turn centre and signed radius (> 0 turning left / counter-clockwise, < 0 right).
  double centre_x_m = 0.0;
  double centre_y_m = 0.0;
  double signed_radius_m = 0.0;
  double length_m = 0.0;   // horizontal length of the segment (0 for SurfaceHold)
  double speed_mps = 0.0;  // horizontal speed
  double duration_s = 0.0;
  std::string action;      // the plan step this segment belongs to, e.g. "(survey wp0 wp1)"
  bool sonar_on() const { return kind == Kind::Straight && (activity == Activity::Survey || activity == Activity::Revisit); }
  friend bool operator==(const PathSegment&, const PathSegment&) = default;
};

struct PathSample {
  double x_m, y_m, depth_m, heading_rad, time_s;
  std::size_t segment;
};

struct Path {
  std::vector<PathSegment> segments;
  double length_m() const;
  double duration_s() const;
  // Points every `spacing_m` metres along each segment (and each segment's end), with the time they are reached.
  std::vector<PathSample> sample(double spacing_m) const;
  friend bool operator==(const Path&, const Path&) = default;
};

}  // namespace auvplan::generator
