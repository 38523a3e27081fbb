#include "generator/path_error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace auvplan::generator {
namespace {

constexpr double kStepS = 1.0;

// The marks and the vehicle's current error state. The marks are frozen; the state's transitions compose exactly
// (Phi = I + A dt with A A' = 0: the bias and scale rows of A are zero), so the marks' cross-covariance with the state
// takes the product of the transitions since it was last brought up to date, once, at the next mark or fix: the
// propagation costs the same whatever the number of marks. A mark's covariance with an earlier one is its
// cross-covariance with the state's position at its own instant.
class JointCovariance {
 public:
  JointCovariance(const ErrorCovariance& start, std::size_t marks)
      : state_(start), cross_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(2 * marks), 4)) {}

  void predict(const Eigen::Vector2d& velocity, double dt, const ErrorStepNoise& noise) {
    const ErrorCovariance Phi = error_transition(velocity, dt);
    state_ = Phi * state_ * Phi.transpose() + error_process_noise(velocity, noise);
    pending_ = Phi * pending_;
  }

  // The filter's own update (its gain from its 4-state covariance); the marks' recorded errors are not revised, so
  // their cross-covariance with the state takes the state's factor (I - K H).
  void fix(double variance_m2) {
    bring_up_to_date();
    const Eigen::Matrix<double, 4, 2> K = position_fix_update(state_, variance_m2);
    ErrorCovariance IKH = ErrorCovariance::Identity();
    IKH.leftCols<2>() -= K;
    const Eigen::Index filled = 2 * static_cast<Eigen::Index>(filled_);
    cross_.topRows(filled) = cross_.topRows(filled) * IKH.transpose();
  }

  // The current position error, recorded in the next slot; returns the slot.
  std::size_t mark() {
    bring_up_to_date();
    const Eigen::Index k = 2 * static_cast<Eigen::Index>(filled_);
    cross_.middleRows<2>(k) = state_.topRows<2>();
    return filled_++;
  }

  // E[e_slot e_now^T], up to date right after mark(); for the slot mark() just returned, that mark's own covariance.
  Eigen::Matrix2d with_now(std::size_t slot) const {
    return cross_.block<2, 2>(2 * static_cast<Eigen::Index>(slot), 0);
  }

 private:
  void bring_up_to_date() {
    const Eigen::Index filled = 2 * static_cast<Eigen::Index>(filled_);
    if (filled > 0) cross_.topRows(filled) = cross_.topRows(filled) * pending_.transpose();
    pending_ = ErrorCovariance::Identity();
  }

  ErrorCovariance state_;
  ErrorCovariance pending_ = ErrorCovariance::Identity();  // the transitions since the cross terms were updated
  Eigen::MatrixXd cross_;                                  // marks x state
  std::size_t filled_ = 0;
};

// The horizontal velocity and depth `t` seconds into a segment.
struct Motion {
  Eigen::Vector2d velocity;
  double depth_m;
};

Motion motion_at(const PathSegment& s, double t) {
  const double fraction = s.duration_s > 0.0 ? std::clamp(t / s.duration_s, 0.0, 1.0) : 0.0;
  const double depth = s.start_depth_m + (s.end_depth_m - s.start_depth_m) * fraction;
  if (s.kind == PathSegment::Kind::SurfaceHold || !(s.speed_mps > 0.0)) return {Eigen::Vector2d::Zero(), depth};
  double heading = s.start.heading_rad;
  if (s.kind != PathSegment::Kind::Straight && s.signed_radius_m != 0.0) {
    heading += s.speed_mps * t / s.signed_radius_m;
  }
  return {s.speed_mps * Eigen::Vector2d(std::cos(heading), std::sin(heading)), depth};
}

}  // namespace

double PathErrors::relative_three_sigma(std::size_t a, std::size_t b, const Eigen::Vector2d& d) const {
  Eigen::Matrix2d ab = Eigen::Matrix2d::Zero();
  if (a != b) {
    ab = cross.at({std::min(a, b), std::max(a, b)});
    if (a > b) ab.transposeInPlace();
  } else {
    ab = own.at(a);
  }
  double variance = d.dot((own.at(a) + own.at(b) - ab - ab.transpose()) * d);
  double drift = 0.0;
  if (!velocity_over_ground) {
    const double dt = std::abs(mark_times_s[a] - mark_times_s[b]);
    variance += integrated_current_variance(current, dt);
    drift = std::hypot(current.east_mps, current.north_mps) * dt;
  }
  return 3.0 * std::sqrt(std::max(0.0, variance)) + drift;
}

