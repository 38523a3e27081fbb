#pragma once
// The navigation uncertainty model: the 3-sigma radius grows linearly with the distance flown, at one rate on
// straights and another on turns (mission navigation.growth_straight_per_m / growth_turning_per_m).
#include <limits>

#include "generator/dubins.hpp"
#include "generator/mission.hpp"
#include "generator/rounding.hpp"

namespace auvplan::generator {

inline double growth_m(const Navigation& n, double straight_m, double turning_m) {
  return n.growth_straight_per_m * straight_m + n.growth_turning_per_m * turning_m;
}

// The horizon's cap (navigation_model.hpp) as the problem states it, rounded down to `decimals`; none: infinity.
inline double uncertainty_cap(const Navigation& n, int decimals) {
  return n.max_uncertainty_m > 0.0 ? round_down(n.max_uncertainty_m, decimals) : std::numeric_limits<double>::infinity();
}

inline double growth_m(const Navigation& n, const DubinsPath& p) {
  return growth_m(n, p.straight_length_m(), p.turning_length_m());
}

}  // namespace auvplan::generator
