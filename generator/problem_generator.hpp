#pragma once
// The Problem Generator (section 5-1, figure 5-1): runs the five sub-planners on a mission and writes the result in
// the survey domain's vocabulary (model/survey_problem.hpp), numbers rounded safely (rounding.hpp).
#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/survey_planner.hpp"
#include "model/problem.hpp"
#include "model/survey_problem.hpp"

namespace auvplan::generator {

struct GeneratedProblem {
  SurveyLayout layout;
  LegCount leg_count;
  model::SurveyProblemData data;
  model::SurveyDomainOptions options;
  model::Problem problem;
};

GeneratedProblem generate_problem(const Mission& mission);

// The layout's numbers as problem data (used by generate_problem; exposed for tests and re-generation).
model::SurveyProblemData problem_data(const SurveyLayout& layout, const Mission& mission);

}  // namespace auvplan::generator
