#pragma once
// A torpedo-shaped, under-actuated vehicle of the LAUV class, as a kinematic model with first-order actuator
// dynamics: the vehicle can only be told how fast to go (surge), how fast to turn (yaw rate, bounded by the minimum
// turning radius at the current speed) and how steeply to climb or dive (pitch, bounded by the maximum pitch). It
// cannot move sideways by itself; an ocean current moves it over the ground (it crabs). Fixed-step integration.
// Frame: x east, y north, depth positive down, heading counter-clockwise from east (as generator/path.hpp).
#include <limits>

#include <Eigen/Core>

#include "generator/vehicle_model.hpp"

namespace auvplan::sim {

struct VehicleParams {
  double max_speed_mps = 2.0;       // LAUV: up to 4 kn
  double min_turn_radius_m = 10.0;  // yaw rate bounded by speed / radius
  double max_pitch_rad = 0.35;      // about 20 degrees
  // First-order responses to a new demand (surge; yaw rate: rudder and hull; pitch: elevators): the vehicle
  // description's (generator::VehicleResponse), which the plan times with.
  double speed_time_constant_s = generator::VehicleResponse{}.speed_time_constant_s;
  double yaw_time_constant_s = generator::VehicleResponse{}.yaw_time_constant_s;
  double pitch_time_constant_s = generator::VehicleResponse{}.pitch_time_constant_s;
  // Vertical rates through the water the vehicle can fly (infinite: only the pitch limit bounds them).
  double max_climb_rate_mps = std::numeric_limits<double>::infinity();
  double max_dive_rate_mps = std::numeric_limits<double>::infinity();
};

// Demands from the controller; the vehicle clamps them to its limits.
struct ActuatorCommand {
  double speed_mps = 0.0;
  double yaw_rate_rps = 0.0;
  double pitch_rad = 0.0;  // positive nose up (climbing)
};

struct VehicleState {
  double time_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // x east, y north, depth down [m]
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double surge_mps = 0.0;  // speed through the water along the body axis
  double yaw_rate_rps = 0.0;
  Eigen::Vector3d ground_velocity = Eigen::Vector3d::Zero();  // world frame, depth rate in z [m/s]
  Eigen::Vector3d ground_acceleration = Eigen::Vector3d::Zero();
};

class Vehicle {
 public:
  Vehicle(const VehicleParams& params, const VehicleState& initial) : params_(params), state_(initial) {}
  const VehicleState& state() const { return state_; }
  const VehicleParams& params() const { return params_; }
  // Advances by dt under `command` and the (horizontal, world-frame) water current.
  void step(const ActuatorCommand& command, const Eigen::Vector2d& current_mps, double dt_s);

 private:
  VehicleParams params_;
  VehicleState state_;
};

// Rotation from the body frame (x forward, y to port, z up) to the east-north-up frame for a heading and a pitch
// (nose up positive); roll is zero for this class. The up component is minus the depth rate.
Eigen::Matrix3d body_to_world(double heading_rad, double pitch_rad);

}  // namespace auvplan::sim
