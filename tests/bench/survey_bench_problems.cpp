#include "survey_bench_problems.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace auvplan::bench {

namespace {

struct Point {
  double x, y;
};

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

model::Number round2(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.2f", v);
  return model::Number::parse(text);
}

constexpr double kTransitSpeed = 1.5;       // m/s
constexpr double kSurfaceTime = 120.0;      // s: surfacing from 40 m, fix, diving again
constexpr double kGpsUncertainty = 0.5;     // m after a fix
constexpr double kRevisitLoiter = 30.0;     // s
constexpr double kRevisitUncertainty = 2.0; // m after crossing a revisit area
constexpr double kCommLoiter = 20.0;        // s

}  // namespace

std::string SurveyShape::name() const {
  std::string n = "survey" + std::to_string(legs) + "-t";
  if (gps) n += "g";
  if (revisit) n += "r";
  if (comm) n += "c";
  return n;
}

model::SurveyProblemData survey_bench_problem(const SurveyShape& shape) {
  model::SurveyProblemData d;
  d.name = shape.name();
  const int n = shape.legs;
  const double leg_length = n <= 8 ? 356.27 : 814.33;
  const double area_width = 310.79 / 5.0 * n;
  const double drift = 6.31 / 356.27;  // m of uncertainty per m travelled
  d.leg_length = round2(leg_length);
  d.area_width = round2(area_width);
  d.uncertainty_survey = round2(drift * leg_length);
  if (shape.comm) {
    d.survey_data = model::Number::parse("31.08");
    d.data_threshold = model::Number::from_integer(100);
  }
  const double spacing = area_width / n;
  std::vector<Point> pos;
  d.waypoints.push_back("start");
  pos.push_back({-50.0, -50.0});
  for (int i = 0; i < n; ++i) {
    const double x = spacing * (i + 0.5);
    d.waypoints.push_back("wp" + std::to_string(2 * i));
    pos.push_back({x, 0.0});
    d.waypoints.push_back("wp" + std::to_string(2 * i + 1));
    pos.push_back({x, leg_length});
    d.legs.push_back({"wp" + std::to_string(2 * i), "wp" + std::to_string(2 * i + 1)});
  }
  const Point revisit_areas[2] = {{area_width * 0.3, leg_length * 0.5}, {area_width * 0.7, leg_length * 0.5}};
  const Point comm_area = {-80.0, leg_length * 0.5};
  if (shape.revisit) d.areas = {"r0", "r1"};
  if (shape.comm) {
    d.areas.push_back("c0");
    d.bit_rates.push_back({"c0", model::Number::from_integer(10)});
  }
  const int w = static_cast<int>(pos.size());
  auto leg_of = [](int k) { return (k - 1) / 2; };
  for (int a = 0; a < w; ++a) {
    for (int b = 0; b < w; ++b) {
      if (a == b || b == 0) continue;  // never back to the start
      if (a != 0 && (leg_of(a) == leg_of(b) || std::abs(leg_of(a) - leg_of(b)) > 3)) continue;
      const std::string& from = d.waypoints[a];
      const std::string& to = d.waypoints[b];
      const double dist = distance(pos[a], pos[b]);
      d.transits.push_back({from, to, round2(dist / kTransitSpeed), round2(dist * drift)});
      if (shape.gps)
        d.gps_transits.push_back(
            {from, to, round2(dist / kTransitSpeed + kSurfaceTime), round2(kGpsUncertainty + 0.5 * dist * drift)});
      if (shape.revisit) {
        for (int r = 0; r < 2; ++r) {
          const double via = distance(pos[a], revisit_areas[r]) + distance(revisit_areas[r], pos[b]);
          d.revisits.push_back({from, to, "r" + std::to_string(r), round2(via / kTransitSpeed + kRevisitLoiter),
                                round2(kRevisitUncertainty + distance(revisit_areas[r], pos[b]) * drift)});
        }
      }
      if (shape.comm) {
        const double via = distance(pos[a], comm_area) + distance(comm_area, pos[b]);
        d.comms.push_back({from, to, "c0", round2(via / kTransitSpeed + kCommLoiter), round2(via * drift)});
      }
    }
  }
  return d;
}

}  // namespace auvplan::bench
