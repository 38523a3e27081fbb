#pragma once
// Guidance and control on the ESTIMATED pose (figure 2-3 of the thesis): the estimated position is projected on the
// current segment, the carrot is the point a look-ahead distance ahead of the projection along the segment's tangent
// (on a straight: on the path, extended beyond its end, so legs are flown straight over their whole length and turns
// start where planned; on an arc: line-of-sight guidance, which settles on the arc), and a cascaded controller
// steers: heading to the carrot -> yaw-rate demand (PID plus the path's curvature as feed-forward), along-path speed
// -> speed demand (PI on the DVL speed), depth on the path -> pitch demand (PID plus the path's slope as
// feed-forward). A segment's speed is horizontal: on a slope the vehicle is held at the through-the-water speed
// whose horizontal part it is. Segments run in order: a straight, arc or helix ends when the projection passes its
// end (the last helix of a climb or dive that has not come within the vehicle's lag of its end depth goes round once
// more: a path steeper than the vehicle can fly takes the time it takes); a hold first goes to its depth (a GPS fix
// the surface, a communication stop the path's depth) at the default (the mission's transit) speed, on the slope of
// the segment it arrived on, and then waits there for its duration, engine stopped; meanwhile it steers along the
// segment after the hold (extended backwards: the circle or line it arrived on), so it keeps to the path.
#include <cstddef>

#include "generator/path.hpp"
#include "generator/vehicle_model.hpp"
#include "sim/navigation.hpp"
#include "sim/pid.hpp"
#include "sim/vehicle.hpp"

namespace auvplan::sim {

struct GuidanceParams {
  double look_ahead_m = 8.0;
  double default_speed_mps = 1.5;        // for segments that give no speed, and to reach a hold's depth
  double helix_depth_tolerance_m = 1.0;  // a helix ends only within this of its end depth (or the lag below)
  // How far (in time) the depth lags a slope flown at the pitch limit: the vehicle description's.
  double depth_lag_s = generator::VehicleResponse{}.depth_lag_s();
  double surface_depth_m = 0.3;                 // a surface hold starts its clock above this (estimated) depth
  PidGains heading{1.0, 0.0, 0.3, -1.0, 1.0};   // rad error -> rad/s
  PidGains speed{0.8, 0.1, 0.0, -1.0, 1.0};     // m/s error -> m/s added to the reference
  PidGains depth{0.08, 0.002, 0.2, -0.6, 0.6};  // m error (down positive) -> rad pitch (nose up positive)
};

class Tracker {
 public:
  Tracker(const generator::Path& path, const GuidanceParams& params);
  // The demands for this step; advances segments as the estimated pose passes them.
  ActuatorCommand update(const NavigationEstimate& estimate, double time_s, double dt_s);
  bool finished() const { return segment_ >= path_.segments.size(); }
  std::size_t segment() const { return segment_; }
  bool sonar_on() const { return !finished() && path_.segments[segment_].sonar_on(); }
  double progress_m() const { return progress_m_; }

 private:
  void advance(double time_s);
  double segment_speed(std::size_t index) const;
  bool helix_short(double depth) const;
  double steer(const generator::PathSegment& seg, double progress_m, const NavigationEstimate& estimate, double dt_s);
  double hold_yaw_rate(const NavigationEstimate& estimate, double dt_s);
  double approach_pitch(double depth, double target) const;

  const generator::Path& path_;
  GuidanceParams params_;
  std::size_t segment_ = 0;
  double progress_m_ = 0.0;
  double hold_started_s_ = -1.0;
  bool extra_turn_ = false;  // a helix going round again to reach its end depth
  Pid heading_pid_;
  Pid speed_pid_;
  Pid depth_pid_;
};

}  // namespace auvplan::sim
