#pragma once
// The survey planner (section 5-1-1, figure 5-2): the minimum-area bounding rectangle of the area, legs along its
// longest (or shortest) edge, as many legs as a lawnmower needs when no uncertainty-reducing action is used, then
// equidistant legs of equal length with waypoints at their ends.
//
// Leg count. With swath r = 2 * range_per_side (the domain's sonar_range), the domain credits a leg flown with
// uncertainty u at its start and g = uncertainty_survey over it with r - (u + g) of width (eq. 4-1 at the leg's end,
// where its uncertainty is largest) and forbids it once u + g >= r or u + g exceeds the horizon's cap
// (max_uncertainty, navigation_model.hpp). The planner lays the legs in lawnmower order from the side nearest the
// start: u_0 = u_init + growth(start -> leg 0), u_{i+1} = u_i + g + growth(U-turn to the next leg), all with the
// problem's rounded numbers, and takes the least n with sum (r - u_i - g) >= area_width. So the no-fix lawnmower plan
// is always a valid plan of the generated problem. When even that fails and GPS fixes are allowed, the count assumes
// a GPS fix on the turn before every leg whose credit would fall below half the swath or whose end would pass the
// cap; otherwise the mission is rejected (InputError).
#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

struct LegCount {
  int legs = 0;
  int assumed_fixes = 0;  // GPS fixes the count relied on (0: the no-fix lawnmower covers the area)
};

// Fills rectangle, axes, legs, waypoints, leg_length, area_width, spacing and uncertainty_survey.
SurveyLayout plan_survey(const Mission& mission, LegCount* count = nullptr);

}  // namespace auvplan::generator
