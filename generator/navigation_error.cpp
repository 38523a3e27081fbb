#include "generator/navigation_error.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "generator/vehicle_model.hpp"

namespace auvplan::generator {

ErrorStepNoise step_noise(const NavigationSensors& s, double dt_s) {
  const double white = std::sqrt(s.sample_period_s * dt_s);
  return {.heading_white_rad = s.heading_noise_rad * white,
          .position_white_m = s.velocity_noise_mps * white,
          .bias_walk_variance_rad2 = s.heading_bias_walk_rad_rts * s.heading_bias_walk_rad_rts * dt_s};
}

double integrated_current_variance(const CurrentDescription& c, double t) {
  const double tau = c.variation_time_constant_s;
  if (!(c.variation_sigma_mps > 0.0) || !(tau > 0.0) || !(t > 0.0)) return 0.0;
  return 2.0 * c.variation_sigma_mps * c.variation_sigma_mps * tau * (t - tau * (1.0 - std::exp(-t / tau)));
}

ErrorCovariance error_transition(const Eigen::Vector2d& velocity_mps, double dt_s) {
  const double vx = velocity_mps.x();
  const double vy = velocity_mps.y();
  ErrorCovariance Phi = ErrorCovariance::Identity();
  Phi(0, 2) = vy * dt_s;
  Phi(1, 2) = -vx * dt_s;
  Phi(0, 3) = -vx * dt_s;
  Phi(1, 3) = -vy * dt_s;
  return Phi;
}

ErrorCovariance error_process_noise(const Eigen::Vector2d& velocity_mps, const ErrorStepNoise& noise) {
  const double vx = velocity_mps.x();
  const double vy = velocity_mps.y();
  ErrorCovariance Q = ErrorCovariance::Zero();
  const double h = noise.heading_white_rad;
  Q(0, 0) = h * h * vy * vy;
  Q(0, 1) = Q(1, 0) = -h * h * vx * vy;
  Q(1, 1) = h * h * vx * vx;
  const double d = noise.position_white_m;
  Q(0, 0) += d * d;
  Q(1, 1) += d * d;
  Q(2, 2) = noise.bias_walk_variance_rad2;
  return Q;
}

void predict_error_covariance(ErrorCovariance& P, const Eigen::Vector2d& velocity_mps, double dt_s,
                              const ErrorStepNoise& noise) {
  const ErrorCovariance Phi = error_transition(velocity_mps, dt_s);
  P = Phi * P * Phi.transpose() + error_process_noise(velocity_mps, noise);
}

Eigen::Matrix<double, 4, 2> position_fix_update(ErrorCovariance& P, double variance_in) {
  const double variance_m2 = std::max(variance_in, 1e-12);  // a perfect fix on an exact prior would give 0/0
  const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + variance_m2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const ErrorCovariance IKH = ErrorCovariance::Identity() - K * H;
  P = IKH * P * IKH.transpose() + variance_m2 * K * K.transpose();
  return K;
}

}  // namespace auvplan::generator
