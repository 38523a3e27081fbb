#include "sim/dvl_filter.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "sim/vehicle.hpp"

namespace auvplan::sim {

DvlFilter::DvlFilter(const Eigen::Vector2d& position, const Matrix4& covariance, const DvlFilterNoise& noise)
    : position_(position), P_(covariance), noise_(noise) {}

void DvlFilter::predict(double heading_measured_rad, double pitch_rad, const Eigen::Vector3d& dvl_body, double dt_s) {
  heading_ = std::remainder(heading_measured_rad - heading_bias_, 2.0 * M_PI);
  const Eigen::Vector3d world = body_to_world(heading_, pitch_rad) * dvl_body / (1.0 + dvl_scale_);
  velocity_ = world.head<2>();
  position_ += velocity_ * dt_s;

  const double vx = velocity_.x();
  const double vy = velocity_.y();
  Matrix4 Phi = Matrix4::Identity();
  Phi(0, 2) = vy * dt_s;
  Phi(1, 2) = -vx * dt_s;
  Phi(0, 3) = -vx * dt_s;
  Phi(1, 3) = -vy * dt_s;
  Matrix4 Q = Matrix4::Zero();
  const double h = noise_.heading_noise_rad * dt_s;
  Q(0, 0) = h * h * vy * vy;
  Q(0, 1) = Q(1, 0) = -h * h * vx * vy;
  Q(1, 1) = h * h * vx * vx;
  const double d = noise_.dvl_noise_mps * dt_s;
  Q(0, 0) += d * d;
  Q(1, 1) += d * d;
  Q(2, 2) = noise_.heading_bias_walk_rad_rts * noise_.heading_bias_walk_rad_rts * dt_s;
  P_ = Phi * P_ * Phi.transpose() + Q;
}

void DvlFilter::update_gps(const Eigen::Vector2d& fix, double variance_in) {
  const double variance_m2 = std::max(variance_in, 1e-12);  // a perfect fix on an exact prior would give 0/0
  // Measurement of the error state: z = fix - position = [I 0] e + n.
  const Eigen::Vector2d z = fix - position_;
  const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + variance_m2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S.inverse();
  const Vector4 e = K * z;
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1.0;
  const Matrix4 IKH = Matrix4::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + variance_m2 * K * K.transpose();
  position_ += e.head<2>();
  heading_bias_ += e[2];
  dvl_scale_ += e[3];
}

}  // namespace auvplan::sim
