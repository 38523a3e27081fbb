#include "sim/swaths.hpp"

#include <cmath>

namespace auvplan::sim {

namespace {

struct TrackPoint {
  double x, y, heading;
};

TrackPoint point_of(const TrajectorySample& s, TrackSource source) {
  return source == TrackSource::True ? TrackPoint{s.true_x_m, s.true_y_m, s.true_heading_rad}
                                     : TrackPoint{s.est_x_m, s.est_y_m, s.est_heading_rad};
}

Point2 offset(const TrackPoint& p, double distance) {
  return {p.x - distance * std::sin(p.heading), p.y + distance * std::cos(p.heading)};  // to port for distance > 0
}

// The strip between lateral offsets `inner` and `outer` (outer > inner, both signed), counter-clockwise.
Ring strip(const std::vector<TrackPoint>& track, double inner, double outer) {
  Ring ring;
  ring.reserve(2 * track.size());
  // Going forward along the smaller offset then back along the larger one is counter-clockwise.
  for (const auto& p : track) ring.push_back(offset(p, inner));
  for (auto it = track.rbegin(); it != track.rend(); ++it) ring.push_back(offset(*it, outer));
  return ring;
}

void add_leg(const std::vector<TrackPoint>& track, const SwathParams& params, std::vector<Ring>& out) {
  if (track.size() < 2) return;
  if (params.nadir_gap_m > 0.0) {
    out.push_back(strip(track, params.nadir_gap_m, params.range_m));
    out.push_back(strip(track, -params.range_m, -params.nadir_gap_m));
  } else {
    out.push_back(strip(track, -params.range_m, params.range_m));
  }
}

}  // namespace

std::vector<Ring> swath_polygons(const Trajectory& trajectory, const SwathParams& params, TrackSource source) {
  std::vector<Ring> out;
  const auto& samples = trajectory.samples;
  std::size_t i = 0;
  while (i < samples.size()) {
    if (!samples[i].sonar_on) {
      ++i;
      continue;
    }
    const std::size_t segment = samples[i].segment;
    std::vector<TrackPoint> track;
    std::size_t j = i;
    // Each kept point carries the circular mean of the headings since the previous kept point: the sonar looks
    // perpendicular to the hull (a crabbing vehicle images a sheared strip), and the mean smooths yaw jitter the way
    // a mosaic does.
    double sum_sin = 0.0;
    double sum_cos = 0.0;
    for (; j < samples.size() && samples[j].sonar_on && samples[j].segment == segment; ++j) {
      TrackPoint p = point_of(samples[j], source);
      sum_sin += std::sin(p.heading);
      sum_cos += std::cos(p.heading);
      if (track.empty() || std::hypot(p.x - track.back().x, p.y - track.back().y) >= params.sample_spacing_m) {
        p.heading = std::atan2(sum_sin, sum_cos);
        track.push_back(p);
        sum_sin = 0.0;
        sum_cos = 0.0;
      }
    }
    // The leg ends where the tracker switched the sonar off: the first sample after the leg (or its last one).
    // Its position, with the leg's last heading (the switch sample may already be turning).
    TrackPoint end = point_of(samples[j < samples.size() ? j : j - 1], source);
    end.heading = point_of(samples[j - 1], source).heading;
    if (!track.empty() && std::hypot(end.x - track.back().x, end.y - track.back().y) > 1e-9) {
      if (track.size() > 1 && std::hypot(end.x - track.back().x, end.y - track.back().y) < 0.5 * params.sample_spacing_m) {
        track.back() = end;
      } else {
        track.push_back(end);
      }
    }
    add_leg(track, params, out);
    i = j;
  }
  return out;
}

std::vector<Ring> straight_swath(Point2 a, Point2 b, const SwathParams& params) {
  const double heading = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
  std::vector<Ring> out;
  add_leg({{a.x_m, a.y_m, heading}, {b.x_m, b.y_m, heading}}, params, out);
  return out;
}

}  // namespace auvplan::sim
