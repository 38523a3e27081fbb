#include "generator/gps_planner.hpp"

#include "generator/gps_path.hpp"
#include "generator/no_go_check.hpp"
#include "generator/transit_planner.hpp"

namespace auvplan::generator {

void plan_gps(SurveyLayout& layout, const Mission& m) {
  layout.gps_transits.clear();
  if (!m.gps.allowed) return;
  const NoGoCheck no_go(m);
  for (const auto& [from, to] : transit_pairs(layout, m.parameters)) {
    const GpsTransit g = plan_gps_transit(layout.departure_pose(from, m.start), layout.arrival_pose(to, m.start), m);
    if (no_go.enters(g, m.vehicle.min_turn_radius_m)) continue;  // not a move: it would enter a no-go zone
    Move move;
    move.from = from;
    move.to = to;
    move.length_m = g.length_m;
    move.time_s = g.time_s;
    move.uncertainty_m = g.reset_uncertainty_m;
    move.helix = g.helix();
    layout.gps_transits.push_back(move);
  }
}

}  // namespace auvplan::generator
