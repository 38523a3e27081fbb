#include "model/survey_problem.hpp"

#include <map>
#include <set>
#include <utility>

#include "model/dsl.hpp"

namespace auvplan::model {

using namespace dsl;

namespace {

Cond atom(std::string predicate, std::vector<std::string> args) {
  Atom a{std::move(predicate), {}};
  for (std::string& s : args) a.arguments.push_back(Term{std::move(s)});
  return Cond(Condition::of(std::move(a)));
}

Expr fluent(std::string function, std::vector<std::string> args = {}) {
  FluentTerm f{std::move(function), {}};
  for (std::string& s : args) f.arguments.push_back(Term{std::move(s)});
  return Expr(Expression::of(std::move(f)));
}

// The previous leg is a virtual one on the near edge, known exactly: its errors are zero, and the vehicle's
// displacement relative to it is the vehicle's absolute error.
void write_lanes(ProblemBuilder& p, const SurveyProblemData& data) {
  for (const char* section : {"start", "mid", "mid_restart", "end"}) {
    p.init(fluent(std::string("lane_") + section + "_u"), Number::from_integer(0));
    p.init(fluent(std::string("lane_drift_") + section), data.initial_uncertainty);
  }
  p.init(fluent("lane_edge_start"), data.lane_far_edge.start);
  p.init(fluent("lane_edge_mid"), data.lane_far_edge.mid);
  p.init(fluent("lane_edge_end"), data.lane_far_edge.end);
  for (const auto& m : data.gps_transits) p.init(fluent("lane_slope_gps", {m.from, m.to}), m.lane_slope);
  for (const auto& m : data.revisits) p.init(fluent("lane_slope_revisit", {m.from, m.to, m.via}), m.lane_slope);
  for (const auto& leg : data.legs) {
    p.init(fluent("lane_overlap_start", {leg.a, leg.b}), leg.lane.overlap_start);
    p.init(fluent("lane_overlap_mid", {leg.a, leg.b}), leg.lane.overlap_mid);
    p.init(fluent("lane_overlap_end", {leg.a, leg.b}), leg.lane.overlap_end);
    if (!leg.lane.fix_mid) continue;
    p.init(fluent("time_fix_mid", {leg.a, leg.b}), leg.lane.fix_mid_time_s);
    p.init(fluent("uncertainty_fix_mid", {leg.a, leg.b}), leg.lane.fix_mid_uncertainty_m);
    p.init(fluent("lane_slope_fix_mid", {leg.a, leg.b}), leg.lane.fix_mid_slope);
  }
}

// Every leg surveyed, and the last leg's outer swath over the far edge.
Cond lane_goal(const SurveyProblemData& data) {
  std::vector<Cond> parts;
  for (const auto& leg : data.legs) parts.push_back(atom("surveyed", {leg.a, leg.b}));
  parts.push_back(fluent("lane_start_u") <= fluent("lane_edge_start"));
  parts.push_back(fluent("lane_mid_u") <= fluent("lane_edge_mid"));
  parts.push_back(fluent("lane_mid_restart_u") <= fluent("lane_edge_mid"));
  parts.push_back(fluent("lane_end_u") <= fluent("lane_edge_end"));
  return all_of(std::move(parts));
}

}  // namespace

Problem survey_problem(const SurveyProblemData& data, const SurveyDomainOptions& options) {
  const Domain domain = survey_domain(options);
  ProblemBuilder p(domain, data.name);
  const Type waypoint{"waypoint"};
  const Type area{"area"};
  for (const std::string& w : data.waypoints) p.object(w, waypoint);
  for (const std::string& a : data.areas) p.object(a, area);

  p.init(atom("auv_at", {data.start}));
  p.init(atom("can_transit", {}));
  std::set<std::string> leg_ends;
  for (const auto& leg : data.legs) {
    p.init(atom("is_survey", {leg.a, leg.b}));
    if (!options.lanes) p.init(atom("is_survey", {leg.b, leg.a}));
    if (options.lanes && leg.lane.fix_mid) p.init(atom("is_fix_mid", {leg.a, leg.b}));
    leg_ends.insert(leg.a);
    leg_ends.insert(leg.b);
  }
  if (options.has_survey()) {
    for (const std::string& w : data.waypoints) {
      if (leg_ends.count(w) != 0) p.init(atom("has_survey", {w}));
    }
  }
  for (const auto& m : data.transits) p.init(atom("is_transit", {m.from, m.to}));
  for (const auto& m : data.gps_transits) p.init(atom("is_gps", {m.from, m.to}));
  for (const auto& m : data.revisits) p.init(atom("is_revisit", {m.from, m.to, m.via}));
  for (const auto& m : data.comms) p.init(atom("is_comm", {m.from, m.to, m.via}));

  p.init(fluent("total_time"), Number::from_integer(0));
  p.init(fluent("total_uncertainty"), data.initial_uncertainty);
  p.init(fluent("total_data"), Number::from_integer(0));
  if (options.lanes) {
    write_lanes(p, data);
  } else {
    p.init(fluent("total_width"), Number::from_integer(0));
    p.init(fluent("sonar_range"), data.sonar_range);
    p.init(fluent("area_width"), data.area_width);
  }
  p.init(fluent("survey_speed"), data.survey_speed);
  if (!options.per_leg) p.init(fluent("leg_length"), data.leg_length);
  p.init(fluent("survey_data"), data.survey_data);
  p.init(fluent("data_threshold"), data.data_threshold);
  if (options.uncertainty_horizon) p.init(fluent("max_uncertainty"), data.max_uncertainty);
  if (options.per_leg) {
    std::map<std::string, Number> growth_from;  // the largest growth of a leg out of each leg end
    for (const auto& leg : data.legs) {
      const Number& length = leg.length_m ? *leg.length_m : data.leg_length;
      const Number& growth = leg.uncertainty_m ? *leg.uncertainty_m : data.uncertainty_survey;
      for (const auto& [from, to] : {std::pair{leg.a, leg.b}, std::pair{leg.b, leg.a}}) {
        p.init(fluent("leg_length", {from, to}), length);
        p.init(fluent("uncertainty_survey", {from, to}), growth);
        const auto [it, added] = growth_from.emplace(from, growth);
        if (!added && it->second.value() < growth.value()) it->second = growth;
      }
    }
    for (const auto& [wp, growth] : growth_from) p.init(fluent("uncertainty_survey_from", {wp}), growth);
  } else {
    p.init(fluent("uncertainty_survey"), data.uncertainty_survey);
  }
  for (const auto& b : data.bit_rates) p.init(fluent("bit_rate", {b.area}), b.value);
  if (options.comm_guard) {
    for (const auto& r : data.comm_radii) p.init(fluent("comm_radius", {r.area}), r.value);
  }
  for (const auto& m : data.transits) {
    p.init(fluent("time_transit", {m.from, m.to}), m.time_s);
    p.init(fluent("uncertainty_transit", {m.from, m.to}), m.uncertainty_m);
  }
  for (const auto& m : data.gps_transits) {
    p.init(fluent("time_gps", {m.from, m.to}), m.time_s);
    p.init(fluent("uncertainty_gps", {m.from, m.to}), m.uncertainty_m);
  }
  for (const auto& m : data.revisits) {
    p.init(fluent("time_revisit", {m.from, m.to, m.via}), m.time_s);
    p.init(fluent("uncertainty_revisit", {m.from, m.to, m.via}), m.uncertainty_m);
  }
  for (const auto& m : data.comms) {
    p.init(fluent("time_comm", {m.from, m.to, m.via}), m.time_s);
    p.init(fluent("uncertainty_comm", {m.from, m.to, m.via}), m.uncertainty_m);
  }

  Cond goal = options.lanes ? lane_goal(data) : Cond(fluent("total_width") >= fluent("area_width"));
  if (data.require_data_handover) goal = goal && fluent("total_data") <= 0;
  if (data.require_every_leg && options.has_survey() && !options.lanes) {
    for (const std::string& w : leg_ends) goal = goal && !atom("has_survey", {w});
  }
  p.goal(goal);
  p.minimize(fluent("total_time"));
  return p.build();
}

}  // namespace auvplan::model
