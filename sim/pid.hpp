#pragma once
// A discrete PID controller with output limits and anti-windup (the integral stops growing while the output is
// saturated in the direction of the error).
#include <limits>

namespace auvplan::sim {

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double output_min = -std::numeric_limits<double>::infinity();
  double output_max = std::numeric_limits<double>::infinity();
};

class Pid {
 public:
  explicit Pid(const PidGains& gains) : gains_(gains) {}
  // `error` = reference - measurement; `feed_forward` is added before the limits.
  double update(double error, double dt_s, double feed_forward = 0.0);
  void reset() { integral_ = 0.0; has_previous_ = false; }

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace auvplan::sim
