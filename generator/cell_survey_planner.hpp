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
#include <optional>
#include <vector>

#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/survey_planner.hpp"

namespace auvplan::generator {

// extra_legs[i]: legs beyond the least covering count for the i-th cell in visiting order (the order of
// SurveyLayout::cells), where the no-fix lawnmower still flies them (the planning system's re-plan of cells whose
// realised bands left part of them uncovered).
// cells_apart, if given, is SurveyLayout::cells_apart of an earlier layout of the mission: its choice between a
// sweep split at the zones and the decomposition without one is kept, not made again.
SurveyLayout plan_cell_survey(const Mission& mission, LegCount* count = nullptr,
                              const std::vector<int>& extra_legs = {}, std::optional<bool> cells_apart = std::nullopt);

}  // namespace auvplan::generator
