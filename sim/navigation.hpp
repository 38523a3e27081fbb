#pragma once
// The vehicle's navigation system: fuses the sensor readings into the estimated pose that guidance uses.
// Horizontal: the DVL error-state filter (dvl_filter.hpp); vertical: appendix A's filter (axis_filter.hpp) on
// pressure depth, the DVL's vertical velocity and the IMU's vertical acceleration, all rotated into the world frame.
// The filter's noise model is the one the sensors are simulated with (SensorParams), i.e. a well-tuned filter.
#include <Eigen/Core>

#include "sim/axis_filter.hpp"
#include "sim/dvl_filter.hpp"
#include "sim/sensors.hpp"

namespace auvplan::sim {

struct NavigationEstimate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // x east, y north, depth down
  double heading_rad = 0.0;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // horizontal ground velocity, world frame
  double speed_mps = 0.0;                              // DVL forward speed over ground
  Eigen::Matrix2d position_covariance = Eigen::Matrix2d::Zero();
  double depth_variance_m2 = 0.0;
  long gps_fixes = 0;  // GPS readings fused so far: guidance re-plans after the estimate has jumped
};

class Navigation {
 public:
  // Starts at `position` (e.g. the last GPS fix) with a horizontal standard deviation `position_sigma_m`.
  Navigation(const Eigen::Vector3d& position, double position_sigma_m, const SensorParams& sensors,
             double vertical_acceleration_noise = 1e-2);
  void step(const SensorReadings& readings, double dt_s);
  NavigationEstimate estimate() const;
  const DvlFilter& horizontal() const { return horizontal_; }
  const AxisFilter& vertical() const { return vertical_; }

 private:
  SensorParams sensors_;
  DvlFilter horizontal_;
  AxisFilter vertical_;
  double speed_ = 0.0;
  long gps_fixes_ = 0;
};

}  // namespace auvplan::sim
