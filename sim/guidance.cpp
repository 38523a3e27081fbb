#include "sim/guidance.hpp"

#include <algorithm>
#include <cmath>

#include "generator/gps_path.hpp"
#include "sim/segment_geometry.hpp"

namespace auvplan::sim {

using generator::PathSegment;

Tracker::Tracker(const generator::Path& path, const GuidanceParams& params)
    : segments_(path.segments),
      planned_count_(path.segments.size()),
      params_(params),
      heading_pid_(params.heading),
      speed_pid_(params.speed),
      depth_pid_(params.depth) {
  planned_.resize(segments_.size());
  for (std::size_t k = 0; k < planned_.size(); ++k) planned_[k] = k;
}

double Tracker::segment_speed(std::size_t index) const {
  const double v = segments_[index].speed_mps;
  return v > 0.0 ? v : params_.default_speed_mps;
}

// A helix goes round again only where the vehicle has fallen behind its depth by more than its pitch response
// leaves behind a slope flown at the pitch limit (depth_lag_s times the helix's vertical rate): at the last piece
// of a depth change. A piece that the next one continues (the same direction) or a surface hold that follows (it
// goes to its depth itself) takes the rest of the change with it.
bool Tracker::helix_short(double depth) const {
  const PathSegment& seg = segments_[segment_];
  if (seg.kind != PathSegment::Kind::Helix || seg.signed_radius_m == 0.0) return false;
  const double change = seg.end_depth_m - seg.start_depth_m;
  if (segment_ + 1 < segments_.size()) {
    const PathSegment& next = segments_[segment_ + 1];
    if (next.kind == PathSegment::Kind::SurfaceHold) return false;
    if ((next.end_depth_m - next.start_depth_m) * change > 0.0) return false;
  }
  const double length = segment_length(seg);
  const double vertical_rate = length > 0.0 ? segment_speed(segment_) * std::abs(change) / length : 0.0;
  const double tolerance = std::max(params_.helix_depth_tolerance_m, params_.depth_lag_s * vertical_rate);
  return std::abs(depth - seg.end_depth_m) > tolerance;
}

void Tracker::advance() {
  ++segment_;
  progress_m_ = 0.0;
  hold_started_s_ = -1.0;
  extra_turn_ = false;
}

// At the first fix after a GPS hold: the segments up to the next leg (transit only, no other hold) replaced by the
// path from the estimated pose, which the fix has just corrected, to the leg's start at its depth.
void Tracker::rejoin(const NavigationEstimate& est) {
  std::size_t leg = segment_;
  while (leg < segments_.size() && !segments_[leg].sonar_on() && segments_[leg].kind != PathSegment::Kind::SurfaceHold)
    ++leg;
  if (leg == segment_ || leg >= segments_.size() || !segments_[leg].sonar_on()) return;
  const PathSegment& target = segments_[leg];
  const generator::RejoinLimits limits{params_.rejoin_turn_radius_m, params_.rejoin_max_pitch_rad,
                                      params_.default_speed_mps, params_.rejoin_run_in_m};
  std::vector<PathSegment> path =
      generator::rejoin_segments({est.position.x(), est.position.y(), est.heading_rad}, target.start,
                                 target.start_depth_m, limits, segments_[segment_].action);
  if (path.empty()) return;
  const std::size_t planned = planned_[segment_];
  const auto first = static_cast<std::ptrdiff_t>(segment_);
  segments_.erase(segments_.begin() + first, segments_.begin() + static_cast<std::ptrdiff_t>(leg));
  planned_.erase(planned_.begin() + first, planned_.begin() + static_cast<std::ptrdiff_t>(leg));
  planned_.insert(planned_.begin() + first, path.size(), planned);
  segments_.insert(segments_.begin() + first, path.begin(), path.end());
  progress_m_ = 0.0;
  extra_turn_ = false;
}

// The carrot: the look-ahead distance ahead of the projected point along the current segment's tangent there
// (beyond a straight's end on its extended line). On a straight this is the classic carrot on the path; on an arc it
// is line-of-sight guidance, which with the curvature feed-forward settles on the arc itself rather than inside it
// as a carrot on the circle does (sqrt(R^2 - L^2)). The carrot never jumps to the next segment, so a leg is flown
// straight over its whole length and a turn starts where it is planned to.
// Before a segment's start (e.g. after a GPS fix moved the estimate) the segment is extended backwards: a straight
// along its line, a circle round itself, so the carrot moves with the vehicle and the vehicle joins the path
// instead of circling a carrot that lies inside its turning circle.
double Tracker::steer(const PathSegment& seg, double progress_m, const NavigationEstimate& est, double dt_s) {
  SegmentPoint carrot;
  if (seg.kind == PathSegment::Kind::Straight) {
    carrot = segment_point(seg, 0.0);
    carrot.x_m += (progress_m + params_.look_ahead_m) * std::cos(carrot.heading_rad);
    carrot.y_m += (progress_m + params_.look_ahead_m) * std::sin(carrot.heading_rad);
  } else {
    carrot = segment_point(seg, progress_m, false);
    carrot.x_m += params_.look_ahead_m * std::cos(carrot.heading_rad);
    carrot.y_m += params_.look_ahead_m * std::sin(carrot.heading_rad);
  }
  const double desired_heading = std::atan2(carrot.y_m - est.position.y(), carrot.x_m - est.position.x());
  const double heading_error = std::remainder(desired_heading - est.heading_rad, 2.0 * M_PI);
  const double yaw_feed_forward = segment_curvature(seg) * std::max(est.speed_mps, 0.0);
  return heading_pid_.update(heading_error, dt_s, yaw_feed_forward);
}

// At a hold: the segment after it (from where the vehicle is, before its start: extended backwards), else the one
// before it (extended beyond its end); a path of nothing but holds gives no heading to keep.
double Tracker::hold_yaw_rate(const NavigationEstimate& est, double dt_s) {
  const auto flown = [&](std::size_t k) { return segments_[k].kind != PathSegment::Kind::SurfaceHold; };
  const double x = est.position.x(), y = est.position.y();
  if (segment_ + 1 < segments_.size() && flown(segment_ + 1)) {
    const PathSegment& next = segments_[segment_ + 1];
    return steer(next, segment_project(next, x, y, 0.0), est, dt_s);
  }
  if (segment_ > 0 && flown(segment_ - 1)) {
    const PathSegment& previous = segments_[segment_ - 1];
    return steer(previous, segment_project(previous, x, y, segment_length(previous)), est, dt_s);
  }
  return 0.0;
}

// Going to a hold's depth: the slope of the segment that arrived there, while the vehicle is still on its way (it
// lags the plan's climb by its pitch response); otherwise the depth controller alone.
double Tracker::approach_pitch(double depth, double target) const {
  if (segment_ == 0) return 0.0;
  const PathSegment& previous = segments_[segment_ - 1];
  if (previous.kind == PathSegment::Kind::SurfaceHold || std::abs(previous.end_depth_m - target) > 1e-9) return 0.0;
  const double change = previous.end_depth_m - previous.start_depth_m;
  const double length = segment_length(previous);
  if (!(length > 0.0) || change * (target - depth) <= 0.0) return 0.0;
  return -std::atan(change / length);
}

ActuatorCommand Tracker::update(const NavigationEstimate& est, double time_s, double dt_s) {
  const double x = est.position.x();
  const double y = est.position.y();
  const double depth = est.position.z();
  // Move on past every segment the vehicle has completed.
  while (!finished()) {
    const PathSegment& seg = segments_[segment_];
    if (seg.kind == PathSegment::Kind::SurfaceHold) {
      // A hold is kept at its own depth: the surface for a GPS fix (its clock starts with the antenna out of the
      // water), the path's depth for a communication stop. Getting there is flown at the transit speed.
      // The vehicle keeps to the path meanwhile: it steers along the segment after the hold (which starts where the
      // hold is, extended backwards: the same circle or line as the one it arrives on), so it neither leaves a
      // turn's circle on a straight tangent while it surfaces nor drifts off it while it coasts; and it reaches
      // the hold's depth on the slope it arrived on (the plan's climb, which the vehicle's pitch response lags).
      const double target = seg.start_depth_m;
      const bool away =
          target <= 0.0 ? depth > params_.surface_depth_m : std::abs(depth - target) > params_.helix_depth_tolerance_m;
      if (away) {
        hold_started_s_ = -1.0;
        const double pitch = depth_pid_.update(depth - target, dt_s, approach_pitch(depth, target));
        return ActuatorCommand{params_.default_speed_mps, hold_yaw_rate(est, dt_s), pitch};
      }
      if (hold_started_s_ < 0.0) hold_started_s_ = time_s;
      if (time_s - hold_started_s_ + 1e-9 >= seg.duration_s) {
        advance();
        after_gps_hold_ = target <= 0.0;
        continue;
      }
      return ActuatorCommand{0.0, hold_yaw_rate(est, dt_s), 0.0};
    }
    const double length = segment_length(seg);
    const double s = segment_project(seg, x, y, progress_m_);
    if (s >= length) {
      if (helix_short(depth)) {
        progress_m_ = s - 2.0 * M_PI * std::abs(seg.signed_radius_m);  // once more round the same circle
        extra_turn_ = true;
        break;
      }
      advance();
      continue;
    }
    progress_m_ = s;
    break;
  }
  if (finished()) return ActuatorCommand{0.0, 0.0, 0.0};
  if (est.gps_fixes != fixes_seen_) {
    fixes_seen_ = est.gps_fixes;
    fix_pending_ = true;
  }
  if (segments_[segment_].sonar_on()) after_gps_hold_ = fix_pending_ = false;  // what came before is flown
  // Once per surfacing: the first fix moves the estimate (the filter's prior is wide), later ones are the GPS noise.
  if (fix_pending_ && after_gps_hold_ && params_.rejoin_turn_radius_m > 0.0) {
    rejoin(est);
    fix_pending_ = false;
    after_gps_hold_ = false;
  }

  const PathSegment& seg = segments_[segment_];
  const double yaw_rate = steer(seg, progress_m_, est, dt_s);

  // A segment's speed is horizontal: on a slope the plan's v cos(theta) is the vehicle's v through the water at pitch
  // theta, so the speed measured along the body (the DVL's) is held at the horizontal speed / cos(slope angle).
  const double length = segment_length(seg);
  const double slope = length > 0.0 ? (seg.end_depth_m - seg.start_depth_m) / length : 0.0;
  const double speed_reference = segment_speed(segment_) * std::sqrt(1.0 + slope * slope);
  const double speed = speed_reference + speed_pid_.update(speed_reference - est.speed_mps, dt_s);
  const double depth_reference = extra_turn_ ? seg.end_depth_m : segment_point(seg, progress_m_).depth_m;
  const double pitch = depth_pid_.update(depth - depth_reference, dt_s, extra_turn_ ? 0.0 : -std::atan(slope));
  return ActuatorCommand{speed, yaw_rate, pitch};
}

}  // namespace auvplan::sim
