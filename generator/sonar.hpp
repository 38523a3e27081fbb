#pragma once
// Sonar range from a probability-of-detection curve and a threshold k (eq. 3-1: covered where p(r) >= k).
#include <vector>

namespace auvplan::generator {

struct PodPoint {
  double range_m = 0.0;  // lateral distance from the vehicle
  double probability = 0.0;
};

// The largest lateral distance r with p(r) >= k, p linear between the points, searching outward from the curve's
// peak (so a low value near the vehicle, the nadir gap, is neglected as in the thesis). Returns a negative value
// when the curve never reaches k. The points must have strictly increasing ranges (checked by the caller).
double range_from_pod(const std::vector<PodPoint>& curve, double k);

}  // namespace auvplan::generator
