#pragma once
// The lane model of the survey domain (issue 15): coverage counted per lane between neighbouring legs, with the
// error of each leg relative to its neighbour instead of one absolute 3-sigma summed over the mission, and a GPS
// fix in the middle of a leg.
//
// Why: a heading-bias error is continuous along the track, so two legs joined by a turn are displaced together at
// that end; what a lane between them must absorb is the error grown on the track between its two sides, not each
// leg's absolute error. The absolute error matters where there is no neighbour (the area's two outer edges) and
// across a fix (the estimate jumps, so the errors before and after are independent).
//
// The layout is fixed by the Problem Generator: n legs flown boustrophedon, leg k+1 entered at the end where leg k
// left (the only transits offered), every leg at its own across-track place with the overlap it shares with the
// leg before it at three sections: its start, its middle and its end ((lane_overlap_* ?from ?to), the first leg's
// with the near edge of the area). The legs may be tilted; the overlap is linear between the sections, and so is
// every error bound below between fixes, which happen only at the sections, so checking the sections suffices.
//
// A leg has two halves; boustrophedon, a leg's first half lies beside the previous leg's second half, and its
// second half beside the previous leg's first half. What the domain keeps, for the leg surveyed last (initially
// a virtual leg on the near edge, known exactly):
//   lane_start_u, lane_mid_u, lane_mid_restart_u, lane_end_u: its absolute 3-sigma at its start, at its middle
//     where the first half ends and where the second half starts (after a mid-leg fix: the fix's), at its end [m];
//   lane_drift_start/mid/mid_restart/end: a bound on the displacement of the vehicle now relative to that leg at
//     the same four places: every continuous move of growth d adds d (the error grown between the two); a fix or
//     revisit resetting the absolute 3-sigma to u sets it to k lane_*_u + u: the errors before and after a jump
//     are independent, so the 3-sigma of their difference is the root of the sum of squares, sqrt(a^2 + u^2), and
//     k = (sqrt(c^2 + u^2) - u) / c, c the horizon's cap (every absolute 3-sigma is at most c), is the chord of that
//     convex function over [0, c]: sqrt(a^2 + u^2) <= k a + u there, and for every larger u after later growth
//     (k falls as u grows). The Problem Generator states k per move ((lane_slope_gps ?from ?to),
//     (lane_slope_revisit ?from ?to ?via), (lane_slope_fix_mid ?from ?to)), rounded up; k = 1 is the plain sum.
// A leg from ?from to ?to (growth g, start uncertainty u) needs
//   at its start (beside the previous end)        lane_drift_end              <= lane_overlap_start
//   first half at the middle (previous restart)   lane_drift_mid_restart + g/2 <= lane_overlap_mid
//   second half at the middle (previous first half's end)
//                                 no fix: lane_drift_mid + g/2;  fix to u_f: k lane_mid_u + u_f  <= lane_overlap_mid
//   at its end (beside the previous start)
//                                 no fix: lane_drift_start + g;  fix: k lane_start_u + u_f + g/2 <= lane_overlap_end
// The goal asks every leg surveyed and the last leg's absolute 3-sigma within the far edge's overlap at each of
// its sections (lane_edge_*). A leg's run-in and run-out (eq. 4-2) are its absolute 3-sigma at its two ends; a
// mid-leg fix adds (time_fix_mid ?from ?to), the loop to the surface and back, and the stretch imaged twice: back
// over the split by the along-track 3-sigma before the fix (u + g/2) and after it (u_f).
//
// Along a track, errors add as the growth model bounds them (linear in the track flown).
#include <vector>

#include "model/domain.hpp"
#include "model/dsl.hpp"

namespace auvplan::model {

// The symbols of the survey domain the lane actions use (declared by survey_model).
struct LaneContext {
  dsl::Type waypoint;
  dsl::Predicate auv_at, can_survey, can_transit, is_survey, has_survey;
  dsl::Function total_time, total_uncertainty, total_data, survey_data, data_threshold;
  dsl::Function survey_speed, leg_length, uncertainty_survey;
  dsl::Function max_uncertainty;  // empty name: no horizon
  bool has_survey_predicate = false;
  bool per_leg = false;  // leg_length and uncertainty_survey are functions of the leg (?from ?to)
};

class LaneModel {
 public:
  LaneModel(dsl::DomainBuilder& d, const dsl::Type& waypoint, const dsl::Type& area);

  // The effects a continuous move of this growth adds (transit, communication).
  std::vector<dsl::Eff> grow(const dsl::Expr& growth) const;
  // The effects of a fix or revisit that resets the absolute 3-sigma to `uncertainty_after`, with the slope of the
  // root-sum-square bound (lane_slope_* below) of the move.
  std::vector<dsl::Eff> reset(const dsl::Expr& uncertainty_after, const dsl::Expr& slope) const;
  dsl::Function slope_gps() const { return slope_gps_; }
  dsl::Function slope_revisit() const { return slope_revisit_; }
  // The two survey actions: survey (a whole leg) and survey_fix_mid (a leg with a GPS fix in its middle).
  void add_survey_actions(dsl::DomainBuilder& d, const LaneContext& c) const;
  // Non-negativity of the new fluents (invariants) and of the new problem functions (assumptions).
  std::vector<NamedCondition> invariants() const;
  std::vector<NamedCondition> assumptions(const dsl::Type& waypoint) const;

 private:
  dsl::Function start_u_, mid_u_, mid_restart_u_, end_u_;
  dsl::Function drift_start_, drift_mid_, drift_mid_restart_, drift_end_;
  dsl::Function overlap_start_, overlap_mid_, overlap_end_;
  dsl::Function edge_start_, edge_mid_, edge_end_;
  dsl::Predicate surveyed_, is_fix_mid_;
  dsl::Function time_fix_mid_, uncertainty_fix_mid_;
  dsl::Function slope_gps_, slope_revisit_, slope_fix_mid_;
};

}  // namespace auvplan::model
