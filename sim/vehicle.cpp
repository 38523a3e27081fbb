#include "sim/vehicle.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace auvplan::sim {

namespace {

// Exact discretisation of x' = (target - x) / tau over dt.
double first_order(double value, double target, double tau_s, double dt_s) {
  if (tau_s <= 0.0) return target;
  return target + (value - target) * std::exp(-dt_s / tau_s);
}

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

}  // namespace

Eigen::Matrix3d body_to_world(double heading_rad, double pitch_rad) {
  // Body frame: x forward, y left, z up (right-handed, like the world's east-north-up). Heading rotates about up,
  // pitch (nose up positive) about the body's left axis, i.e. a rotation by -pitch about y. World z here is "up";
  // callers negate it to get a depth rate.
  return (Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-pitch_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

void Vehicle::step(const ActuatorCommand& command, const Eigen::Vector2d& current_mps, double dt_s) {
  const double speed_demand = std::clamp(command.speed_mps, 0.0, params_.max_speed_mps);
  const double surge = first_order(state_.surge_mps, speed_demand, params_.speed_time_constant_s, dt_s);
  const double max_rate = surge / params_.min_turn_radius_m;
  const double yaw_rate = std::clamp(
      first_order(state_.yaw_rate_rps, command.yaw_rate_rps, params_.yaw_time_constant_s, dt_s), -max_rate, max_rate);
  // The pitch at which the surge flies the vertical rate limits, where they bind before the pitch limit.
  const auto rate_pitch = [&](double rate) {
    return surge > rate ? std::min(params_.max_pitch_rad, std::asin(rate / surge)) : params_.max_pitch_rad;
  };
  const double pitch_demand =
      std::clamp(command.pitch_rad, -rate_pitch(params_.max_dive_rate_mps), rate_pitch(params_.max_climb_rate_mps));
  double pitch = first_order(state_.pitch_rad, pitch_demand, params_.pitch_time_constant_s, dt_s);

  // Midpoint rule for the kinematics: average speed, heading and pitch over the step.
  const double mid_surge = 0.5 * (state_.surge_mps + surge);
  const double mid_heading = state_.heading_rad + 0.5 * yaw_rate * dt_s;
  const double mid_pitch = 0.5 * (state_.pitch_rad + pitch);
  const double horizontal = mid_surge * std::cos(mid_pitch);
  Eigen::Vector3d velocity(horizontal * std::cos(mid_heading) + current_mps.x(),
                           horizontal * std::sin(mid_heading) + current_mps.y(), -mid_surge * std::sin(mid_pitch));

  Eigen::Vector3d position = state_.position + velocity * dt_s;
  if (position.z() < 0.0) {  // the vehicle floats at the surface; it cannot climb out of the water
    position.z() = 0.0;
    velocity.z() = (position.z() - state_.position.z()) / dt_s;
    pitch = std::min(pitch, 0.0);  // at the surface the bow cannot stay up
  }
  state_.ground_acceleration = (velocity - state_.ground_velocity) / dt_s;
  state_.ground_velocity = velocity;
  state_.position = position;
  state_.surge_mps = surge;
  state_.yaw_rate_rps = yaw_rate;
  state_.pitch_rad = pitch;
  state_.heading_rad = wrap_angle(state_.heading_rad + yaw_rate * dt_s);
  state_.time_s += dt_s;
}

}  // namespace auvplan::sim
