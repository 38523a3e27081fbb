#include "generator/sonar.hpp"

#include <algorithm>

namespace auvplan::generator {

double range_from_pod(const std::vector<PodPoint>& curve, double k) {
  if (curve.empty()) return -1.0;
  const auto peak = std::max_element(curve.begin(), curve.end(),
                                     [](const PodPoint& a, const PodPoint& b) { return a.probability < b.probability; });
  if (peak->probability < k) return -1.0;
  for (auto it = peak; it + 1 != curve.end(); ++it) {
    const PodPoint& a = *it;
    const PodPoint& b = *(it + 1);
    if (b.probability < k) {  // crosses below k between a and b (a >= k)
      const double f = (a.probability - k) / (a.probability - b.probability);
      return a.range_m + f * (b.range_m - a.range_m);
    }
  }
  return curve.back().range_m;  // still >= k at the last point: the curve says nothing beyond it
}

}  // namespace auvplan::generator
