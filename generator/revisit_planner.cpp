#include "generator/revisit_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "generator/dubins.hpp"
#include "generator/no_go_check.hpp"
#include "generator/uncertainty.hpp"
#include "generator/via_pairs.hpp"

namespace auvplan::generator {
namespace {

double angle_difference(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

double mean_heading(const std::vector<Contact>& contacts, const std::vector<std::size_t>& members) {
  double s = 0.0, c = 0.0;
  for (std::size_t i : members) {
    s += std::sin(contacts[i].heading_rad);
    c += std::cos(contacts[i].heading_rad);
  }
  return std::atan2(s, c);
}

struct Extent {
  double along_min, along_max, across_min, across_max;  // contact centres along; across widened by uncertainty
};

Extent extent(const std::vector<Contact>& contacts, const std::vector<std::size_t>& members, double heading) {
  const double ux = std::cos(heading), uy = std::sin(heading);
  Extent e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (std::size_t i : members) {
    const Point2& p = contacts[i].position;
    const double along = p.x_m * ux + p.y_m * uy;
    const double across = -p.x_m * uy + p.y_m * ux;
    e.along_min = std::min(e.along_min, along);
    e.along_max = std::max(e.along_max, along);
    e.across_min = std::min(e.across_min, across - contacts[i].uncertainty_m);
    e.across_max = std::max(e.across_max, across + contacts[i].uncertainty_m);
  }
  return e;
}

bool fits(const std::vector<Contact>& contacts, const std::vector<std::size_t>& members, double max_length,
          double max_angle, double max_width) {
  for (std::size_t a = 0; a < members.size(); ++a) {
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      if (angle_difference(contacts[members[a]].heading_rad, contacts[members[b]].heading_rad) > max_angle + 1e-12) {
        return false;
      }
    }
  }
  const Extent e = extent(contacts, members, mean_heading(contacts, members));
  return e.along_max - e.along_min <= max_length + 1e-9 && e.across_max - e.across_min <= max_width + 1e-9;
}

Point2 mean_position(const std::vector<Contact>& contacts, const std::vector<std::size_t>& members) {
  Point2 c;
  for (std::size_t i : members) {
    c.x_m += contacts[i].position.x_m / static_cast<double>(members.size());
    c.y_m += contacts[i].position.y_m / static_cast<double>(members.size());
  }
  return c;
}

}  // namespace

std::vector<ContactCluster> cluster_contacts(const std::vector<Contact>& contacts, double max_length_m,
                                             double max_angle_rad, double max_width_m) {
  std::vector<std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < contacts.size(); ++i) clusters.push_back({i});
  while (true) {
    double best = INFINITY;
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < clusters.size(); ++i) {
      for (std::size_t j = i + 1; j < clusters.size(); ++j) {
        const Point2 a = mean_position(contacts, clusters[i]), b = mean_position(contacts, clusters[j]);
        const double d = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
        if (d >= best) continue;
        std::vector<std::size_t> merged = clusters[i];
        merged.insert(merged.end(), clusters[j].begin(), clusters[j].end());
        if (fits(contacts, merged, max_length_m, max_angle_rad, max_width_m)) {
          best = d;
          bi = i;
          bj = j;
        }
      }
    }
    if (!std::isfinite(best)) break;
    clusters[bi].insert(clusters[bi].end(), clusters[bj].begin(), clusters[bj].end());
    std::sort(clusters[bi].begin(), clusters[bi].end());
    clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  std::sort(clusters.begin(), clusters.end());
  std::vector<ContactCluster> out;
  for (auto& members : clusters) out.push_back({members, mean_heading(contacts, members)});
  return out;
}

double fused_uncertainty_m(const std::vector<double>& u) {
  double information = 0.0;
  for (double x : u) {
    if (x <= 0.0) return 0.0;
    information += 1.0 / (x * x);
  }
  return information > 0.0 ? 1.0 / std::sqrt(information) : 0.0;
}

