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
// After a GPS fix (at or after the transit's hold at the surface), with a rejoin turn radius set, the rest of the
// transit up to the next leg is re-planned from the corrected estimate (generator::rejoin_segments, Algorithm 3.1 on the vehicle): the fix
// moves the estimate by up to the pre-fix 3-sigma, and the planned rest of the turn is then tens of metres away,
// too close to the leg to be rejoined by steering alone. The re-planned segments report the index of the first
// planned segment they replace, so samples still index the planned path.
#include <cstddef>
#include <vector>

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
  double rejoin_turn_radius_m = 0.0;            // > 0: re-plan the transit after a fix with this radius
  double rejoin_max_pitch_rad = 0.26;           // and descend at this pitch (the vehicle's limits)
  double rejoin_run_in_m = 40.0;                // may join the leg's line up to this before its start
  PidGains heading{1.0, 0.0, 0.3, -1.0, 1.0};   // rad error -> rad/s
  PidGains speed{0.8, 0.1, 0.0, -1.0, 1.0};     // m/s error -> m/s added to the reference
  PidGains depth{0.08, 0.002, 0.2, -0.6, 0.6};  // m error (down positive) -> rad pitch (nose up positive)
};

class Tracker {
 public:
  Tracker(const generator::Path& path, const GuidanceParams& params);
  // The demands for this step; advances segments as the estimated pose passes them.
  ActuatorCommand update(const NavigationEstimate& estimate, double time_s, double dt_s);
  bool finished() const { return segment_ >= segments_.size(); }
  // The planned path's index of the segment flown (a re-planned transit: the first planned segment it replaces).
  std::size_t segment() const { return finished() ? planned_count_ : planned_[segment_]; }
  bool sonar_on() const { return !finished() && segments_[segment_].sonar_on(); }
  // The segments being flown: the planned path's, with the re-planned transits in place.
  const std::vector<generator::PathSegment>& flown_segments() const { return segments_; }
  double progress_m() const { return progress_m_; }

 private:
  void advance();
  void rejoin(const NavigationEstimate& estimate);
  double segment_speed(std::size_t index) const;
  bool helix_short(double depth) const;
  double steer(const generator::PathSegment& seg, double progress_m, const NavigationEstimate& estimate, double dt_s);
  double hold_yaw_rate(const NavigationEstimate& estimate, double dt_s);
  double approach_pitch(double depth, double target) const;

  std::vector<generator::PathSegment> segments_;  // the planned path's, with the re-planned transits in place
  std::vector<std::size_t> planned_;              // per segment flown, its planned index
  std::size_t planned_count_ = 0;
  GuidanceParams params_;
  std::size_t segment_ = 0;
  double progress_m_ = 0.0;
  double hold_started_s_ = -1.0;
  bool extra_turn_ = false;  // a helix going round again to reach its end depth
  long fixes_seen_ = 0;       // the estimate's GPS fixes at the last update
  bool fix_pending_ = false;  // a fix since the last re-plan, not yet acted on
  bool after_gps_hold_ = false;  // between a GPS hold and the next leg: the transit that can be re-planned
  Pid heading_pid_;
  Pid speed_pid_;
  Pid depth_pid_;
};

}  // namespace auvplan::sim
