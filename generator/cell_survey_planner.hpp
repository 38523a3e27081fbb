#pragma once
// The survey planner for decomposed areas (issue 16): the surveyed region (areas minus holes minus grown no-go
// zones) is split into cells with a leg direction each (area_decomposition.hpp), the cells are visited nearest
// first from the start, and each cell gets the least number of equidistant legs for which the no-fix lawnmower over
// it, continued from the cells before, credits the cell's width (the domain's guard and credit as in
// survey_planner.hpp, with the problem's rounded numbers). The one PDDL problem then holds every cell's legs.
//
// Each leg has its own (leg_length a b) and (uncertainty_survey a b) (survey_domain.hpp, per_leg): its length
// between its waypoints and the growth over it; area_width is the sum of the cells' widths: surveying all legs
// credits at least every cell's width, so the no-fix lawnmower plan is a valid plan.
#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/survey_planner.hpp"

namespace auvplan::generator {

SurveyLayout plan_cell_survey(const Mission& mission, LegCount* count = nullptr);

}  // namespace auvplan::generator