RevisitArea revisit_area(const ContactCluster& cluster, const Mission& m, const std::string& name) {
  const double h = cluster.heading_rad;
  const double ux = std::cos(h), uy = std::sin(h);
  const Extent e = extent(m.contacts, cluster.members, h);
  double max_u = 0.0;
  std::vector<double> us;
  for (std::size_t i : cluster.members) {
    max_u = std::max(max_u, m.contacts[i].uncertainty_m);
    us.push_back(m.contacts[i].uncertainty_m);
  }
  const double run_in = max_u + m.vehicle.min_turn_radius_m;
  const double across = (e.across_min + e.across_max) / 2.0;
  const double a0 = e.along_min - run_in, a1 = e.along_max + run_in;
  const auto point = [&](double along, double off) { return Point2{along * ux - off * uy, along * uy + off * ux}; };
  RevisitArea area;
  area.name = name;
  area.contacts = cluster.members;
  const Point2 p0 = point(a0, across), p1 = point(a1, across);
  area.entry = Pose2{p0.x_m, p0.y_m, h};
  area.exit = Pose2{p1.x_m, p1.y_m, h};
  area.length_m = a1 - a0;
  area.fix_along_m = e.along_max - a0;
  area.fix_uncertainty_m = fused_uncertainty_m(us);
  const double half = m.sonar_range_per_side_m;
  area.outline = {point(a0, across - half), point(a1, across - half), point(a1, across + half),
                  point(a0, across + half)};
  return area;
}

std::vector<RevisitArea> revisit_areas(const Mission& m) {
  std::vector<RevisitArea> areas;
  const auto clusters = cluster_contacts(m.contacts, m.parameters.cluster_max_length_m,
                                         m.parameters.cluster_max_angle_rad, 2.0 * m.sonar_range_per_side_m);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    areas.push_back(revisit_area(clusters[c], m, "r" + std::to_string(c)));
  return areas;
}

Move revisit_move(const SurveyLayout& layout, const RevisitArea& area, const std::string& from, const std::string& to,
                  const Mission& m) {
  const double rho = m.vehicle.min_turn_radius_m;
  const DubinsPath in = dubins_shortest(layout.departure_pose(from, m.start), area.entry, rho);
  const DubinsPath out = dubins_shortest(area.exit, layout.arrival_pose(to, m.start), rho);
  Move move;
  move.from = from;
  move.to = to;
  move.via = area.name;
  move.length_m = in.length_m() + area.length_m + out.length_m();
  move.time_s =
      (in.length_m() + out.length_m()) / m.vehicle.transit_speed_mps + area.length_m / m.vehicle.survey_speed_mps;
  move.uncertainty_m = area.fix_uncertainty_m + growth_m(m.navigation, area.length_m - area.fix_along_m, 0.0) +
                       growth_m(m.navigation, out);
  return move;
}

void plan_revisits(SurveyLayout& layout, const Mission& m) {
  layout.revisit_areas = revisit_areas(m);
  layout.revisits.clear();
  // A revisit whose track (to the crossing, the crossing, back) enters a grown no-go zone is not a move (issue 16).
  const NoGoCheck no_go(m);
  const double rho = m.vehicle.min_turn_radius_m;
  for (const RevisitArea& area : layout.revisit_areas) {
    if (no_go.enters(dubins_shortest(area.entry, area.exit, rho))) continue;
    const Point2 entry{area.entry.x_m, area.entry.y_m}, exit{area.exit.x_m, area.exit.y_m};
    for (const auto& [from, to] : via_pairs(layout, entry, exit, m.parameters.nearest_connections)) {
      if (!no_go.empty() && (no_go.enters(dubins_shortest(layout.departure_pose(from, m.start), area.entry, rho)) ||
                             no_go.enters(dubins_shortest(area.exit, layout.arrival_pose(to, m.start), rho))))
        continue;
      layout.revisits.push_back(revisit_move(layout, area, from, to, m));
    }
  }
}

}  // namespace auvplan::generator
