#include "sim/dvl_filter.hpp"

#include <cmath>

#include "generator/navigation_error.hpp"
#include "sim/vehicle.hpp"

namespace auvplan::sim {

DvlFilter::DvlFilter(const Eigen::Vector2d& position, const Matrix4& covariance, const DvlFilterNoise& noise)
    : position_(position), P_(covariance), noise_(noise) {}

void DvlFilter::predict(double heading_measured_rad, double pitch_rad, const Eigen::Vector3d& dvl_body, double dt_s) {
  heading_ = std::remainder(heading_measured_rad - heading_bias_, 2.0 * M_PI);
  const Eigen::Vector3d world = body_to_world(heading_, pitch_rad) * dvl_body / (1.0 + dvl_scale_);
  velocity_ = world.head<2>();
  position_ += velocity_ * dt_s;

  generator::predict_error_covariance(P_, velocity_, dt_s,
                                      {.heading_white_rad = noise_.heading_noise_rad * dt_s,
                                       .position_white_m = noise_.dvl_noise_mps * dt_s,
                                       .bias_walk_variance_rad2 = noise_.heading_bias_walk_rad_rts *
                                                                  noise_.heading_bias_walk_rad_rts * dt_s});
}

void DvlFilter::update_gps(const Eigen::Vector2d& fix, double variance_in) {
  // Measurement of the error state: z = fix - position = [I 0] e + n.
  const Eigen::Vector2d z = fix - position_;
  const Eigen::Matrix<double, 4, 2> K = generator::position_fix_update(P_, variance_in);
  const Vector4 e = K * z;
  position_ += e.head<2>();
  heading_bias_ += e[2];
  dvl_scale_ += e[3];
}

}  // namespace auvplan::sim
