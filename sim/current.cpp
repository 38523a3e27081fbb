#include "sim/current.hpp"

#include <cmath>

namespace auvplan::sim {

OceanCurrent::OceanCurrent(const CurrentParams& params) : params_(params) {}

Eigen::Vector2d OceanCurrent::step(double dt_s, Rng& rng) {
  const Eigen::Vector2d now = params_.mean_mps + variation_;
  if (params_.variation_sigma_mps > 0.0) {
    // Exact discretisation of the Gauss-Markov process: stationary variance sigma^2.
    const double phi = std::exp(-dt_s / params_.variation_time_constant_s);
    const double drive = params_.variation_sigma_mps * std::sqrt(1.0 - phi * phi);
    const double ex = rng.normal();
    const double ey = rng.normal();
    variation_ = phi * variation_ + drive * Eigen::Vector2d(ex, ey);
  }
  return now;
}

}  // namespace auvplan::sim
