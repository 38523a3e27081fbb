#include "model/survey_lanes.hpp"

namespace auvplan::model {

using namespace dsl;

LaneModel::LaneModel(DomainBuilder& d, const Type& waypoint, const Type& area) {
  // The leg surveyed last: its absolute 3-sigma at its start, at its middle on the way in (before a mid-leg fix)
  // and on the way out (after it; without a fix the same), and at its end [m].
  start_u_ = d.function("lane_start_u");
  mid_u_ = d.function("lane_mid_u");
  mid_restart_u_ = d.function("lane_mid_restart_u");
  end_u_ = d.function("lane_end_u");
  // The vehicle's displacement now relative to that leg at the same four places [m].
  drift_start_ = d.function("lane_drift_start");
  drift_mid_ = d.function("lane_drift_mid");
  drift_mid_restart_ = d.function("lane_drift_mid_restart");
  drift_end_ = d.function("lane_drift_end");
  const std::vector<Param> leg{{"?from", waypoint}, {"?to", waypoint}};
  overlap_start_ = d.function("lane_overlap_start", leg);  // overlap with the leg before, at this leg's start [m]
  overlap_mid_ = d.function("lane_overlap_mid", leg);
  overlap_end_ = d.function("lane_overlap_end", leg);
  edge_start_ = d.function("lane_edge_start");  // the last leg's outer swath beyond the far edge, at its start [m]
  edge_mid_ = d.function("lane_edge_mid");
  edge_end_ = d.function("lane_edge_end");
  surveyed_ = d.predicate("surveyed", leg);                       // the goal: every leg surveyed
  is_fix_mid_ = d.predicate("is_fix_mid", leg);                   // the leg allows a GPS fix in its middle
  time_fix_mid_ = d.function("time_fix_mid", leg);                // the loop to the surface and back to the line [s]
  uncertainty_fix_mid_ = d.function("uncertainty_fix_mid", leg);  // 3-sigma after the fix [m]
  // The root-sum-square bound's slope across each kind of reset (survey_lanes.hpp), in [0, 1].
  slope_gps_ = d.function("lane_slope_gps", leg);
  slope_revisit_ = d.function("lane_slope_revisit", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  slope_fix_mid_ = d.function("lane_slope_fix_mid", leg);
}

std::vector<Eff> LaneModel::grow(const Expr& growth) const {
  return {increase(drift_start_(), growth), increase(drift_mid_(), growth), increase(drift_mid_restart_(), growth),
          increase(drift_end_(), growth)};
}

std::vector<Eff> LaneModel::reset(const Expr& uncertainty_after, const Expr& slope) const {
  return {assign(drift_start_(), slope * start_u_() + uncertainty_after),
          assign(drift_mid_(), slope * mid_u_() + uncertainty_after),
          assign(drift_mid_restart_(), slope * mid_restart_u_() + uncertainty_after),
          assign(drift_end_(), slope * end_u_() + uncertainty_after)};
}

void LaneModel::add_survey_actions(DomainBuilder& d, const LaneContext& c) const {
  const auto within_horizon = [&](Cond pre, const Expr& uncertainty) -> Cond {
    return c.max_uncertainty.name.empty() ? pre : pre && uncertainty <= c.max_uncertainty();
  };
  const auto growth = [&](const Var& from, const Var& to) -> Expr {
    return c.per_leg ? c.uncertainty_survey(from, to) : c.uncertainty_survey();
  };
  const auto length = [&](const Var& from, const Var& to) -> Expr {
    return c.per_leg ? c.leg_length(from, to) : c.leg_length();
  };
  // What both actions need: the leg, room for its data, and the lane closed at this leg's start (against the
  // previous leg's end, which a boustrophedon turn joins to it) and on the first half's way to the middle (against
  // the previous leg's second half, which covers the same stretch).
  const auto leg_ready = [&](const Var& from, const Var& to) -> Cond {
    const Expr half = growth(from, to) / 2;
    return c.auv_at(from) && c.can_survey() && c.is_survey(from, to) &&
           c.total_data() + c.survey_data() < c.data_threshold() && drift_end_() <= overlap_start_(from, to) &&
           drift_mid_restart_() + half <= overlap_mid_(from, to);
  };
  const auto leg_done = [&](ActionBuilder& a, const Var& from, const Var& to) {
    a.effect({!c.auv_at(from), c.auv_at(to), !c.is_survey(from, to), surveyed_(from, to), !c.can_survey(),
              c.can_transit(), increase(c.total_data(), c.survey_data())});
    if (c.has_survey_predicate) a.effect({!c.has_survey(from), !c.has_survey(to)});
  };
  const Expr u = c.total_uncertainty();

  // The second half, from the middle on, lies beside the previous leg's first half: without a fix the error is
  // continuous, and the bounds are the drifts.
  ActionBuilder survey = d.action("survey");
  {
    const Var from = survey.parameter("?from", c.waypoint);
    const Var to = survey.parameter("?to", c.waypoint);
    const Expr g = growth(from, to);
    const Expr half = g / 2;
    survey.precondition(within_horizon(leg_ready(from, to) && drift_mid_() + half <= overlap_mid_(from, to) &&
                                           drift_start_() + g <= overlap_end_(from, to),
                                       u + g));
    leg_done(survey, from, to);
    survey.effect({increase(c.total_time(), (length(from, to) + 2 * u + g) / c.survey_speed()), assign(start_u_(), u),
                   assign(mid_u_(), u + half), assign(mid_restart_u_(), u + half), assign(end_u_(), u + g),
                   assign(drift_start_(), g), assign(drift_mid_(), half), assign(drift_mid_restart_(), half),
                   assign(drift_end_(), 0), increase(c.total_uncertainty(), g)});
  }

  // The first half up to the middle, the loop to the surface for a fix (the uncertainty reset to u_f), the second
  // half from the restart point: its errors are independent of everything before the fix, so beside the previous
  // leg's first half the bounds are the root-sum-square bounds of absolute errors.
  ActionBuilder fix_mid = d.action("survey_fix_mid");
  {
    const Var from = fix_mid.parameter("?from", c.waypoint);
    const Var to = fix_mid.parameter("?to", c.waypoint);
    const Expr g = growth(from, to);
    const Expr half = g / 2;
    const Expr uf = uncertainty_fix_mid_(from, to);
    const Expr k = slope_fix_mid_(from, to);  // the root-sum-square bound across the fix
    const Cond pre = leg_ready(from, to) && is_fix_mid_(from, to) &&
                     k * mid_u_() + uf <= overlap_mid_(from, to) &&         // second half, at the middle
                     k * start_u_() + uf + half <= overlap_end_(from, to);  // second half, at the end
    fix_mid.precondition(within_horizon(within_horizon(pre, u + half), uf + half));
    leg_done(fix_mid, from, to);
    // Imaged: run-in u, the first half, back over the split by its along-track error on both sides (u + g/2
    // before, u_f after), the second half, run-out u_f + g/2; and the loop.
    fix_mid.effect(
        {increase(c.total_time(), (length(from, to) + 2 * u + 2 * uf + g) / c.survey_speed() + time_fix_mid_(from, to)),
         assign(start_u_(), u), assign(mid_u_(), u + half), assign(mid_restart_u_(), uf), assign(end_u_(), uf + half),
         assign(drift_start_(), k * u + uf + half), assign(drift_mid_(), k * (u + half) + uf + half),
         assign(drift_mid_restart_(), half), assign(drift_end_(), 0), assign(c.total_uncertainty(), uf + half)});
  }
}

std::vector<NamedCondition> LaneModel::invariants() const {
  std::vector<NamedCondition> out;
  for (const Function& f :
       {start_u_, mid_u_, mid_restart_u_, end_u_, drift_start_, drift_mid_, drift_mid_restart_, drift_end_}) {
    out.push_back({f.name + "_nonnegative", (f() >= 0).c});
  }
  return out;
}

std::vector<NamedCondition> LaneModel::assumptions(const Type& waypoint) const {
  const Var w1 = DomainBuilder::variable("?w1", waypoint);
  const Var w2 = DomainBuilder::variable("?w2", waypoint);
  const Var v = DomainBuilder::variable("?v", Type{"area"});
  return {
      {"time_fix_mid_nonnegative", forall({w1, w2}, time_fix_mid_(w1, w2) >= 0).c},
      {"uncertainty_fix_mid_nonnegative", forall({w1, w2}, uncertainty_fix_mid_(w1, w2) >= 0).c},
      {"lane_slope_gps_nonnegative", forall({w1, w2}, slope_gps_(w1, w2) >= 0).c},
      {"lane_slope_revisit_nonnegative", forall({w1, w2, v}, slope_revisit_(w1, w2, v) >= 0).c},
      {"lane_slope_fix_mid_nonnegative", forall({w1, w2}, slope_fix_mid_(w1, w2) >= 0).c},
  };
}

}  // namespace auvplan::model
