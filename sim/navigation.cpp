#include "sim/navigation.hpp"

#include "sim/vehicle.hpp"

namespace auvplan::sim {

namespace {

DvlFilter::Matrix4 initial_covariance(double position_sigma_m, const SensorParams& s) {
  DvlFilter::Vector4 diagonal(position_sigma_m * position_sigma_m, position_sigma_m * position_sigma_m,
                              s.heading_bias_initial_rad * s.heading_bias_initial_rad,
                              s.velocity_scale_sigma * s.velocity_scale_sigma);
  return diagonal.asDiagonal();
}

}  // namespace

Navigation::Navigation(const Eigen::Vector3d& position, double position_sigma_m, const SensorParams& sensors,
                       double vertical_acceleration_noise)
    : sensors_(sensors),
      horizontal_(position.head<2>(), initial_covariance(position_sigma_m, sensors),
                  DvlFilterNoise{sensors.heading_noise_rad, sensors.heading_bias_walk_rad_rts, sensors.velocity_noise_mps}),
      vertical_(Eigen::Vector3d(position.z(), 0.0, 0.0),
                Eigen::Vector3d(sensors.depth_noise_m * sensors.depth_noise_m, 0.01, 0.01).asDiagonal(),
                vertical_acceleration_noise) {}

void Navigation::step(const SensorReadings& r, double dt_s) {
  horizontal_.predict(r.heading_rad, r.pitch_rad, r.dvl_body, dt_s);
  if (r.gps) {
    horizontal_.update_gps(*r.gps, sensors_.gps_noise_m * sensors_.gps_noise_m);
    ++gps_fixes_;
  }
  speed_ = r.dvl_body.x() / (1.0 + horizontal_.dvl_scale());

  // Vertical channel (appendix A): rotate the body-frame readings into the world frame; up becomes depth rate.
  const Eigen::Matrix3d to_world = body_to_world(horizontal_.heading_rad(), r.pitch_rad);
  const double depth_rate = -(to_world.row(2).dot(r.dvl_body));
  const double depth_acceleration = -(to_world.row(2).dot(r.accel_body));
  vertical_.predict(dt_s);
  vertical_.update(AxisFilter::kAcceleration, depth_acceleration,
                   sensors_.accel_noise_mps2 * sensors_.accel_noise_mps2);
  vertical_.update(AxisFilter::kVelocity, depth_rate, sensors_.velocity_noise_mps * sensors_.velocity_noise_mps);
  vertical_.update(AxisFilter::kPosition, r.depth_m, sensors_.depth_noise_m * sensors_.depth_noise_m);
}

NavigationEstimate Navigation::estimate() const {
  NavigationEstimate e;
  e.position = Eigen::Vector3d(horizontal_.position().x(), horizontal_.position().y(),
                               vertical_.state()[AxisFilter::kPosition]);
  e.heading_rad = horizontal_.heading_rad();
  e.velocity = horizontal_.velocity();
  e.speed_mps = speed_;
  e.position_covariance = horizontal_.position_covariance();
  e.depth_variance_m2 = vertical_.covariance()(0, 0);
  e.gps_fixes = gps_fixes_;
  return e;
}

}  // namespace auvplan::sim
