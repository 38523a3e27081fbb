#include "sim/axis_filter.hpp"

#include <algorithm>

namespace auvplan::sim {

AxisFilter::AxisFilter(const Eigen::Vector3d& initial, const Eigen::Matrix3d& covariance, double acceleration_noise)
    : q_(initial), P_(covariance), acceleration_noise_(acceleration_noise) {}

void AxisFilter::predict(double dt_s) {
  Eigen::Matrix3d A;
  A << 1.0, dt_s, 0.5 * dt_s * dt_s,  //
      0.0, 1.0, dt_s,                 //
      0.0, 0.0, 1.0;
  const Eigen::Vector3d B(0.5 * dt_s * dt_s, dt_s, 1.0);
  q_ = A * q_;
  P_ = A * P_ * A.transpose() + B * acceleration_noise_ * B.transpose();
}

void AxisFilter::update(State measured, double value, double variance_in) {
  // A perfect sensor (variance 0, as in the noise-free tests) would make the gain 0/0 with an exact prior: floor it.
  const double variance = std::max(variance_in, 1e-12);
  const int i = measured;
  const double innovation_variance = variance + P_(i, i);  // R + C P C^T for C = e_i^T
  const Eigen::Vector3d K = P_.col(i) / innovation_variance;
  q_ += K * (value - q_[i]);
  // Joseph form (I - K C) P (I - K C)^T + K R K^T: algebraically (I - K C) P, but stays symmetric and positive.
  Eigen::Matrix3d IKC = Eigen::Matrix3d::Identity();
  IKC.col(i) -= K;
  P_ = IKC * P_ * IKC.transpose() + K * variance * K.transpose();
}

}  // namespace auvplan::sim
