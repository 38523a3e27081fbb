#include "generator/survey_planner.hpp"

#include <cmath>

#include "generator/cell_survey_planner.hpp"
#include "generator/dubins.hpp"
#include "generator/geometry.hpp"
#include "generator/gps_path.hpp"
#include "generator/rounding.hpp"
#include "generator/uncertainty.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

constexpr int kMaxLegs = 400;

double dot(Point2 a, Point2 b) {
  return a.x_m * b.x_m + a.y_m * b.y_m;
}
Point2 minus(Point2 a, Point2 b) {
  return {a.x_m - b.x_m, a.y_m - b.y_m};
}

// Legs at across offsets (i + 1/2) * width / n, wp2i at along = 0, wp2i+1 at along = length.
void lay_legs(SurveyLayout& layout, int n) {
  layout.spacing_m = layout.area_width_m / n;
  layout.waypoints.resize(1);  // keep "start"
  layout.legs.clear();
  for (int i = 0; i < n; ++i) {
    const double across = (i + 0.5) * layout.spacing_m;
    const std::string a = "wp" + std::to_string(2 * i), b = "wp" + std::to_string(2 * i + 1);
    layout.waypoints.push_back({a, layout.leg_point(0.0, across)});
    layout.waypoints.push_back({b, layout.leg_point(layout.leg_length_m, across)});
    layout.legs.push_back({a, b, across, layout.leg_length_m, layout.uncertainty_survey_m});
  }
}

struct Coverage {
  bool covered = false;
  bool guard_failed = false;
  int fixes = 0;
};

// Simulates the lawnmower over the laid legs with the problem's rounded numbers.
Coverage simulate(const SurveyLayout& layout, const Mission& m, bool allow_fixes) {
  const int d = m.parameters.decimals;
  const double swath = round_down(2.0 * m.sonar_range_per_side_m, d);
  const double leg_growth = round_up(layout.uncertainty_survey_m, d);
  const double rho = m.vehicle.min_turn_radius_m;
  // The horizon's cap (navigation_model.hpp): a leg that would end above it needs a fix first.
  const double cap = uncertainty_cap(m.navigation, d);
  Coverage c;
  double u = round_up(m.navigation.initial_uncertainty_m, d);
  double width = 0.0;
  Pose2 pose = m.start;
  for (std::size_t i = 0; i < layout.legs.size(); ++i) {
    const Leg& leg = layout.legs[i];
    const std::string entry = i % 2 == 0 ? leg.a : leg.b;
    const std::string exit = i % 2 == 0 ? leg.b : leg.a;
    const Pose2 arrive = layout.arrival_pose(entry, m.start);
    const double turn_growth = round_up(growth_m(m.navigation, dubins_shortest(pose, arrive, rho)), d);
    double next = u + turn_growth;
    if (allow_fixes && (swath - (next + leg_growth) < 0.5 * swath || next + leg_growth > cap)) {
      next = round_up(plan_gps_transit(pose, arrive, m).reset_uncertainty_m, d);
      ++c.fixes;
    }
    u = next;
    // The domain credits a leg with the uncertainty it ends with (survey_domain.hpp, credit_leg_end).
    if (!(swath > u + leg_growth) || u + leg_growth > cap) {
      c.guard_failed = true;
      return c;
    }
    width += swath - (u + leg_growth);
    u += leg_growth;
    pose = layout.departure_pose(exit, m.start);
  }
  c.covered = width >= round_up(layout.area_width_m, d);
  return c;
}

}  // namespace

SurveyLayout plan_survey(const Mission& m, LegCount* count) {
  if (m.parameters.decomposition == GeneratorParameters::Decomposition::Cells) return plan_cell_survey(m, count);
  SurveyLayout layout;
  layout.rectangle = min_area_rectangle(m.area);
  const Polygon2& r = layout.rectangle;
  // Edge r0 -> r1 and r1 -> r2 span the rectangle; legs run along the longer one (or the shorter).
  const Point2 e0 = minus(r[1], r[0]), e1 = minus(r[2], r[1]);
  const double l0 = std::hypot(e0.x_m, e0.y_m), l1 = std::hypot(e1.x_m, e1.y_m);
  const bool longest = m.parameters.legs_along == GeneratorParameters::LegsAlong::LongestEdge;
  const bool along_e0 = longest ? l0 >= l1 : l0 < l1;
  Point2 along = along_e0 ? Point2{e0.x_m / l0, e0.y_m / l0} : Point2{e1.x_m / l1, e1.y_m / l1};
  Point2 across = along_e0 ? Point2{e1.x_m / l1, e1.y_m / l1} : Point2{-e0.x_m / l0, -e0.y_m / l0};
  layout.leg_length_m = along_e0 ? l0 : l1;
  layout.area_width_m = along_e0 ? l1 : l0;
  // Origin: the corner such that along/across point into the rectangle. Then flip the axes so leg 0 lies on the
  // side nearest the start and each leg's "a" end is the one nearer the start.
  Point2 origin = along_e0 ? r[0] : r[1];
  const Point2 centre{(r[0].x_m + r[2].x_m) / 2.0, (r[0].y_m + r[2].y_m) / 2.0};
  const Point2 s = minus(Point2{m.start.x_m, m.start.y_m}, centre);
  if (dot(s, across) > 0.0) {
    origin = {origin.x_m + layout.area_width_m * across.x_m, origin.y_m + layout.area_width_m * across.y_m};
    across = {-across.x_m, -across.y_m};
  }
  if (dot(s, along) > 0.0) {
    origin = {origin.x_m + layout.leg_length_m * along.x_m, origin.y_m + layout.leg_length_m * along.y_m};
    along = {-along.x_m, -along.y_m};
  }
  layout.origin = origin;
  layout.along = along;
  layout.across = across;
  layout.uncertainty_survey_m = m.navigation.growth_straight_per_m * layout.leg_length_m;
  layout.waypoints.push_back({"start", {m.start.x_m, m.start.y_m}});

  for (bool fixes : {false, true}) {
    if (fixes && !m.gps.allowed) break;
    for (int n = 1; n <= kMaxLegs; ++n) {
      lay_legs(layout, n);
      const Coverage c = simulate(layout, m, fixes);
      if (c.covered) {
        if (count != nullptr) *count = LegCount{n, c.fixes};
        return layout;
      }
      if (c.guard_failed) break;  // more legs only add uncertainty
    }
  }
  throw model::InputError(
      m.source +
      ": /navigation: the area cannot be covered: without uncertainty-reducing actions the uncertainty reaches "
      "the sonar swath before the legs cover the area width" +
      std::string(m.gps.allowed ? ", and GPS fixes on every turn do not help either" : "; allow GPS fixes (/gps)"));
}

}  // namespace auvplan::generator
