#include "generator/problem_generator.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "generator/comm_planner.hpp"
#include "generator/gps_planner.hpp"
#include "generator/revisit_planner.hpp"
#include "generator/rounding.hpp"
#include "generator/transit_planner.hpp"
#include "model/error.hpp"
#include "model/survey_domain_variant.hpp"

namespace auvplan::generator {
namespace {

// The mission name as a PDDL name: lower case, [a-z0-9_-], starting with a letter.
std::string pddl_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out += (std::isalnum(static_cast<unsigned char>(l)) || l == '_' || l == '-') ? l : '_';
  }
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out.front()))) out = "m_" + out;
  return out;
}

}  // namespace

model::SurveyProblemData problem_data(const SurveyLayout& layout, const Mission& m) {
  const int d = m.parameters.decimals;
  const auto up = [d](double v) { return to_number(round_up(v, d), d); };
  const auto down = [d](double v) { return to_number(round_down(v, d), d); };
  model::SurveyProblemData p;
  p.name = pddl_name(m.name);
  for (const Waypoint& w : layout.waypoints) p.waypoints.push_back(w.name);
  for (const RevisitArea& a : layout.revisit_areas) p.areas.push_back(a.name);
  for (const CommCentre& c : layout.comm_centres) p.areas.push_back(c.name);
  p.sonar_range = down(2.0 * m.sonar_range_per_side_m);
  p.survey_speed = down(m.vehicle.survey_speed_mps);
  p.area_width = up(layout.area_width_m);
  p.leg_length = up(layout.leg_length_m);
  p.uncertainty_survey = up(layout.uncertainty_survey_m);
  p.survey_data = up(m.data_per_leg_bytes);
  // Without a threshold: one that never binds (more than every leg's data together).
  const double threshold = m.data_threshold_bytes
                               ? round_down(*m.data_threshold_bytes, d)
                               : round_up(m.data_per_leg_bytes, d) * static_cast<double>(layout.legs.size() + 1) + 1.0;
  p.data_threshold = to_number(threshold, d);
  p.initial_uncertainty = up(m.navigation.initial_uncertainty_m);
  if (m.navigation.max_uncertainty_m > 0.0) p.max_uncertainty = down(m.navigation.max_uncertainty_m);
  for (const Leg& l : layout.legs) p.legs.push_back({l.a, l.b, up(l.length_m), up(l.uncertainty_m)});
  for (const Move& t : layout.transits) p.transits.push_back({t.from, t.to, up(t.time_s), up(t.uncertainty_m)});
  for (const Move& t : layout.gps_transits) p.gps_transits.push_back({t.from, t.to, up(t.time_s), up(t.uncertainty_m)});
  for (const Move& t : layout.revisits) p.revisits.push_back({t.from, t.to, t.via, up(t.time_s), up(t.uncertainty_m)});
  for (const Move& t : layout.comms) p.comms.push_back({t.from, t.to, t.via, up(t.time_s), up(t.uncertainty_m)});
  for (const CommCentre& c : layout.comm_centres) {
    p.bit_rates.push_back({c.name, down(c.bit_rate_bytes_per_s)});
    p.comm_radii.push_back({c.name, down(c.radius_m)});
  }
  p.require_data_handover = m.data_per_leg_bytes > 0.0;
  // Cells: each cell's legs cover that cell only, so every leg is asked for (the width sum counts all cells).
  p.require_every_leg = !layout.cells.empty();
  return p;
}

GeneratedProblem generate_problem(const Mission& m) {
  GeneratedProblem g;
  g.layout = plan_survey(m, &g.leg_count);
  plan_transits(g.layout, m);
  plan_gps(g.layout, m);
  plan_revisits(g.layout, m);
  plan_comms(g.layout, m);
  // No move at all from the start (every leg end beyond distance_threshold_m): no plan exists. Said here, naming the
  // parameter; the Task Planner's "goal unreachable" did not say why (found by tests/bench/random_missions.py).
  bool from_start = false;
  for (const auto* moves : {&g.layout.transits, &g.layout.gps_transits, &g.layout.revisits, &g.layout.comms}) {
    for (const Move& x : *moves) from_start = from_start || x.from == "start";
  }
  if (!from_start) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Waypoint& w : g.layout.waypoints) {
      if (w.name != "start")
        nearest = std::min(nearest, std::hypot(w.position.x_m - m.start.x_m, w.position.y_m - m.start.y_m));
    }
    throw model::InputError(m.source +
                            ": /generator/distance_threshold_m: no move from the start: the nearest leg end is " +
                            std::to_string(nearest) + " m away, beyond the threshold of " +
                            std::to_string(m.parameters.distance_threshold_m) + " m");
  }
  g.data = problem_data(g.layout, m);
  g.options = model::domain_options(m.parameters.domain, m.parameters.comm_guard).with_navigation_model();
  g.problem = model::survey_problem(g.data, g.options);
  return g;
}

}  // namespace auvplan::generator
