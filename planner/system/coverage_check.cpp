#include "planner/system/coverage_check.hpp"

#include <cmath>

#include "generator/area_decomposition.hpp"
#include "generator/no_go_check.hpp"

namespace auvplan::system {

namespace {

// The shrunk swath of a surveyed leg: the band r - u across, centred on the leg, over its length. A rectangle
// layout's legs span the rectangle (leg_point); a cell's legs run between their own waypoints.
generator::Polygon2 swath(const generator::SurveyLayout& L, const RealisedLeg& leg) {
  const double lo = leg.across_m - leg.band_m / 2.0, hi = leg.across_m + leg.band_m / 2.0;
  if (L.cells.empty()) {
    return {L.leg_point(0.0, lo), L.leg_point(L.leg_length_m, lo), L.leg_point(L.leg_length_m, hi),
            L.leg_point(0.0, hi)};
  }
  const generator::Point2 a = L.find_waypoint(leg.a)->position, b = L.find_waypoint(leg.b)->position;
  const double l = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const generator::Point2 n{-(b.y_m - a.y_m) / l * leg.band_m / 2.0, (b.x_m - a.x_m) / l * leg.band_m / 2.0};
  return {{a.x_m - n.x_m, a.y_m - n.y_m},
          {b.x_m - n.x_m, b.y_m - n.y_m},
          {b.x_m + n.x_m, b.y_m + n.y_m},
          {a.x_m + n.x_m, a.y_m + n.y_m}};
}

CoverageCheck check(const generator::Region& region, const Realisation& r) {
  CoverageCheck c;
  generator::Region swaths;
  for (const RealisedLeg& leg : r.legs) {
    if (!leg.surveyed || leg.band_m <= 0.0) continue;
    c.swaths.push_back(swath(r.layout, leg));
    swaths.push_back({c.swaths.back(), {}});
  }
  c.area_m2 = generator::region_area_m2(region);
  c.uncovered_m2 = generator::difference_area_m2(region, swaths);
  c.covered = c.uncovered_m2 < 1e-6;
  return c;
}

}  // namespace

CoverageCheck check_coverage(const generator::Polygon2& area, const Realisation& r) {
  return check({{area, {}}}, r);
}

CoverageCheck check_coverage(const generator::Mission& m, const Realisation& r) {
  return check(generator::surveyed_region(m), r);
}

NoGoPathCheck check_no_go(const generator::Mission& m, const generator::Path& path, double step_m) {
  NoGoPathCheck c;
  const generator::NoGoCheck zones(m);
  c.zones = zones.zones().size();
  if (zones.empty()) return c;
  for (const generator::PathSample& s : path.sample(step_m)) {
    ++c.samples;
    if (!zones.inside({s.x_m, s.y_m})) continue;
    c.clear = false;
    c.first_inside = NoGoPathCheck::Inside{s.segment, path.segments[s.segment].action, {s.x_m, s.y_m}};
    break;
  }
  return c;
}

}  // namespace auvplan::system
