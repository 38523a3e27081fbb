#pragma once
// The Kalman filter of the thesis's appendix A for one world axis: state q = [position, velocity, acceleration],
// transition A integrating over dt, process noise on the acceleration entering through B, and scalar
// measurements of any state. The 15-state filter of appendix A has block-diagonal A, B, Q, C and R once the body-frame
// measurements are rotated into the world frame, so with a block-diagonal initial covariance it is exactly three
// of these per position axis and independent ones per angle; sim/ uses it for the vertical channel (pressure, DVL and
// IMU). The formulas are the corrected ones of thesis-notes.md:
//   predict  q = A q,  P = A P A^T + B Q B^T
//   update   K = P C^T (R + C P C^T)^-1,  q = q + K (m - C q),  P = (I - K C) P  (evaluated in Joseph form).
#include <Eigen/Core>

namespace auvplan::sim {

class AxisFilter {
 public:
  enum State : int { kPosition = 0, kVelocity = 1, kAcceleration = 2 };
  // `acceleration_noise` is Q, the variance of the per-step acceleration noise w_k.
  AxisFilter(const Eigen::Vector3d& initial, const Eigen::Matrix3d& covariance, double acceleration_noise);
  void predict(double dt_s);
  // A measurement of one state with variance `variance` (one row of C and one diagonal entry of R).
  void update(State measured, double value, double variance);
  const Eigen::Vector3d& state() const { return q_; }
  const Eigen::Matrix3d& covariance() const { return P_; }

 private:
  Eigen::Vector3d q_;
  Eigen::Matrix3d P_;
  double acceleration_noise_;
};

}  // namespace auvplan::sim
