#include "model/survey_lanes.hpp"

namespace auvplan::model {

using namespace dsl;

LaneModel::LaneModel(DomainBuilder& d, const Type& waypoint) {
  start_u_ = d.function("lane_start_u");          // absolute 3-sigma of the leg surveyed last, at its start [m]
  mid_u_ = d.function("lane_mid_u");              // ... at its middle (before a mid-leg fix: the larger) [m]
  end_u_ = d.function("lane_end_u");              // ... at its end [m]
  drift_start_ = d.function("lane_drift_start");  // displacement now relative to that leg's start [m]
  drift_mid_ = d.function("lane_drift_mid");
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
}

std::vector<Eff> LaneModel::grow(const Expr& growth) const {
  return {increase(drift_start_(), growth), increase(drift_mid_(), growth), increase(drift_end_(), growth)};
}

std::vector<Eff> LaneModel::reset(const Expr& uncertainty_after) const {
  return {assign(drift_start_(), start_u_() + uncertainty_after), assign(drift_mid_(), mid_u_() + uncertainty_after),
          assign(drift_end_(), end_u_() + uncertainty_after)};
}

void LaneModel::add_survey_actions(DomainBuilder& d, const LaneContext& c) const {
  const auto within_horizon = [&](Cond pre, const Expr& uncertainty) -> Cond {
    return c.max_uncertainty.name.empty() ? pre : pre && uncertainty <= c.max_uncertainty();
  };
  // What both actions need: the leg, room for its data, and the lane closed at this leg's start.
  const auto leg_ready = [&](const Var& from, const Var& to) -> Cond {
    return c.auv_at(from) && c.can_survey() && c.is_survey(from, to) &&
           c.total_data() + c.survey_data() < c.data_threshold() && drift_end_() <= overlap_start_(from, to);
  };
  const auto leg_done = [&](ActionBuilder& a, const Var& from, const Var& to) {
    a.effect({!c.auv_at(from), c.auv_at(to), !c.is_survey(from, to), surveyed_(from, to), !c.can_survey(),
              c.can_transit(), increase(c.total_data(), c.survey_data())});
    if (c.has_survey_predicate) a.effect({!c.has_survey(from), !c.has_survey(to)});
  };
  const Expr u = c.total_uncertainty();

  ActionBuilder survey = d.action("survey");
  {
    const Var from = survey.parameter("?from", c.waypoint);
    const Var to = survey.parameter("?to", c.waypoint);
    const Expr g = c.uncertainty_survey();
    survey.precondition(within_horizon(leg_ready(from, to) && drift_mid_() + g / 2 <= overlap_mid_(from, to) &&
                                           drift_start_() + g <= overlap_end_(from, to),
                                       u + g));
    leg_done(survey, from, to);
    survey.effect({increase(c.total_time(), (c.leg_length() + 2 * u + g) / c.survey_speed()), assign(start_u_(), u),
                   assign(mid_u_(), u + g / 2), assign(end_u_(), u + g), assign(drift_start_(), g),
                   assign(drift_mid_(), g / 2), assign(drift_end_(), 0), increase(c.total_uncertainty(), g)});
  }

  // The first half up to the middle, the loop to the surface for a fix (the uncertainty reset to u_f), the second
  // half from the restart point. lane_mid_u keeps the first half's error (the larger, u_f <= u + g/2): the next leg
  // must close its lane against both halves, and against the first its bound is the sum of the two errors.
  ActionBuilder fix_mid = d.action("survey_fix_mid");
  {
    const Var from = fix_mid.parameter("?from", c.waypoint);
    const Var to = fix_mid.parameter("?to", c.waypoint);
    const Expr half = c.uncertainty_survey() / 2;
    const Expr uf = uncertainty_fix_mid_(from, to);
    const Cond pre = leg_ready(from, to) && is_fix_mid_(from, to) && uf <= u + half &&  // the fix lowers u
                     drift_mid_() + half <= overlap_mid_(from, to) &&                   // first half, middle
                     mid_u_() + uf <= overlap_mid_(from, to) &&                         // second half, middle
                     start_u_() + uf + half <= overlap_end_(from, to);                  // second half, end
    fix_mid.precondition(within_horizon(within_horizon(pre, u + half), uf + half));
    leg_done(fix_mid, from, to);
    // Imaged: run-in u, the first half, back over the split by its along-track error on both sides (u + g/2
    // before, u_f after), the second half, run-out u_f + g/2; and the loop.
    fix_mid.effect({increase(c.total_time(),
                             (c.leg_length() + 2 * u + 2 * uf + 2 * half) / c.survey_speed() + time_fix_mid_(from, to)),
                    assign(start_u_(), u), assign(mid_u_(), u + half), assign(end_u_(), uf + half),
                    assign(drift_start_(), u + uf + half), assign(drift_mid_(), u + uf + 2 * half),
                    assign(drift_end_(), 0), assign(c.total_uncertainty(), uf + half)});
  }
}

Cond LaneModel::far_edge_covered() const {
  return start_u_() <= edge_start_() && mid_u_() <= edge_mid_() && end_u_() <= edge_end_();
}

std::vector<NamedCondition> LaneModel::invariants() const {
  return {
      {"lane_start_u_nonnegative", (start_u_() >= 0).c},     {"lane_mid_u_nonnegative", (mid_u_() >= 0).c},
      {"lane_end_u_nonnegative", (end_u_() >= 0).c},         {"lane_drift_start_nonnegative", (drift_start_() >= 0).c},
      {"lane_drift_mid_nonnegative", (drift_mid_() >= 0).c}, {"lane_drift_end_nonnegative", (drift_end_() >= 0).c},
  };
}

std::vector<NamedCondition> LaneModel::assumptions(const Type& waypoint) const {
  const Var w1 = DomainBuilder::variable("?w1", waypoint);
  const Var w2 = DomainBuilder::variable("?w2", waypoint);
  return {
      {"time_fix_mid_nonnegative", forall({w1, w2}, time_fix_mid_(w1, w2) >= 0).c},
      {"uncertainty_fix_mid_nonnegative", forall({w1, w2}, uncertainty_fix_mid_(w1, w2) >= 0).c},
  };
}

}  // namespace auvplan::model
