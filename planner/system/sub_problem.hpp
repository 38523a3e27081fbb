#pragma once
// The sub-problem of Algorithm 3.1 line 5 (section 5-3, figure 5-6b; docs/system.md): after a kept plan prefix, the
// rest of the survey rectangle is re-laid from the state the prefix ends in, and planned from there with the
// uncertainty-reducing action forced as the first move.
//
// The remaining region is the strip of the rectangle across-track that the prefix's credited bands do not cover: the
// prefix's legs are packed without overlap against one side (the side their provisional offsets lie nearer), so the
// strip is [w, W] (or [0, W - w]) with w the width the prefix credits. Its legs are equidistant (figure 5-2c) and as
// many as a lawnmower sweeping the strip from the prefix's side needs after the forced move (conservative numbers:
// the largest value any forced move assigns). The vehicle starts where the prefix ends (the end of the last leg's
// run-out, heading along it) with the uncertainty and data it has there. The sub-problem's "start" offers only the
// forced kind of move (a GPS fix, or a revisit of the same area); everything else is generated as for the initial
// problem (section 5-1).
#include <optional>
#include <string>

#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/problem.hpp"
#include "model/survey_problem.hpp"
#include "planner/system/full_model.hpp"

namespace auvplan::system {

struct SubProblem {
  generator::Mission mission;     // start pose and initial uncertainty are the prefix's end
  generator::SurveyLayout layout; // the strip's legs (across offsets in the whole rectangle's coordinates)
  model::SurveyProblemData data;
  model::SurveyDomainOptions options;
  model::Problem problem;
  double strip_from_m = 0.0, strip_to_m = 0.0;
};

// The initial problem with one more (equidistant) leg than the survey planner laid: the re-plan of a plan that flew
// every leg and still credited too little in the full model (planning_system.cpp). Not the initial problem itself,
// which is generate's unchanged (docs/system.md).
generator::GeneratedProblem with_spare_leg(const generator::GeneratedProblem& generated, const generator::Mission& mission);

// The initial problem of a decomposed area laid again with extra_legs[i] more legs in its i-th cell
// (generator::plan_cell_survey), its moves planned again: the re-plan of cells whose realised bands left part of them
// uncovered (planning_system.cpp).
generator::GeneratedProblem with_extra_cell_legs(const generator::GeneratedProblem& generated,
                                                 const generator::Mission& mission, const std::vector<int>& extra_legs);

// A PDDL-safe problem name from a mission name.
std::string problem_name(const std::string& mission_name, const std::string& suffix);

// nullopt when the prefix already covers the whole width or no forced move exists.
std::optional<SubProblem> make_sub_problem(const generator::Mission& mission, const generator::SurveyLayout& base,
                                           const Realisation& prefix, bool prefix_on_first_side, MoveKind forced,
                                           const std::string& via, double width_margin_m, int extra_legs);

}  // namespace auvplan::system
