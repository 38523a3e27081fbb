#pragma once
// Horizontal navigation: DVL dead reckoning with an error-state Kalman filter. The nominal position integrates the
// DVL's body-frame velocity over the ground, rotated into the world frame with the estimated heading (AHRS heading
// minus the estimated heading bias) and divided by the estimated DVL scale factor. The filter estimates the errors
// of that integration, e = [dx, dy, d(heading bias), d(DVL scale)] (true minus estimated), with the linearised model
//   de_p/dt = -J v (d_bias + n_heading) - v d_scale - n_dvl,   d_bias' = w_bias,   d_scale' = 0
// (J the 90-degree rotation, v the estimated horizontal velocity): exactly the error growth of sensors/, so the
// covariance is an honest bound. A GPS fix observes the position error; the correlations built up while moving let it
// correct the heading bias and the scale factor too. After each fix the estimated errors are injected and reset.
// Why not appendix A's linear filter horizontally: it treats the rotated DVL velocity as white, so its covariance
// ignores heading-bias drift, the dominant error of DVL navigation; the error state models it (docs/simulation.md).
#include <Eigen/Core>

namespace auvplan::sim {

struct DvlFilterNoise {
  double heading_noise_rad = 0.0;          // per step
  double heading_bias_walk_rad_rts = 0.0;  // per sqrt(s)
  double dvl_noise_mps = 0.0;              // per step and axis
};

class DvlFilter {
 public:
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;
  DvlFilter(const Eigen::Vector2d& position, const Matrix4& covariance, const DvlFilterNoise& noise);
  // One dead-reckoning step: heading from the AHRS, pitch, body-frame DVL velocity.
  void predict(double heading_measured_rad, double pitch_rad, const Eigen::Vector3d& dvl_body, double dt_s);
  void update_gps(const Eigen::Vector2d& fix, double variance_m2);

  const Eigen::Vector2d& position() const { return position_; }
  double heading_rad() const { return heading_; }
  const Eigen::Vector2d& velocity() const { return velocity_; }  // estimated horizontal ground velocity, world frame
  double heading_bias_rad() const { return heading_bias_; }
  double dvl_scale() const { return dvl_scale_; }
  const Matrix4& covariance() const { return P_; }
  Eigen::Matrix2d position_covariance() const { return P_.topLeftCorner<2, 2>(); }

 private:
  Eigen::Vector2d position_;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  double heading_ = 0.0;
  double heading_bias_ = 0.0;
  double dvl_scale_ = 0.0;
  Matrix4 P_;
  DvlFilterNoise noise_;
};

}  // namespace auvplan::sim
