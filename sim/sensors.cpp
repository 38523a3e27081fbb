#include "sim/sensors.hpp"

#include <cmath>

namespace auvplan::sim {

SensorSuite::SensorSuite(const SensorParams& params, Rng& rng) : params_(params) {
  for (int i = 0; i < 3; ++i) errors_.accel_bias[i] = rng.normal(0.0, params_.accel_bias_initial_mps2);
  errors_.heading_bias_rad = rng.normal(0.0, params_.heading_bias_initial_rad);
  errors_.dvl_scale = rng.normal(0.0, params_.velocity_scale_sigma);
}

SensorReadings SensorSuite::read(const VehicleState& truth, const Eigen::Vector2d& water_current_mps, double dt_s,
                                 Rng& rng) {
  SensorReadings out;
  const Eigen::Matrix3d to_world = body_to_world(truth.heading_rad, truth.pitch_rad);
  // The vehicle state keeps depth rates (down); the body frame is up-positive.
  const Eigen::Vector3d accel_up(truth.ground_acceleration.x(), truth.ground_acceleration.y(),
                                 -truth.ground_acceleration.z());
  // A DVL measures the velocity over the ground; without one, the speed estimate is through the water.
  const Eigen::Vector2d horizontal = params_.velocity_over_ground
                                         ? Eigen::Vector2d(truth.ground_velocity.head<2>())
                                         : Eigen::Vector2d(truth.ground_velocity.head<2>() - water_current_mps);
  const Eigen::Vector3d velocity_up(horizontal.x(), horizontal.y(), -truth.ground_velocity.z());

  const double walk = std::sqrt(dt_s);
  for (int i = 0; i < 3; ++i) errors_.accel_bias[i] += rng.normal(0.0, params_.accel_bias_walk_mps2_rts * walk);
  errors_.heading_bias_rad += rng.normal(0.0, params_.heading_bias_walk_rad_rts * walk);

  const Eigen::Vector3d accel_body = to_world.transpose() * accel_up;
  const Eigen::Vector3d velocity_body = to_world.transpose() * velocity_up;
  for (int i = 0; i < 3; ++i) {
    out.accel_body[i] = accel_body[i] + errors_.accel_bias[i] + rng.normal(0.0, params_.accel_noise_mps2);
  }
  out.heading_rad = std::remainder(
      truth.heading_rad + errors_.heading_bias_rad + rng.normal(0.0, params_.heading_noise_rad), 2.0 * M_PI);
  out.pitch_rad = truth.pitch_rad + rng.normal(0.0, params_.pitch_noise_rad);
  for (int i = 0; i < 3; ++i) {
    out.dvl_body[i] = (1.0 + errors_.dvl_scale) * velocity_body[i] + rng.normal(0.0, params_.velocity_noise_mps);
  }
  out.depth_m = truth.position.z() + rng.normal(0.0, params_.depth_noise_m);

  if (truth.position.z() <= params_.gps_antenna_depth_m) {
    if (surface_since_s_ < 0.0) {
      surface_since_s_ = truth.time_s;
      next_gps_s_ = truth.time_s + params_.gps_time_to_fix_s;
    }
    if (truth.time_s + 1e-9 >= next_gps_s_) {
      const double ex = rng.normal(0.0, params_.gps_noise_m);
      const double ey = rng.normal(0.0, params_.gps_noise_m);
      out.gps = Eigen::Vector2d(truth.position.x() + ex, truth.position.y() + ey);
      next_gps_s_ += params_.gps_period_s;
    }
  } else {
    surface_since_s_ = -1.0;
  }
  return out;
}

}  // namespace auvplan::sim
