#include "sim/pid.hpp"

#include <algorithm>

namespace auvplan::sim {

double Pid::update(double error, double dt_s, double feed_forward) {
  const double derivative = has_previous_ && dt_s > 0.0 ? (error - previous_error_) / dt_s : 0.0;
  previous_error_ = error;
  has_previous_ = true;
  const double candidate_integral = integral_ + error * dt_s;
  const double unclamped = feed_forward + gains_.kp * error + gains_.ki * candidate_integral + gains_.kd * derivative;
  const double output = std::clamp(unclamped, gains_.output_min, gains_.output_max);
  const bool saturated_same_way = (unclamped > gains_.output_max && error > 0.0) ||
                                  (unclamped < gains_.output_min && error < 0.0);
  if (!saturated_same_way) integral_ = candidate_integral;
  return output;
}

}  // namespace auvplan::sim
