#include "generator/via_pairs.hpp"

#include <algorithm>
#include <cmath>

namespace auvplan::generator {

std::vector<std::pair<std::string, std::string>> via_pairs(const SurveyLayout& layout, Point2 entry, Point2 exit,
                                                           int k) {
  const auto distance = [](Point2 a, Point2 b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); };
  std::vector<std::pair<std::string, std::string>> out;
  for (const Waypoint& from : layout.waypoints) {
    const Leg* own = layout.leg_of(from.name);
    std::vector<std::pair<double, std::size_t>> candidates;
    for (std::size_t j = 0; j < layout.waypoints.size(); ++j) {
      const Waypoint& to = layout.waypoints[j];
      if (to.name == from.name || to.name == "start") continue;
      if (own != nullptr && (own->a == to.name || own->b == to.name)) continue;
      candidates.emplace_back(distance(from.position, entry) + distance(exit, to.position), j);
    }
    std::sort(candidates.begin(), candidates.end());
    const std::size_t n = std::min(candidates.size(), static_cast<std::size_t>(std::max(k, 0)));
    for (std::size_t c = 0; c < n; ++c) out.emplace_back(from.name, layout.waypoints[candidates[c].second].name);
  }
  return out;
}

}  // namespace auvplan::generator
