#include "model/survey_problem.hpp"

#include <map>
#include <set>
#include <utility>

#include "model/dsl.hpp"

namespace auvplan::model {

using namespace dsl;

Problem survey_problem(const SurveyProblemData& data, const SurveyDomainOptions& options) {
  const Domain domain = survey_domain(options);
  ProblemBuilder p(domain, data.name);
  const Type waypoint{"waypoint"};
  const Type area{"area"};
  for (const std::string& w : data.waypoints) p.object(w, waypoint);
  for (const std::string& a : data.areas) p.object(a, area);

  const auto atom = [](std::string predicate, std::vector<std::string> args) {
    Atom a{std::move(predicate), {}};
    for (std::string& s : args) a.arguments.push_back(Term{std::move(s)});
    return Cond(Condition::of(std::move(a)));
  };
  const auto fluent = [](std::string function, std::vector<std::string> args = {}) {
    FluentTerm f{std::move(function), {}};
    for (std::string& s : args) f.arguments.push_back(Term{std::move(s)});
    return Expr(Expression::of(std::move(f)));
  };

  p.init(atom("auv_at", {data.start}));
  p.init(atom("can_transit", {}));
  std::set<std::string> leg_ends;
  for (const auto& leg : data.legs) {
    p.init(atom("is_survey", {leg.a, leg.b}));
    p.init(atom("is_survey", {leg.b, leg.a}));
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
  p.init(fluent("total_width"), Number::from_integer(0));
  p.init(fluent("sonar_range"), data.sonar_range);
  p.init(fluent("survey_speed"), data.survey_speed);
  p.init(fluent("area_width"), data.area_width);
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

  Cond goal = fluent("total_width") >= fluent("area_width");
  if (data.require_data_handover) goal = goal && fluent("total_data") <= 0;
  p.goal(goal);
  p.minimize(fluent("total_time"));
  return p.build();
}

}  // namespace auvplan::model
