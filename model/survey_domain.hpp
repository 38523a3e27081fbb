#pragma once
// The AUV survey domain of the thesis (appendix B), defined once, in the DSL. The PDDL text, the planner's ground
// actions and the SMT encodings are all derived from this definition.
#include <vector>

#include "model/domain.hpp"

namespace auvplan::model {

struct SurveyDomainOptions {
  // Section 6-2: (has_survey ?wp) holds while a leg at ?wp is still to be surveyed; every transit must go to such a
  // waypoint, removing the deadlock ProB found (a transit to a waypoint whose legs are all surveyed).
  bool deadlock_free = false;
  // Section 6-1: communicate only while the location uncertainty is below (comm_radius ?via), the distance from the
  // communication area's centre to its border, so the vehicle cannot miss the area.
  bool comm_guard = false;
  // The repair of deadlock_free (issue 8, item 8): with has_survey alone, the transit that hands the last data over
  // is forbidden (its target's legs are all surveyed), so a goal (<= (total_data) 0) can be lost (table 6-2,
  // problem 4). Here a transit goes either to a waypoint with a leg left whose survey it leaves possible
  // (uncertainty below the sonar range and room for one more leg of data after the transit), or, once the width is
  // covered, anywhere it leaves no data on board: the end of the mission. Adds has_survey as deadlock_free does.
  bool deadlock_free_repaired = false;
  // The navigation model of issue 14, on in every problem the Problem Generator writes (both off: the thesis's
  // appendix B). uncertainty_horizon: the linear growth holds only up to a horizon flown since a fix; the generator
  // states it as (max_uncertainty), and every move keeps total_uncertainty at or below it. credit_leg_end: a leg is
  // credited with the uncertainty it ends with, its largest along the leg (u + uncertainty_survey), in its guard and
  // its width (eq. 4-1); the thesis credits the uncertainty it starts with, which the vehicle has only at its start.
  bool uncertainty_horizon = false;
  bool credit_leg_end = false;
  // The lane model of issue 15 (model/survey_lanes.hpp): coverage per lane between neighbouring legs with their
  // relative error, mid-leg GPS fixes (survey_fix_mid), a layout fixed by the Problem Generator. Replaces the
  // thesis's width sum (total_width, area_width, sonar_range) and credit_leg_end.
  bool lanes = false;
  // Issue 16: each leg has its own length and growth, (leg_length ?from ?to) and (uncertainty_survey ?from ?to)
  // (the generator writes both directions), in the survey's duration, growth and guard; the repaired transit's
  // "next survey possible" reads (uncertainty_survey_from ?to), the largest growth of a leg out of its target. Off:
  // one (leg_length) and one (uncertainty_survey) for every leg, as in appendix B.
  bool per_leg = false;

  // The options with the navigation model (and per-leg lengths) on, as the Problem Generator writes them.
  SurveyDomainOptions with_navigation_model() const {
    SurveyDomainOptions o = *this;
    o.uncertainty_horizon = o.credit_leg_end = o.per_leg = true;
    return o;
  }

  SurveyDomainOptions with_lanes() const {
    SurveyDomainOptions o = with_navigation_model();
    o.lanes = true;
    return o;
  }

  bool has_survey() const { return deadlock_free || deadlock_free_repaired; }
};

// The domain with its named invariants (to prove) and assumptions (what every well-formed survey problem satisfies:
// positive speeds and bit rates, non-negative times and growths, ...).
struct SurveyModel {
  Domain domain;
  std::vector<NamedCondition> invariants;
  std::vector<NamedCondition> assumptions;
};

SurveyModel survey_model(const SurveyDomainOptions& options = {});
Domain survey_domain(const SurveyDomainOptions& options = {});

}  // namespace auvplan::model
