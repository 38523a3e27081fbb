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
