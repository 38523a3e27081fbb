#include "generator/comm_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generator/geometry.hpp"
#include "generator/no_go_check.hpp"
#include "generator/uncertainty.hpp"
#include "generator/via_pairs.hpp"

namespace auvplan::generator {

CommVia plan_comm_via(const Pose2& from, const Pose2& to, Point2 centre, double radius_m) {
  CommVia best;
  double best_length = INFINITY;
  for (int k = 0; k < 36; ++k) {
    const Pose2 c{centre.x_m, centre.y_m, k * std::numbers::pi / 18.0};
    CommVia v{dubins_shortest(from, c, radius_m), dubins_shortest(c, to, radius_m)};
    if (v.length_m() < best_length - 1e-9) {
      best_length = v.length_m();
      best = v;
    }
  }
  return best;
}

CommCentre comm_centre(const CommArea& area, std::size_t index) {
  CommCentre c;
  c.name = area.name;
  c.area = index;
  c.bit_rate_bytes_per_s = area.bit_rate_bytes_per_s;
  c.centre = centroid(area.polygon);
  if (!contains(area.polygon, c.centre)) {
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (const Point2& p : area.polygon) {
      xmin = std::min(xmin, p.x_m);
      xmax = std::max(xmax, p.x_m);
      ymin = std::min(ymin, p.y_m);
      ymax = std::max(ymax, p.y_m);
    }
    const double step = std::max(1.0, std::max(xmax - xmin, ymax - ymin) / 200.0);
    double best = -1.0;
    for (double x = xmin; x <= xmax; x += step) {
      for (double y = ymin; y <= ymax; y += step) {
        const Point2 p{x, y};
        if (!contains(area.polygon, p)) continue;
        const double d = distance_to_boundary_m(area.polygon, p);
        if (d > best) {
          best = d;
          c.centre = p;
        }
      }
    }
  }
  c.radius_m = distance_to_boundary_m(area.polygon, c.centre);
  return c;
}

std::vector<CommCentre> comm_centres(const Mission& m) {
  std::vector<CommCentre> centres;
  for (std::size_t i = 0; i < m.comm_areas.size(); ++i) centres.push_back(comm_centre(m.comm_areas[i], i));
  return centres;
}

Move comm_move(const SurveyLayout& layout, const CommCentre& centre, const std::string& from, const std::string& to,
               const Mission& m) {
  const CommVia via = plan_comm_via(layout.departure_pose(from, m.start), layout.arrival_pose(to, m.start),
                                    centre.centre, m.vehicle.min_turn_radius_m);
  Move move;
  move.from = from;
  move.to = to;
  move.via = centre.name;
  move.length_m = via.length_m();
  move.time_s = via.length_m() / m.vehicle.transit_speed_mps;
  move.uncertainty_m = growth_m(m.navigation, via.in) + growth_m(m.navigation, via.out);
  return move;
}

void plan_comms(SurveyLayout& layout, const Mission& m) {
  layout.comm_centres = comm_centres(m);
  layout.comms.clear();
  // A communication transit whose track enters a grown no-go zone is not a move (issue 16).
  const NoGoCheck no_go(m);
  for (const CommCentre& centre : layout.comm_centres) {
    for (const auto& [from, to] : via_pairs(layout, centre.centre, centre.centre, m.parameters.nearest_connections)) {
      if (!no_go.empty()) {
        const CommVia via = plan_comm_via(layout.departure_pose(from, m.start), layout.arrival_pose(to, m.start),
                                          centre.centre, m.vehicle.min_turn_radius_m);
        if (no_go.enters(via.in) || no_go.enters(via.out)) continue;
      }
      layout.comms.push_back(comm_move(layout, centre, from, to, m));
    }
  }
}

}  // namespace auvplan::generator
