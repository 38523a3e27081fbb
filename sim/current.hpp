#pragma once
// Ocean current: a constant horizontal current plus a random variation, a first-order Gauss-Markov process per axis
// (standard deviation sigma, correlation time tau). Uniform in space over a survey area of a few hundred metres.
#include <Eigen/Core>

#include "sim/random.hpp"

namespace auvplan::sim {

struct CurrentParams {
  Eigen::Vector2d mean_mps = Eigen::Vector2d::Zero();  // east, north
  double variation_sigma_mps = 0.0;
  double variation_time_constant_s = 600.0;
};

class OceanCurrent {
 public:
  explicit OceanCurrent(const CurrentParams& params);
  // The current now; advances the random variation by dt (draws two normals only if the variation is on).
  Eigen::Vector2d step(double dt_s, Rng& rng);

 private:
  CurrentParams params_;
  Eigen::Vector2d variation_ = Eigen::Vector2d::Zero();
};

}  // namespace auvplan::sim
