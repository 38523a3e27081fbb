#pragma once
// A two-leg lane problem of the lane model (model/survey_lanes.hpp), worked by hand in the tests of the validator
// (tests/verify/survey_lanes_validation_test.cpp) and of the planner (tests/system/lane_planning_test.cpp).
//
// Two 600 m legs at 1 m/s growing 20 m each, s1 -> e1, turn e1 -> s2 (20 s, 2 m), s2 -> e2; start 2 m, 1 m on the way
// in (10 s). Overlaps with the leg before: leg 1 with the near edge 5 / 15 / 25 m (start / middle / end), leg 2 with
// leg 1 5 / 25 / 45 m. Leg 2 offers a mid-leg fix (100 s loop, reset to 3 m), the turn a GPS fix (200 s, 3 m); both
// with the plain sum across the fix (slope 1). The far edge has 30 / 40 / far_end m.
#include "model/survey_problem.hpp"

namespace auvplan::model::test {

inline SurveyProblemData two_leg_lane(int far_end) {
  const auto n = [](int v) { return Number::from_integer(v); };
  SurveyProblemData d;
  d.waypoints = {"start", "s1", "e1", "s2", "e2"};
  d.survey_speed = n(1);
  d.leg_length = n(600);
  d.uncertainty_survey = n(20);
  d.initial_uncertainty = n(2);
  d.max_uncertainty = n(200);
  d.legs = {{.a = "s1", .b = "e1", .lane = {n(5), n(15), n(25), false, n(0), n(0)}},
            {.a = "s2", .b = "e2", .lane = {n(5), n(25), n(45), true, n(100), n(3)}}};
  d.lane_far_edge = {n(30), n(40), n(far_end)};
  d.transits = {{"start", "s1", n(10), n(1)}, {"e1", "s2", n(20), n(2)}};
  d.gps_transits = {{"e1", "s2", n(200), n(3)}};
  d.require_data_handover = false;
  return d;
}

}  // namespace auvplan::model::test
