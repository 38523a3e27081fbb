#pragma once
// One simulated execution of a path: vehicle, current, sensors, navigation and tracker stepped together with a fixed
// step, recording the true and the estimated trajectory. Deterministic given the seed.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "generator/path.hpp"
#include "sim/current.hpp"
#include "sim/guidance.hpp"
#include "sim/sensors.hpp"
#include "sim/vehicle.hpp"

namespace auvplan::sim {

struct SimulationParams {
  double step_s = 0.2;
  double record_interval_s = 1.0;        // trajectory samples (plus every sonar switch)
  double initial_position_sigma_m = 1.5;  // the run starts from a GPS fix
  double time_limit_factor = 3.0;         // give up after this times the planned duration plus 600 s
  VehicleParams vehicle;
  SensorParams sensors;
  CurrentParams current;
  GuidanceParams guidance;
};

struct TrajectorySample {
  double time_s = 0.0;
  double true_x_m = 0.0, true_y_m = 0.0, true_depth_m = 0.0, true_heading_rad = 0.0;
  double est_x_m = 0.0, est_y_m = 0.0, est_depth_m = 0.0, est_heading_rad = 0.0;
  double sigma_m = 0.0;  // square root of the largest eigenvalue of the estimated horizontal position covariance
  double cov_xx_m2 = 0.0, cov_xy_m2 = 0.0, cov_yy_m2 = 0.0;  // the filter's horizontal position covariance
  std::size_t segment = 0;
  bool sonar_on = false;
};

struct Trajectory {
  std::vector<TrajectorySample> samples;
  double operation_time_s = 0.0;
  bool completed = false;  // false if the time limit stopped the run
  bool aborted = false;    // the caller's `abort` stopped it (a resource limit, not the mission's time limit)
};

// Asked every 500 steps with the bytes the trace holds so far: true stops the run (Trajectory::aborted).
using AbortCheck = std::function<bool(std::size_t trace_bytes)>;

// Runs the path once with the random stream `seed`. Throws model::InputError for an empty path or a bad step.
Trajectory simulate(const generator::Path& path, const SimulationParams& params, std::uint64_t seed,
                    const AbortCheck& abort = {});

}  // namespace auvplan::sim
