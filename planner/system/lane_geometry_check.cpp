#include "planner/system/lane_geometry_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace auvplan::system {

namespace {

// A leg's ends less than this off the rectangle's ends count as on them (the waypoints are written in doubles).
constexpr double kEndToleranceM = 1e-6;

// A leg's line in the frame: its across-track position at along-track position s (linear between its ends).
struct LegLine {
  double along_a = 0.0, across_a = 0.0, along_b = 0.0, across_b = 0.0;
  double across_at(double s) const {
    if (std::abs(along_b - along_a) < kEndToleranceM) return 0.5 * (across_a + across_b);
    return across_a + (across_b - across_a) * (s - along_a) / (along_b - along_a);
  }
};

std::string format_m(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f m", v);
  return buffer;
}

}  // namespace

LaneGeometryCheck check_lane_geometry(const generator::Mission& mission, const generator::GeneratedProblem& g) {
  const generator::SurveyLayout& layout = g.layout;
  // The rectangle's extent along the legs (layout.leg_length_m is the longest leg's, longer where legs are tilted).
  const double length = layout.rectangle_length_m();
  const double r = mission.sonar_range_per_side_m, width = layout.area_width_m;
  LaneGeometryCheck out;
  out.least_margin_m = std::numeric_limits<double>::infinity();
  const auto fail = [&](const std::string& what) {
    if (out.first_violation.empty()) out.first_violation = what;
  };
  const auto compare = [&](const std::string& leg, const std::string& what, double measured, double stated) {
    ++out.overlaps_checked;
    out.least_margin_m = std::min(out.least_margin_m, measured - stated);
    if (measured < stated)
      fail(leg + ": " + what + " " + format_m(measured) + " measured < " + format_m(stated) + " stated");
  };
  const auto point_of = [&](const std::string& name) {
    const generator::Waypoint* w = layout.find_waypoint(name);
    if (!w) throw std::logic_error("lane geometry: the layout has no waypoint " + name);
    return w->position;
  };
  if (g.data.legs.empty()) fail("the problem has no legs");
  LegLine previous;
  for (std::size_t i = 0; i < g.data.legs.size(); ++i) {
    const auto& leg = g.data.legs[i];
    const generator::Point2 a = point_of(leg.a), b = point_of(leg.b);
    const LegLine line{layout.along_of(a), layout.across_of(a), layout.along_of(b), layout.across_of(b)};
    const std::string name = "leg " + leg.a + " -> " + leg.b;
    // The leg spans the rectangle, from one end to the other.
    const double start_end = line.along_a < 0.5 * length ? 0.0 : length;
    if (std::abs(line.along_a - start_end) > kEndToleranceM ||
        std::abs(line.along_b - (length - start_end)) > kEndToleranceM)
      fail(name + ": does not run the rectangle's length (along " + format_m(line.along_a) + " to " +
           format_m(line.along_b) + ", the rectangle 0 to " + format_m(length) + ")");
    const double mid = 0.5 * (line.along_a + line.along_b);
    const auto overlap_at = [&](double s) {
      return i == 0 ? r - line.across_at(s) : 2.0 * r - (line.across_at(s) - previous.across_at(s));
    };
    compare(name, i == 0 ? "near-edge overlap at its start" : "overlap at its start", overlap_at(line.along_a),
            leg.lane.overlap_start.value());
    compare(name, i == 0 ? "near-edge overlap at its middle" : "overlap at its middle", overlap_at(mid),
            leg.lane.overlap_mid.value());
    compare(name, i == 0 ? "near-edge overlap at its end" : "overlap at its end", overlap_at(line.along_b),
            leg.lane.overlap_end.value());
    if (i + 1 == g.data.legs.size()) {
      const auto beyond = [&](double s) { return line.across_at(s) + r - width; };
      compare(name, "far-edge overlap at its start", beyond(line.along_a), g.data.lane_far_edge.start.value());
      compare(name, "far-edge overlap at its middle", beyond(mid), g.data.lane_far_edge.mid.value());
      compare(name, "far-edge overlap at its end", beyond(line.along_b), g.data.lane_far_edge.end.value());
    }
    previous = line;
  }
  out.holds = out.first_violation.empty();
  return out;
}

}  // namespace auvplan::system
