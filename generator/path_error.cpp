#include "generator/path_error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace auvplan::generator {
namespace {

constexpr double kStepS = 1.0;

// Per axis, the integrated variance of a first-order Gauss-Markov current over t (as navigation_model.cpp).
double current_variance(const CurrentDescription& c, double t) {
  const double tau = c.variation_time_constant_s;
  if (!(c.variation_sigma_mps > 0.0) || !(tau > 0.0) || !(t > 0.0)) return 0.0;
  return 2.0 * c.variation_sigma_mps * c.variation_sigma_mps * tau * (t - tau * (1.0 - std::exp(-t / tau)));
}

// The joint covariance of the marks and the vehicle's current error state. The marks are frozen; the state's
// transitions compose exactly (Phi = I + A dt with A A' = 0: the bias and scale rows of A are zero), so the marks'
// cross-covariance with the state takes the product of the transitions since it was last brought up to date, once,
// at the next mark or fix: the propagation costs the same whatever the number of marks.
class JointCovariance {
 public:
  JointCovariance(const ErrorCovariance& start, std::size_t marks)
      : state_(start), cross_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(2 * marks), 4)),
        marks_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(2 * marks), static_cast<Eigen::Index>(2 * marks))) {}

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

  // The current position error, recorded.
  void mark() {
    bring_up_to_date();
    const Eigen::Index k = 2 * static_cast<Eigen::Index>(filled_);
    marks_.block<2, 2>(k, k) = state_.topLeftCorner<2, 2>();
    if (k > 0) {
      marks_.block(0, k, k, 2) = cross_.topRows(k).leftCols<2>();
      marks_.block(k, 0, 2, k) = marks_.block(0, k, k, 2).transpose();
    }
    cross_.middleRows<2>(k) = state_.topRows<2>();
    ++filled_;
  }

  const Eigen::MatrixXd& marks() const { return marks_; }

 private:
  void bring_up_to_date() {
    const Eigen::Index filled = 2 * static_cast<Eigen::Index>(filled_);
    if (filled > 0) cross_.topRows(filled) = cross_.topRows(filled) * pending_.transpose();
    pending_ = ErrorCovariance::Identity();
  }

  ErrorCovariance state_;
  ErrorCovariance pending_ = ErrorCovariance::Identity();  // the transitions since the cross terms were updated
  Eigen::MatrixXd cross_;                                  // marks x state
  Eigen::MatrixXd marks_;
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
  const auto ia = static_cast<Eigen::Index>(2 * a), ib = static_cast<Eigen::Index>(2 * b);
  const Eigen::Matrix2d aa = position.block<2, 2>(ia, ia), bb = position.block<2, 2>(ib, ib),
                        ab = position.block<2, 2>(ia, ib);
  double variance = d.dot((aa + bb - ab - ab.transpose()) * d);
  double drift = 0.0;
  if (!velocity_over_ground) {
    const double dt = std::abs(mark_times_s[a] - mark_times_s[b]);
    variance += current_variance(current, dt);
    drift = std::hypot(current.east_mps, current.north_mps) * dt;
  }
  return 3.0 * std::sqrt(std::max(0.0, variance)) + drift;
}

double PathErrors::absolute_three_sigma(std::size_t a, const Eigen::Vector2d& d) const {
  const auto ia = static_cast<Eigen::Index>(2 * a);
  double variance = d.dot(position.block<2, 2>(ia, ia) * d);
  double drift = 0.0;
  if (!velocity_over_ground) {
    variance += current_variance(current, mark_times_s[a]);
    drift = std::hypot(current.east_mps, current.north_mps) * mark_times_s[a];
  }
  return 3.0 * std::sqrt(std::max(0.0, variance)) + drift;
}

PathErrors propagate_path_errors(const NavigationSensors& sensors, const CurrentDescription& current,
                                 const ErrorCovariance& start, const Path& path,
                                 const std::vector<double>& mark_times_s) {
  PathErrors out;
  out.mark_times_s = mark_times_s;
  out.current = current;
  out.velocity_over_ground = sensors.velocity_over_ground;
  std::vector<std::size_t> order(mark_times_s.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return mark_times_s[a] < mark_times_s[b]; });
  JointCovariance joint(start, order.size());
  std::size_t next_mark = 0;
  const auto mark_until = [&](double t) {
    while (next_mark < order.size() && mark_times_s[order[next_mark]] <= t + 1e-9) {
      joint.mark();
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
  // The joint matrix holds the marks in time order: put them back in the order given.
  const Eigen::MatrixXd sorted = joint.marks();
  const auto n = static_cast<Eigen::Index>(order.size());
  out.position = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      out.position.block<2, 2>(2 * static_cast<Eigen::Index>(order[static_cast<std::size_t>(i)]),
                               2 * static_cast<Eigen::Index>(order[static_cast<std::size_t>(j)])) =
          sorted.block<2, 2>(2 * i, 2 * j);
    }
  }
  return out;
}

}  // namespace auvplan::generator
