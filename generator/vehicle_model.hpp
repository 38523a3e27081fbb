#pragma once
// The vehicle, described once (issue 14): its navigation sensors, its performance limits and the water it flies in.
// The Problem Generator derives the planner's uncertainty numbers from this description (navigation_model.hpp) and
// sim/ builds its simulated sensors, filter and vehicle from the same values, so the plan and the vehicle that flies
// it cannot describe two different vehicles. Named navigation grades stand for the usual sensor suites; each is
// documented with the data-sheet figures it stands for in docs/mission-format.md ("Navigation grades").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace auvplan::generator {

// The error model of the navigation sensors, all 1-sigma. Heading errors: white noise per sample plus a bias that
// starts at heading_bias_initial_rad and walks at heading_bias_walk_rad_rts (rad per sqrt(s)). Velocity: the DVL's
// body-frame velocity over the ground (without a DVL: a speed-through-water estimate, so a current is not seen),
// white noise per sample and axis plus a per-run scale-factor error.
struct NavigationSensors {
  double accel_noise_mps2 = 0.01;
  double accel_bias_initial_mps2 = 0.005;
  double accel_bias_walk_mps2_rts = 1e-4;
  double heading_noise_rad = 0.002;
  double heading_bias_initial_rad = 0.0;
  double heading_bias_walk_rad_rts = 1.3e-3;
  double pitch_noise_rad = 0.002;
  bool velocity_over_ground = true;  // false: no DVL, the velocity is through the water
  double velocity_noise_mps = 0.01;
  double velocity_scale_sigma = 0.002;
  double depth_noise_m = 0.05;
  double gps_noise_m = 1.5;        // per horizontal axis
  double gps_time_to_fix_s = 7.5;  // time at the surface before the first fix
  double gps_period_s = 1.0;
  double gps_antenna_depth_m = 0.3;  // the antenna is out of the water above this depth
  double sample_period_s = 0.2;      // the white noises above are per sample at this period (5 Hz AHRS / DVL)
  friend bool operator==(const NavigationSensors&, const NavigationSensors&) = default;
};

// Limits the vehicle can fly; unset: the mission asks nothing of it that a limit would cap.
struct PerformanceLimits {
  std::optional<double> max_speed_mps;
  std::optional<double> max_climb_rate_mps;
  std::optional<double> max_dive_rate_mps;
  std::optional<double> max_depth_m;  // the vehicle's rated depth: the survey depth and every plan point within it
  friend bool operator==(const PerformanceLimits&, const PerformanceLimits&) = default;
};

// How fast the vehicle answers a new demand: the first-order time constants of its surge, yaw rate and pitch (LAUV
// class). The simulated vehicle flies with them (sim/vehicle.hpp); the plan times what they cost where they cost
// time it must give: a climb flown at the pitch limit from level lags by the pitch response, so the vehicle reaches
// the surface late and flies the first metres of the surface run still under water.
struct VehicleResponse {
  double speed_time_constant_s = 3.0;
  double yaw_time_constant_s = 1.0;
  double pitch_time_constant_s = 2.0;
  // How far, in time, the depth lags a slope flown at the pitch limit: the depth controller has no pitch left to
  // catch up with, so the lag the pitch response leaves at the slope's start stays (twice its time constant).
  double depth_lag_s() const { return 2.0 * pitch_time_constant_s; }
  friend bool operator==(const VehicleResponse&, const VehicleResponse&) = default;
};

// A horizontal current: a mean plus a first-order Gauss-Markov variation per axis.
struct CurrentDescription {
  double east_mps = 0.0;
  double north_mps = 0.0;
  double variation_sigma_mps = 0.0;
  double variation_time_constant_s = 600.0;
  friend bool operator==(const CurrentDescription&, const CurrentDescription&) = default;
};

struct NavigationGrade {
  std::string name;
  std::string description;  // what it stands for, with its sources
  NavigationSensors sensors;
};

// The named grades: "mems_ahrs_dvl" (the calibrated default), "fog_ins_dvl", "mems_ahrs_no_dvl".
const std::vector<NavigationGrade>& navigation_grades();
std::optional<NavigationGrade> find_navigation_grade(std::string_view name);
std::string navigation_grade_names();  // "a, b, c" for error messages

// The default grade: the one the simulator was calibrated with (docs/simulation.md, "Calibration").
const NavigationGrade& default_navigation_grade();

// Every noise of `s` (and the GPS error) multiplied by k: the noise model of a vehicle k times worse.
NavigationSensors scaled(const NavigationSensors& s, double k, bool scale_gps);

}  // namespace auvplan::generator
