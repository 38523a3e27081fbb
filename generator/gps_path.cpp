#include "generator/gps_path.hpp"

#include <cmath>
#include <numbers>

#include "generator/uncertainty.hpp"

namespace auvplan::generator {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Piece {
  int turn;  // +1 left, -1 right, 0 straight
  double length_m;
};

int first_turn(DubinsWord w) {
  return (w == DubinsWord::LSL || w == DubinsWord::LSR || w == DubinsWord::LRL) ? 1 : -1;
}

std::vector<Piece> pieces(const GpsTransit& g) {
  std::vector<Piece> out;
  for (int i = 0; i < g.loops; ++i) out.push_back({g.loop_turn, kTwoPi * g.dubins.radius_m});
  const std::string word = to_string(g.dubins.word);
  for (std::size_t i = 0; i < 3; ++i) {
    const int turn = word[i] == 'L' ? 1 : (word[i] == 'R' ? -1 : 0);
    out.push_back({turn, g.dubins.lengths_m[i]});
  }
  return out;
}

// Straight and turning lengths of the pieces within [s0, s1].
std::pair<double, double> lengths_within(const std::vector<Piece>& ps, double s0, double s1) {
  double straight = 0.0, turning = 0.0, s = 0.0;
  for (const Piece& p : ps) {
    const double overlap = std::max(0.0, std::min(s1, s + p.length_m) - std::max(s0, s));
    (p.turn == 0 ? straight : turning) += overlap;
    s += p.length_m;
  }
  return {straight, turning};
}

}  // namespace

bool needs_helix(double d_total_m, double depth_m, double max_pitch_rad, double d_gps_m) {
  return d_total_m < 2.0 * depth_m / std::tan(max_pitch_rad) + d_gps_m;
}

GpsTransit plan_gps_transit(const Pose2& from, const Pose2& to, const Mission& m) {
  GpsTransit g;
  const double rho = m.vehicle.min_turn_radius_m;
  g.dubins = dubins_shortest(from, to, rho);
  g.loop_turn = first_turn(g.dubins.word);
  g.climb_m = m.depth_m / std::tan(m.vehicle.max_pitch_rad);
  const double need = 2.0 * g.climb_m + m.gps.surface_distance_m;
  const double d_total = g.dubins.length_m();
  if (needs_helix(d_total, m.depth_m, m.vehicle.max_pitch_rad, m.gps.surface_distance_m)) {
    g.loops = static_cast<int>(std::ceil((need - d_total) / (kTwoPi * rho) - 1e-12));
    if (g.loops < 1) g.loops = 1;
  }
  g.length_m = d_total + g.loops * kTwoPi * rho;
  const double v = m.vehicle.transit_speed_mps;
  const double sloped = 2.0 * g.climb_m;
  // The vehicle stays at the surface (the hold, then the surface run) at least its sensors' time to a first fix, so
  // the fix the plan credits happens in the vehicle: the hold is the mission's surface time or what the run lacks.
  // The vehicle finishes the climb late, by its depth lag at the pitch limit (VehicleResponse::depth_lag_s), on the
  // path meanwhile: the surface run's first v cos(theta) x lag metres are flown under water and give no fix time.
  const double theta = m.vehicle.max_pitch_rad;
  const double late_m = g.climb_m > 0.0 ? v * std::cos(theta) * m.vehicle.response.depth_lag_s() : 0.0;
  const double run_s = std::max(0.0, g.length_m - sloped - late_m) / v;
  g.hold_s = std::max(m.gps.surface_time_s, m.navigation.sensors.gps_time_to_fix_s - run_s);
  g.time_s = sloped / (v * std::cos(theta)) + (g.length_m - sloped) / v + g.hold_s;
  const auto [straight, turning] = lengths_within(pieces(g), g.length_m - g.climb_m, g.length_m);
  g.reset_uncertainty_m = m.gps.fix_uncertainty_m + growth_m(m.navigation, straight, turning);
  return g;
}

