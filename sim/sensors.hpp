#pragma once
// The vehicle's sensors, sampled once per simulation step: IMU (gravity-compensated body-frame accelerations with
// white noise and a random-walk bias; heading and pitch from the attitude solution, the heading with white noise and
// a random-walk bias), DVL (body-frame velocity over the ground, with white noise and a per-run scale-factor error),
// pressure depth (white noise) and GPS (white noise), the GPS only after the vehicle has been at the surface for a
// configurable time. Default values and their sources: docs/simulation.md.
#include <optional>

#include <Eigen/Core>

#include "sim/random.hpp"
#include "sim/vehicle.hpp"

namespace auvplan::sim {

struct SensorParams {
  double accel_noise_mps2 = 0.01;            // per sample
  double accel_bias_initial_mps2 = 0.005;    // sigma of the turn-on bias
  double accel_bias_walk_mps2_rts = 1e-4;    // random-walk intensity, m/s^2 per sqrt(s)
  double heading_noise_rad = 0.002;          // per sample
  double heading_bias_initial_rad = 0.0;     // sigma of the heading error at the start (after alignment)
  double heading_bias_walk_rad_rts = 1.3e-3;  // random-walk intensity, rad per sqrt(s) (calibrated, simulation.md)
  double pitch_noise_rad = 0.002;
  double dvl_noise_mps = 0.01;               // per sample, per body axis
  double dvl_scale_sigma = 0.002;            // per-run scale-factor error (fraction)
  double depth_noise_m = 0.05;
  double gps_noise_m = 1.5;                  // per horizontal axis
  double gps_surface_time_s = 7.5;           // time at the surface before the first fix (thesis: 5 to 10 s)
  double gps_period_s = 1.0;
  double surface_depth_m = 0.3;              // the antenna is out of the water above this depth
};

struct SensorReadings {
  Eigen::Vector3d accel_body;  // forward, port, up [m/s^2]
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  Eigen::Vector3d dvl_body;    // forward, port, up [m/s]
  double depth_m = 0.0;
  std::optional<Eigen::Vector2d> gps;
};

// The hidden sensor errors of one run, exposed for tests and for the filter-consistency checks.
struct SensorErrors {
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  double heading_bias_rad = 0.0;
  double dvl_scale = 0.0;
};

class SensorSuite {
 public:
  // Draws the run's turn-on errors from `rng`.
  SensorSuite(const SensorParams& params, Rng& rng);
  SensorReadings read(const VehicleState& truth, double dt_s, Rng& rng);
  const SensorErrors& errors() const { return errors_; }
  const SensorParams& params() const { return params_; }

 private:
  SensorParams params_;
  SensorErrors errors_;
  double surface_since_s_ = -1.0;  // time the vehicle reached the surface, < 0 when submerged
  double next_gps_s_ = 0.0;
};

}  // namespace auvplan::sim
