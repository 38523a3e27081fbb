#pragma once
// The vehicle's sensors, sampled once per simulation step: IMU (gravity-compensated body-frame accelerations with
// white noise and a random-walk bias; heading and pitch from the attitude solution, the heading with white noise and
// a random-walk bias), DVL (body-frame velocity over the ground, with white noise and a per-run scale-factor error),
// pressure depth (white noise) and GPS (white noise), the GPS only after the vehicle has been at the surface for a
// configurable time. Default values and their sources: docs/simulation.md and docs/mission-format.md.
#include <optional>

#include <Eigen/Core>

#include "generator/vehicle_model.hpp"
#include "sim/random.hpp"
#include "sim/vehicle.hpp"

namespace auvplan::sim {

// The sensors' error model is the vehicle's, described once (generator/vehicle_model.hpp): the planner's uncertainty
// numbers are propagated from the same values.
using SensorParams = generator::NavigationSensors;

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
  // `water_current_mps` (world frame, horizontal) matters only to a velocity sensor that measures through the water.
  SensorReadings read(const VehicleState& truth, const Eigen::Vector2d& water_current_mps, double dt_s, Rng& rng);
  SensorReadings read(const VehicleState& truth, double dt_s, Rng& rng) {
    return read(truth, Eigen::Vector2d::Zero(), dt_s, rng);
  }
  const SensorErrors& errors() const { return errors_; }
  const SensorParams& params() const { return params_; }

 private:
  SensorParams params_;
  SensorErrors errors_;
  double surface_since_s_ = -1.0;  // time the vehicle reached the surface, < 0 when submerged
  double next_gps_s_ = 0.0;
};

}  // namespace auvplan::sim