double PathErrors::absolute_three_sigma(std::size_t a, const Eigen::Vector2d& d) const {
  double variance = d.dot(own.at(a) * d);
  double drift = 0.0;
  if (!velocity_over_ground) {
    variance += integrated_current_variance(current, mark_times_s[a]);
    drift = std::hypot(current.east_mps, current.north_mps) * mark_times_s[a];
  }
  return 3.0 * std::sqrt(std::max(0.0, variance)) + drift;
}

PathErrors propagate_path_errors(const NavigationSensors& sensors, const CurrentDescription& current,
                                 const ErrorCovariance& start, const Path& path,
                                 const std::vector<double>& mark_times_s, const MarkPairs* pairs) {
  PathErrors out;
  out.mark_times_s = mark_times_s;
  out.current = current;
  out.velocity_over_ground = sensors.velocity_over_ground;
  const std::size_t marks = mark_times_s.size();
  std::vector<std::size_t> order(marks);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return mark_times_s[a] < mark_times_s[b]; });
  // Each mark's partners; a pair is taken when the later of its two is marked.
  std::vector<std::vector<std::size_t>> partners(marks);
  if (pairs == nullptr) {
    for (std::size_t a = 0; a < marks; ++a) {
      for (std::size_t b = 0; b < marks; ++b) {
        if (a != b) partners[a].push_back(b);
      }
    }
  } else {
    for (const auto& [a, b] : *pairs) {
      if (a >= marks || b >= marks || a == b) continue;
      partners[a].push_back(b);
      partners[b].push_back(a);
    }
  }
  out.own.resize(marks);
  std::vector<std::size_t> slot(marks, marks);  // marks: not yet marked
  JointCovariance joint(start, marks);
  std::size_t next_mark = 0;
  const auto mark_until = [&](double t) {
    while (next_mark < order.size() && mark_times_s[order[next_mark]] <= t + 1e-9) {
      const std::size_t k = order[next_mark];
      slot[k] = joint.mark();
      out.own[k] = joint.with_now(slot[k]);
      for (const std::size_t p : partners[k]) {
        if (slot[p] == marks || p == k) continue;
        const Eigen::Matrix2d earlier_now = joint.with_now(slot[p]);  // E[e_p e_k^T]
        if (p < k) {
          out.cross[{p, k}] = earlier_now;
        } else {
          out.cross[{k, p}] = earlier_now.transpose();
        }
      }
      ++next_mark;
    }
  };
  const double gps_variance = sensors.gps_noise_m * sensors.gps_noise_m;
  const double period = std::max(sensors.gps_period_s, 1e-3);
  double t = 0.0, surface_since = -1.0, next_fix = 0.0;
  for (const PathSegment& s : path.segments) {
    const double duration = std::max(0.0, s.duration_s);
    const double step = duration / std::max(1.0, std::ceil(duration / kStepS));
    // Steps of at most 1 s, split at the marks so each is taken at its instant.
    for (double into = 0.0; into < duration - 1e-12;) {
      mark_until(t);
      double dt = std::min(step, duration - into);
      if (next_mark < order.size()) dt = std::min(dt, std::max(mark_times_s[order[next_mark]] - t, 1e-9));
      const Motion m = motion_at(s, into + 0.5 * dt);
      joint.predict(m.velocity, dt, step_noise(sensors, dt));
      t += dt;
      into += dt;
      if (motion_at(s, into).depth_m <= sensors.gps_antenna_depth_m) {
        if (surface_since < 0.0) {
          surface_since = t;
          next_fix = t + sensors.gps_time_to_fix_s;
        }
        while (next_fix <= t + 1e-9) {
          joint.fix(gps_variance);
          ++out.fixes;
          next_fix += period;
        }
      } else {
        surface_since = -1.0;
      }
    }
  }
  mark_until(std::numeric_limits<double>::infinity());
  return out;
}

}  // namespace auvplan::generator
