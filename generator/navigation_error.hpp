#pragma once
// The horizontal navigation error model, shared by the simulated vehicle's filter (sim/dvl_filter.hpp) and the
// planner's error propagation (navigation_model.hpp), so the covariance the plan credits and the one the vehicle
// carries are the same equations. Error state e = [dx, dy, d(heading bias), d(velocity scale)], true minus estimated:
//   de_p/dt = -J v (d_bias + n_heading) - v d_scale - n_velocity,   d_bias' = w_bias,   d_scale' = 0
// with J the 90-degree rotation and v the horizontal velocity. A GPS fix observes the position error.
#include <Eigen/Core>

namespace auvplan::generator {

using ErrorVector = Eigen::Matrix<double, 4, 1>;
using ErrorCovariance = Eigen::Matrix<double, 4, 4>;

// The noise of one step: the heading's white error over the step [rad], the position's white error over the step
// per axis [m], and the heading-bias walk's variance over the step [rad^2].
struct ErrorStepNoise {
  double heading_white_rad = 0.0;
  double position_white_m = 0.0;
  double bias_walk_variance_rad2 = 0.0;
};

// The noise of one step of dt_s from the sensors' per-sample figures (their variance is sigma^2 * period * dt).
struct NavigationSensors;
ErrorStepNoise step_noise(const NavigationSensors& sensors, double dt_s);

// Variance per axis of the integral over t of a first-order Gauss-Markov current (sigma, tau): what a current a
// velocity through the water does not see adds to the position error (0 for t <= 0).
struct CurrentDescription;
double integrated_current_variance(const CurrentDescription& current, double t_s);

// The transition Phi and the process noise Q of one step of dt_s at the horizontal velocity `velocity_mps`.
ErrorCovariance error_transition(const Eigen::Vector2d& velocity_mps, double dt_s);
ErrorCovariance error_process_noise(const Eigen::Vector2d& velocity_mps, const ErrorStepNoise& noise);

// P <- Phi P Phi^T + Q for one step of dt_s at the horizontal velocity `velocity_mps`.
void predict_error_covariance(ErrorCovariance& P, const Eigen::Vector2d& velocity_mps, double dt_s,
                              const ErrorStepNoise& noise);

// The Kalman update of a position fix with `variance_m2` per axis (Joseph form); returns the gain.
Eigen::Matrix<double, 4, 2> position_fix_update(ErrorCovariance& P, double variance_m2);

}  // namespace auvplan::generator
