#pragma once
// Reproducible survey problems in the thesis's shape (table 4-1, appendix B-2) for the planner benchmark: N parallel
// legs of length L spaced evenly over the area, waypoints on the leg ends, a start point south-west of the area,
// transit times from straight-line distances, uncertainty growth proportional to distance. Deterministic: no
// randomness, every number follows from the leg count and the feature set.
#include <string>

#include "model/survey_problem.hpp"

namespace auvplan::bench {

struct SurveyShape {
  int legs = 5;
  bool gps = false;      // GPS transits between all connected waypoint pairs
  bool revisit = false;  // two revisit areas
  bool comm = false;     // one communication area; survey data 31.08 per leg, threshold 100 (at most 3 legs)
  std::string name() const;
};

// 5 legs: 300 x 350 m (area_width 310.79, leg_length 356.27, uncertainty_survey 6.31); 8 legs: 600 x 350 m;
// 16 and more: legs of 814.33 m (the 1200 x 800 m area). Transits connect the leg ends of legs at most 3 apart
// and the start to every leg end.
model::SurveyProblemData survey_bench_problem(const SurveyShape& shape);

}  // namespace auvplan::bench