namespace {

// The pieces as 3-D segments split at the cut points (where the depth profile changes slope), at the depth
// depth_at(s) gives s metres along; level pieces at v, sloped ones at v cos(pitch) (the horizontal speed of a slope
// flown at the pitch limit).
template <class DepthAt>
std::vector<PathSegment> profiled_segments(const std::vector<Piece>& ps, Pose2 pose, double rho, const DepthAt& depth_at,
                                           const std::vector<double>& cuts, double v, double pitch,
                                           const std::string& action) {
  std::vector<PathSegment> out;
  double s = 0.0;
  for (const Piece& piece : ps) {
    if (!(piece.length_m >= 1e-9)) continue;
    // The piece's sub-intervals between the cut points inside it, whatever the magnitudes (an accumulated
    // "done < length" loop never ended where s + (length - done) == s, at lengths of 1e300 m).
    const double piece_end = s + piece.length_m;
    std::vector<double> stops;
    for (double c : cuts) {
      if (c > s + 1e-9 && c < piece_end - 1e-9 && (stops.empty() || c > stops.back())) stops.push_back(c);
    }
    stops.push_back(piece_end);
    for (const double next : stops) {
      const double len = next - s;
      const Pose2 end = advance(pose, piece.turn, rho, len);
      PathSegment seg;
      seg.activity = Activity::GpsFix;
      seg.start = pose;
      seg.end = end;
      seg.start_depth_m = depth_at(s);
      seg.end_depth_m = depth_at(next);
      const bool level = std::abs(seg.start_depth_m - seg.end_depth_m) < 1e-9;
      if (piece.turn == 0) {
        seg.kind = PathSegment::Kind::Straight;
      } else {
        seg.kind = level ? PathSegment::Kind::Arc : PathSegment::Kind::Helix;
        seg.signed_radius_m = piece.turn * rho;
        seg.centre_x_m = pose.x_m - piece.turn * rho * std::sin(pose.heading_rad);
        seg.centre_y_m = pose.y_m + piece.turn * rho * std::cos(pose.heading_rad);
      }
      seg.length_m = len;
      seg.speed_mps = level ? v : v * std::cos(pitch);
      seg.duration_s = len / seg.speed_mps;
      seg.action = action;
      out.push_back(seg);
      pose = end;
      s = next;
    }
  }
  return out;
}

}  // namespace

std::vector<PathSegment> gps_segments(const GpsTransit& g, const Mission& m, const std::string& action) {
  const double z = m.depth_m;
  const double a = g.climb_m;
  const double total = g.length_m;
  const auto depth_at = [&](double s) {
    if (a <= 0.0) return 0.0;
    if (s <= a) return z * (1.0 - s / a);
    if (s >= total - a) return z * (s - (total - a)) / a;
    return 0.0;
  };
  std::vector<PathSegment> out = profiled_segments(pieces(g), g.dubins.start, g.dubins.radius_m, depth_at,
                                                   {a, total - a}, m.vehicle.transit_speed_mps,
                                                   m.vehicle.max_pitch_rad, action);
  // Always one hold, if only of 0 s: where the vehicle reaches the surface (its fix), i.e. after the first segment
  // that ends there (before the first, if it starts there), or at the end.
  PathSegment hold;
  hold.kind = PathSegment::Kind::SurfaceHold;
  hold.activity = Activity::GpsFix;
  hold.duration_s = g.hold_s;
  hold.action = action;
  auto at = out.begin();
  while (at != out.end() && at->end_depth_m != 0.0) ++at;
  if (at == out.end()) {
    hold.start = out.empty() ? g.dubins.start : out.back().end;
  } else if (at->start_depth_m == 0.0) {
    hold.start = at->start;
  } else {
    hold.start = at->end;
    ++at;
  }
  hold.end = hold.start;
  out.insert(at, hold);
  return out;
}

std::vector<PathSegment> rejoin_segments(const Pose2& from, const Pose2& to, double depth_m, const RejoinLimits& limits,
                                         const std::string& action) {
  const double rho = limits.turn_radius_m;
  // The shortest way onto the leg's line at most run_in_m before its start (the longer run-in where it costs
  // less than a metre more): joining the line early is often shorter than turning onto it at the start.
  GpsTransit g;
  double run_in = 0.0;
  g.dubins = dubins_shortest(from, to, rho);
  double best = g.dubins.length_m();
  const int steps = static_cast<int>(std::ceil(std::max(limits.run_in_m, 0.0) / 1.0));
  for (int k = 1; k <= steps; ++k) {
    const double d = limits.run_in_m * k / steps;
    const DubinsPath candidate = dubins_shortest(from, advance(to, 0, rho, -d), rho);
    if (candidate.length_m() + d < best + 1.0) {
      best = std::min(best, candidate.length_m() + d);
      g.dubins = candidate;
      run_in = d;
    }
  }
  g.loop_turn = first_turn(g.dubins.word);
  const double descent = depth_m > 0.0 ? depth_m / std::tan(limits.max_pitch_rad) : 0.0;
  const double d_total = g.dubins.length_m() + run_in;
  if (d_total < descent) g.loops = static_cast<int>(std::ceil((descent - d_total) / (kTwoPi * rho) - 1e-12));
  const double total = d_total + g.loops * kTwoPi * rho;
  const auto depth_at = [&](double s) {
    if (descent <= 0.0) return std::max(depth_m, 0.0);
    return s <= total - descent ? 0.0 : depth_m * (s - (total - descent)) / descent;
  };
  std::vector<Piece> ps = pieces(g);
  ps.push_back({0, run_in});
  return profiled_segments(ps, from, rho, depth_at, {total - descent}, limits.speed_mps, limits.max_pitch_rad, action);
}

}  // namespace auvplan::generator
