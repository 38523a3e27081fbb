#include "sim/simulation.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "model/error.hpp"
#include "sim/navigation.hpp"
#include "sim/random.hpp"
#include "sim/segment_geometry.hpp"

namespace auvplan::sim {

namespace {

double planned_duration(const generator::Path& path, const GuidanceParams& guidance) {
  double total = 0.0;
  for (const auto& seg : path.segments) {
    if (seg.duration_s > 0.0) {
      total += seg.duration_s;
    } else {
      const double v = seg.speed_mps > 0.0 ? seg.speed_mps : guidance.default_speed_mps;
      total += segment_length(seg) / v;
    }
  }
  return total;
}

TrajectorySample sample_of(const VehicleState& truth, const NavigationEstimate& est, const Tracker& tracker) {
  TrajectorySample s;
  s.time_s = truth.time_s;
  s.true_x_m = truth.position.x();
  s.true_y_m = truth.position.y();
  s.true_depth_m = truth.position.z();
  s.true_heading_rad = truth.heading_rad;
  s.est_x_m = est.position.x();
  s.est_y_m = est.position.y();
  s.est_depth_m = est.position.z();
  s.est_heading_rad = est.heading_rad;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(est.position_covariance, Eigen::EigenvaluesOnly);
  s.sigma_m = std::sqrt(std::max(eigen.eigenvalues()[1], 0.0));
  s.cov_xx_m2 = est.position_covariance(0, 0);
  s.cov_xy_m2 = est.position_covariance(0, 1);
  s.cov_yy_m2 = est.position_covariance(1, 1);
  s.segment = tracker.segment();
  s.sonar_on = tracker.sonar_on();
  return s;
}

}  // namespace

Trajectory simulate(const generator::Path& path, const SimulationParams& params, std::uint64_t seed,
                    const AbortCheck& abort) {
  if (path.segments.empty()) throw model::InputError("simulate: the path has no segments");
  if (!(params.step_s > 0.0) || !std::isfinite(params.step_s)) {
    throw model::InputError("simulate: the step must be a positive number of seconds");
  }
  Rng rng(seed);
  const auto& first = path.segments.front();
  VehicleState initial;
  initial.position = Eigen::Vector3d(first.start.x_m, first.start.y_m, first.start_depth_m);
  initial.heading_rad = first.start.heading_rad;
  initial.surge_mps = first.speed_mps > 0.0 ? first.speed_mps : params.guidance.default_speed_mps;
  initial.ground_velocity = Eigen::Vector3d(initial.surge_mps * std::cos(initial.heading_rad),
                                            initial.surge_mps * std::sin(initial.heading_rad), 0.0);
  Vehicle vehicle(params.vehicle, initial);
  SensorSuite sensors(params.sensors, rng);
  OceanCurrent current(params.current);
  const double sigma0 = params.initial_position_sigma_m;
  const Eigen::Vector3d start_estimate = initial.position + Eigen::Vector3d(rng.normal(0.0, sigma0),
                                                                            rng.normal(0.0, sigma0), 0.0);
  Navigation navigation(start_estimate, sigma0, params.sensors);
  Tracker tracker(path, params.guidance);

  Trajectory out;
  const double limit = params.time_limit_factor * planned_duration(path, params.guidance) + 600.0;
  const double dt = params.step_s;
  const auto record_every = static_cast<long>(std::max(1.0, std::round(params.record_interval_s / dt)));
  NavigationEstimate estimate = navigation.estimate();
  estimate.speed_mps = initial.surge_mps;
  bool sonar = false;
  std::size_t segment = 0;
  for (long step = 0;; ++step) {
    const double time = vehicle.state().time_s;
    const ActuatorCommand command = tracker.update(estimate, time, dt);
    // Record on the step the tracker switches segment or sonar, so legs begin and end where the switch happened.
    const bool switched = step == 0 || tracker.sonar_on() != sonar || tracker.segment() != segment;
    if (switched || step % record_every == 0) {
      out.samples.push_back(sample_of(vehicle.state(), estimate, tracker));
      sonar = tracker.sonar_on();
      segment = tracker.segment();
    }
    if (tracker.finished()) {
      out.completed = true;
      break;
    }
    if (time > limit) break;
    if (abort && step % 500 == 0 && abort(out.samples.capacity() * sizeof(TrajectorySample))) {
      out.aborted = true;
      break;
    }
    const Eigen::Vector2d water = current.step(dt, rng);
    vehicle.step(command, water, dt);
    navigation.step(sensors.read(vehicle.state(), water, dt, rng), dt);
    estimate = navigation.estimate();
  }
  out.operation_time_s = vehicle.state().time_s;
  return out;
}

}  // namespace auvplan::sim
