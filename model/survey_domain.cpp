#include "model/survey_domain.hpp"

#include <optional>

#include "model/dsl.hpp"
#include "model/survey_lanes.hpp"

namespace auvplan::model {

using namespace dsl;

SurveyModel survey_model(const SurveyDomainOptions& options) {
  DomainBuilder d("auv_survey");
  const Type waypoint = d.type("waypoint");  // waypoints to move between
  const Type area = d.type("area");          // revisit or communication area

  // The location of the AUV, what it is supposed to do next, and which moves the Problem Generator permits.
  const Predicate auv_at = d.predicate("auv_at", {{"?wp", waypoint}});
  const Predicate can_survey = d.predicate("can_survey");
  const Predicate can_transit = d.predicate("can_transit");
  const Predicate is_survey = d.predicate("is_survey", {{"?from", waypoint}, {"?to", waypoint}});
  const Predicate is_transit = d.predicate("is_transit", {{"?from", waypoint}, {"?to", waypoint}});
  const Predicate is_gps = d.predicate("is_gps", {{"?from", waypoint}, {"?to", waypoint}});
  const Predicate is_revisit = d.predicate("is_revisit", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  const Predicate is_comm = d.predicate("is_comm", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  const Predicate has_survey = options.has_survey() ? d.predicate("has_survey", {{"?wp", waypoint}}) : Predicate{};

  // Planning variables.
  const Function total_time = d.function("total_time");                // operation time, the metric [s]
  const Function total_uncertainty = d.function("total_uncertainty");  // 3-sigma location uncertainty [m]
  const Function total_data = d.function("total_data");                // data still to communicate [byte]
  // Width covered so far [m]; the lane model counts coverage per lane instead (no width sum, no sonar range test).
  const Function total_width = options.lanes ? Function{} : d.function("total_width");
  // Survey functions.
  const Function sonar_range = options.lanes ? Function{} : d.function("sonar_range");  // both sides [m]
  const Function survey_speed = d.function("survey_speed");                             // [m/s]
  const Function area_width = options.lanes ? Function{} : d.function("area_width");    // width to cover [m]
  // [m]; per leg with options.per_leg (the leg's ends, as uncertainty_survey below).
  const std::vector<Param> leg =
      options.per_leg ? std::vector<Param>{{"?from", waypoint}, {"?to", waypoint}} : std::vector<Param>{};
  const Function leg_length = d.function("leg_length", leg);
  // Communication functions.
  const Function bit_rate = d.function("bit_rate", {{"?a", area}});  // [byte/s]
  const Function survey_data = d.function("survey_data");            // data per survey leg [byte]
  const Function data_threshold = d.function("data_threshold");      // maximum data held [byte]
  // Time [s] and uncertainty growth [m] of surveying and of each transit type.
  const Function time_transit = d.function("time_transit", {{"?from", waypoint}, {"?to", waypoint}});
  const Function time_gps = d.function("time_gps", {{"?from", waypoint}, {"?to", waypoint}});
  const Function time_revisit = d.function("time_revisit", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  const Function time_comm = d.function("time_comm", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  const Function uncertainty_survey = d.function("uncertainty_survey", leg);
  // Per leg, for the repaired transit's guard: the largest growth of a leg out of ?wp (each waypoint the generator
  // writes ends one leg: that leg's), so the guard needs no quantifier (an exists over the waypoints made the
  // grounding of 339 legs 30 times slower).
  const Function uncertainty_survey_from =
      options.per_leg ? d.function("uncertainty_survey_from", {{"?wp", waypoint}}) : Function{};
  const Function uncertainty_transit = d.function("uncertainty_transit", {{"?from", waypoint}, {"?to", waypoint}});
  const Function uncertainty_gps = d.function("uncertainty_gps", {{"?from", waypoint}, {"?to", waypoint}});
  const Function uncertainty_revisit =
      d.function("uncertainty_revisit", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  const Function uncertainty_comm =
      d.function("uncertainty_comm", {{"?from", waypoint}, {"?to", waypoint}, {"?via", area}});
  const Function comm_radius = options.comm_guard ? d.function("comm_radius", {{"?a", area}}) : Function{};
  // The largest uncertainty the linear growth above holds for (navigation_model.hpp): the horizon since a fix.
  const Function max_uncertainty = options.uncertainty_horizon ? d.function("max_uncertainty") : Function{};
  const auto within_horizon = [&](Cond pre, const Expr& uncertainty_after) {
    return options.uncertainty_horizon ? pre && uncertainty_after <= max_uncertainty() : pre;
  };

  // The lane model (survey_lanes.hpp) replaces the thesis's survey action and width sum.
  std::optional<LaneModel> lanes;
  if (options.lanes) {
    lanes.emplace(d, waypoint, area);
    lanes->add_survey_actions(d, {waypoint, auv_at, can_survey, can_transit, is_survey, has_survey, total_time,
                                  total_uncertainty, total_data, survey_data, data_threshold, survey_speed, leg_length,
                                  uncertainty_survey, max_uncertainty, options.has_survey(), options.per_leg});
  } else {
    // Travel a survey leg: widen the covered width by r - u (eq. 4-1), take (l + 2u) / v_s (eq. 4-2). With
    // credit_leg_end, u in the guard and the width is the uncertainty at the leg's end.
    ActionBuilder survey = d.action("survey");
    const Var from = survey.parameter("?from", waypoint);
    const Var to = survey.parameter("?to", waypoint);
    const Expr growth = options.per_leg ? uncertainty_survey(from, to) : uncertainty_survey();
    const Expr length = options.per_leg ? leg_length(from, to) : leg_length();
    const Expr credited = options.credit_leg_end ? total_uncertainty() + growth : total_uncertainty();
    survey.precondition(within_horizon(auv_at(from) && can_survey() && is_survey(from, to) &&
                                           sonar_range() > credited &&  // not beyond the sonar range
                                           total_data() + survey_data() < data_threshold(),
                                       total_uncertainty() + growth));
    survey.effect({!auv_at(from), auv_at(to), !is_survey(from, to), !is_survey(to, from), can_transit(), !can_survey(),
                   increase(total_time(), (length + 2 * total_uncertainty()) / survey_speed()),
                   increase(total_uncertainty(), growth), increase(total_data(), survey_data()),
                   increase(total_width(), sonar_range() - credited)});
    if (options.has_survey()) survey.effect({!has_survey(from), !has_survey(to)});
  }

  // The four transit types; each alternates with surveys through can_transit / can_survey. `uncertainty_after`
  // and `data_after` are the transit's values of total_uncertainty and total_data (data_after null: zero).
  const auto guarded = [&](Cond pre, const Var& target, const Expr& uncertainty_after, const Expr* data_after) {
    if (options.deadlock_free_repaired && options.lanes) {
      // The lane model's survey checks its own lanes; the transit keeps room for one more leg's data, or ends
      // the mission with no data on board.
      const Cond next_survey_possible =
          has_survey(target) &&
          (data_after ? *data_after + survey_data() < data_threshold() : survey_data() < data_threshold());
      return pre && (next_survey_possible || (data_after ? *data_after <= 0 : Cond(all_of({}))));
    }
    if (options.deadlock_free_repaired) {
      const Expr next_growth = options.per_leg ? uncertainty_survey_from(target) : uncertainty_survey();
      const Cond next_survey_possible =
          has_survey(target) &&
          (options.credit_leg_end ? uncertainty_after + next_growth : uncertainty_after) < sonar_range() &&
          (data_after ? *data_after + survey_data() < data_threshold() : survey_data() < data_threshold());
      const Cond mission_end =
          data_after ? total_width() >= area_width() && *data_after <= 0 : (total_width() >= area_width());
      return pre && (next_survey_possible || mission_end);
    }
    return options.deadlock_free ? pre && has_survey(target) : pre;
  };
  const auto move = [&](const Var& a, const Var& b) -> std::vector<Eff> {
    return {!auv_at(a), auv_at(b), !can_transit(), can_survey()};
  };
  const auto with = [](std::vector<Eff> effects, std::vector<Eff> more) {
    effects.insert(effects.end(), more.begin(), more.end());
    return effects;
  };

  ActionBuilder transit = d.action("transit");
  {
    const Var a = transit.parameter("?from", waypoint);
    const Var b = transit.parameter("?to", waypoint);
    const Expr data = total_data();
    const Expr after = total_uncertainty() + uncertainty_transit(a, b);
    transit.precondition(
        within_horizon(guarded(auv_at(a) && can_transit() && is_transit(a, b), b, after, &data), after));
    transit.effect(with(move(a, b), {increase(total_time(), time_transit(a, b)),
                                     increase(total_uncertainty(), uncertainty_transit(a, b))}));
    if (lanes) transit.effect(lanes->grow(uncertainty_transit(a, b)));
  }
  ActionBuilder transit_gps = d.action("transit_gps");  // surface for a GPS fix: the uncertainty is reset
  {
    const Var a = transit_gps.parameter("?from", waypoint);
    const Var b = transit_gps.parameter("?to", waypoint);
    transit_gps.precondition(within_horizon(
        guarded(auv_at(a) && can_transit() && is_gps(a, b), b, uncertainty_gps(a, b), nullptr), uncertainty_gps(a, b)));
    transit_gps.effect(with(move(a, b), {increase(total_time(), time_gps(a, b)),
                                         assign(total_uncertainty(), uncertainty_gps(a, b)), assign(total_data(), 0)}));
    if (lanes) transit_gps.effect(lanes->reset(uncertainty_gps(a, b), lanes->slope_gps()(a, b)));
  }
  ActionBuilder transit_revisit = d.action("transit_revisit");  // revisit known contacts (SLAM)
  {
    const Var a = transit_revisit.parameter("?from", waypoint);
    const Var b = transit_revisit.parameter("?to", waypoint);
    const Var via = transit_revisit.parameter("?via", area);
    const Expr data = total_data();
    transit_revisit.precondition(within_horizon(
        guarded(auv_at(a) && can_transit() && is_revisit(a, b, via), b, uncertainty_revisit(a, b, via), &data),
        uncertainty_revisit(a, b, via)));
    transit_revisit.effect(with(move(a, b), {increase(total_time(), time_revisit(a, b, via)),
                                             assign(total_uncertainty(), uncertainty_revisit(a, b, via))}));
    if (lanes) transit_revisit.effect(lanes->reset(uncertainty_revisit(a, b, via), lanes->slope_revisit()(a, b, via)));
  }
  ActionBuilder transit_comm = d.action("transit_comm");  // hand over data: t += t_comm + d / r_b (eq. 4-3)
  {
    const Var a = transit_comm.parameter("?from", waypoint);
    const Var b = transit_comm.parameter("?to", waypoint);
    const Var via = transit_comm.parameter("?via", area);
    Cond pre = auv_at(a) && can_transit() && is_comm(a, b, via);
    if (options.comm_guard) pre = pre && total_uncertainty() < comm_radius(via);
    const Expr after = total_uncertainty() + uncertainty_comm(a, b, via);
    transit_comm.precondition(within_horizon(guarded(pre, b, after, nullptr), after));
    transit_comm.effect(
        with(move(a, b), {increase(total_time(), time_comm(a, b, via) + total_data() / bit_rate(via)),
                          increase(total_uncertainty(), uncertainty_comm(a, b, via)), assign(total_data(), 0)}));
    if (lanes) transit_comm.effect(lanes->grow(uncertainty_comm(a, b, via)));
  }

  SurveyModel model;
  model.domain = d.build();

  // Invariants (section 6-2, figure 6-8 and appendix C), each with a name the proofs report.
  const Var w = DomainBuilder::variable("?w", waypoint);
  const Var w1 = DomainBuilder::variable("?w1", waypoint);
  const Var w2 = DomainBuilder::variable("?w2", waypoint);
  const Var v = DomainBuilder::variable("?v", area);
  model.invariants = {
      {"auv_at_some_waypoint", exists({w}, auv_at(w)).c},
      {"auv_at_one_waypoint", forall({w1, w2}, implies(auv_at(w1) && auv_at(w2), same(w1, w2))).c},
      {"survey_xor_transit", xor_of(can_survey(), can_transit()).c},
      {"total_time_nonnegative", (total_time() >= 0).c},
      {"total_uncertainty_nonnegative", (total_uncertainty() >= 0).c},
      {"total_data_nonnegative", (total_data() >= 0).c},
      {"total_data_below_threshold", (total_data() < data_threshold()).c},
  };
  if (lanes) {
    for (NamedCondition& i : lanes->invariants()) model.invariants.push_back(std::move(i));
  } else {
    model.invariants.push_back({"total_width_nonnegative", (total_width() >= 0).c});
  }
  if (options.uncertainty_horizon) {
    model.invariants.push_back({"total_uncertainty_within_horizon", (total_uncertainty() <= max_uncertainty()).c});
  }

  // Assumptions every generated survey problem satisfies; proofs over all problems may use them.
  model.assumptions = {
      {"survey_speed_positive", (survey_speed() > 0).c},
      {"leg_length_nonnegative", (options.per_leg ? forall({w1, w2}, leg_length(w1, w2) >= 0) : leg_length() >= 0).c},
      {"survey_data_nonnegative", (survey_data() >= 0).c},
      {"data_threshold_positive", (data_threshold() > 0).c},
      {"uncertainty_survey_nonnegative",
       (options.per_leg ? forall({w1, w2}, uncertainty_survey(w1, w2) >= 0) : uncertainty_survey() >= 0).c},
      {"bit_rate_positive", forall({v}, bit_rate(v) > 0).c},
      {"time_transit_nonnegative", forall({w1, w2}, time_transit(w1, w2) >= 0).c},
      {"time_gps_nonnegative", forall({w1, w2}, time_gps(w1, w2) >= 0).c},
      {"time_revisit_nonnegative", forall({w1, w2, v}, time_revisit(w1, w2, v) >= 0).c},
      {"time_comm_nonnegative", forall({w1, w2, v}, time_comm(w1, w2, v) >= 0).c},
      {"uncertainty_transit_nonnegative", forall({w1, w2}, uncertainty_transit(w1, w2) >= 0).c},
      {"uncertainty_gps_nonnegative", forall({w1, w2}, uncertainty_gps(w1, w2) >= 0).c},
      {"uncertainty_revisit_nonnegative", forall({w1, w2, v}, uncertainty_revisit(w1, w2, v) >= 0).c},
      {"uncertainty_comm_nonnegative", forall({w1, w2, v}, uncertainty_comm(w1, w2, v) >= 0).c},
  };
  if (!lanes) model.assumptions.insert(model.assumptions.begin() + 1, {"sonar_range_positive", (sonar_range() > 0).c});
  if (lanes) {
    for (NamedCondition& a : lanes->assumptions(waypoint)) model.assumptions.push_back(std::move(a));
  }
  return model;
}

Domain survey_domain(const SurveyDomainOptions& options) {
  return survey_model(options).domain;
}

}  // namespace auvplan::model
