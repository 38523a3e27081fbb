#pragma once
// The navigation uncertainty model: the 3-sigma radius grows linearly with the distance flown, at one rate on
// straights and another on turns (mission navigation.growth_straight_per_m / growth_turning_per_m).
#include "generator/dubins.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

inline double growth_m(const Navigation& n, double straight_m, double turning_m) {
  return n.growth_straight_per_m * straight_m + n.growth_turning_per_m * turning_m;
}

inline double growth_m(const Navigation& n, const DubinsPath& p) {
  return growth_m(n, p.straight_length_m(), p.turning_length_m());
}

}  // namespace auvplan::generator
