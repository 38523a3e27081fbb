#include "generator/transit_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>

#include "generator/dubins.hpp"
#include "generator/detour.hpp"
#include "generator/no_go_check.hpp"
#include "generator/uncertainty.hpp"

namespace auvplan::generator {

std::vector<std::pair<std::string, std::string>> transit_pairs(const SurveyLayout& layout,
                                                               const GeneratorParameters& parameters) {
  const auto& wps = layout.waypoints;
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const Leg* own = layout.leg_of(wps[i].name);
    std::vector<std::pair<double, std::size_t>> candidates;
    for (std::size_t j = 0; j < wps.size(); ++j) {
      if (j == i || wps[j].name == "start") continue;
      if (own != nullptr && (own->a == wps[j].name || own->b == wps[j].name)) continue;
      const double d = std::hypot(wps[j].position.x_m - wps[i].position.x_m, wps[j].position.y_m - wps[i].position.y_m);
      if (d <= parameters.distance_threshold_m) candidates.emplace_back(d, j);
    }
    std::sort(candidates.begin(), candidates.end());
    const std::size_t k = std::min(candidates.size(), static_cast<std::size_t>(parameters.nearest_connections));
    for (std::size_t c = 0; c < k; ++c) {
      const std::size_t j = candidates[c].second;
      pairs.insert({i, j});
      if (wps[i].name != "start") pairs.insert({j, i});
    }
  }
  // The no-fix lawnmower's own moves, whatever k: start -> leg 0's a end, and between neighbouring legs' ends on the
  // same side, both ways (within the threshold). The survey planner counts the legs by simulating that lawnmower, so
  // its plan must exist in the problem; with k = 1 the nearest waypoint of a leg end could be one already behind it
  // and `plan` found the problem unsolvable (found by tests/bench/random_missions.py).
  const auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < wps.size(); ++i) {
      if (wps[i].name == name) return i;
    }
    return wps.size();
  };
  const auto add = [&](const std::string& from, const std::string& to, bool both_ways) {
    const std::size_t i = index_of(from), j = index_of(to);
    if (i == wps.size() || j == wps.size()) return;
    const double d = std::hypot(wps[j].position.x_m - wps[i].position.x_m, wps[j].position.y_m - wps[i].position.y_m);
    if (d > parameters.distance_threshold_m) return;
    pairs.insert({i, j});
    if (both_ways) pairs.insert({j, i});
  };
  if (!layout.legs.empty()) add("start", layout.legs.front().a, false);
  for (std::size_t l = 0; l + 1 < layout.legs.size(); ++l) {
    add(layout.legs[l].a, layout.legs[l + 1].a, true);
    add(layout.legs[l].b, layout.legs[l + 1].b, true);
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [i, j] : pairs) out.emplace_back(wps[i].name, wps[j].name);
  return out;
}

TransitFlight fly_transit(const Pose2& departure, const Pose2& arrival, const Mission& m, const NoGoCheck* no_go,
                          const DetourPlanner* detours) {
  const double rho = m.vehicle.min_turn_radius_m;
  TransitFlight f;
  f.paths = {dubins_shortest(departure, arrival, rho)};
  if (no_go != nullptr && no_go->enters(f.paths.front())) {
    const auto via = detours != nullptr ? detours->find(departure, arrival) : std::nullopt;
    if (via) {
      f.move.detour = *via;
      f.paths = detour_paths(departure, arrival, *via, rho);  // each clear (DetourPlanner::find)
    } else {
      f.clear = false;
    }
  }
  for (const DubinsPath& p : f.paths) {
    f.move.length_m += p.length_m();
    f.move.uncertainty_m += growth_m(m.navigation, p);
  }
  f.move.time_s = f.move.length_m / m.vehicle.transit_speed_mps;
  return f;
}

void plan_transits(SurveyLayout& layout, const Mission& m) {
  layout.transits.clear();
  const NoGoCheck no_go(m);
  const std::optional<DetourPlanner> detours =
      no_go.empty() ? std::nullopt : std::optional<DetourPlanner>(std::in_place, no_go, m.vehicle.min_turn_radius_m);
  for (const auto& [from, to] : transit_pairs(layout, m.parameters)) {
    TransitFlight f = fly_transit(layout.departure_pose(from, m.start), layout.arrival_pose(to, m.start), m, &no_go,
                                  detours ? &*detours : nullptr);
    if (!f.clear) continue;  // not a move: it would enter a no-go zone or its clearance, and no detour is clear
    f.move.from = from;
    f.move.to = to;
    layout.transits.push_back(std::move(f.move));
  }
}

}  // namespace auvplan::generator
