#include "generator/dubins.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace auvplan::generator {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double mod2pi(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  // Rounding can turn "no turn" into a full circle (2 pi - 1e-16); a full turn is never part of a shortest path.
  if (r >= kTwoPi - 1e-9) r = 0.0;
  return r;
}

// The turn direction of each piece: +1 left, -1 right, 0 straight.
std::array<int, 3> turns(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return {1, 0, 1};
    case DubinsWord::LSR: return {1, 0, -1};
    case DubinsWord::RSL: return {-1, 0, 1};
    case DubinsWord::RSR: return {-1, 0, -1};
    case DubinsWord::RLR: return {-1, 1, -1};
    case DubinsWord::LRL: return {1, -1, 1};
  }
  return {0, 0, 0};
}

bool centred(double y, double x) { return std::hypot(x, y) < 1e-9; }

// Normalised (t, p, q) for the word, given d = distance / radius and the headings alpha, beta relative to the line
// from a to b; nullopt when infeasible.
std::optional<std::array<double, 3>> normalised(DubinsWord word, double d, double alpha, double beta) {
  const double sa = std::sin(alpha), sb = std::sin(beta), ca = std::cos(alpha), cb = std::cos(beta);
  const double cab = std::cos(alpha - beta);
  switch (word) {
    case DubinsWord::LSL: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
      if (p2 < -1e-9) return std::nullopt;
      // The straight piece's direction; when the two circles coincide (p = 0) it is undefined and the path is
      // one arc (t = 0), which atan2(0, 0) would not give reliably.
      const double theta = centred(cb - ca, d + sa - sb) ? alpha : std::atan2(cb - ca, d + sa - sb);
      return std::array{mod2pi(theta - alpha), std::sqrt(std::max(p2, 0.0)), mod2pi(beta - theta)};
    }
    case DubinsWord::RSR: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
      if (p2 < -1e-9) return std::nullopt;
      const double theta = centred(ca - cb, d - sa + sb) ? alpha : std::atan2(ca - cb, d - sa + sb);
      return std::array{mod2pi(alpha - theta), std::sqrt(std::max(p2, 0.0)), mod2pi(theta - beta)};
    }
    case DubinsWord::LSR: {
      const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
      if (p2 < -1e-9) return std::nullopt;
      const double p = std::sqrt(std::max(p2, 0.0));
      const double theta = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      return std::array{mod2pi(theta - alpha), p, mod2pi(theta - beta)};
    }
    case DubinsWord::RSL: {
      const double p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
      if (p2 < -1e-9) return std::nullopt;
      const double p = std::sqrt(std::max(p2, 0.0));
      const double theta = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      return std::array{mod2pi(alpha - theta), p, mod2pi(beta - theta)};
    }
    case DubinsWord::RLR: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
      if (std::abs(c) > 1.0) return std::nullopt;
      const double p = mod2pi(kTwoPi - std::acos(c));
      const double t = mod2pi(alpha - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
      return std::array{t, p, mod2pi(alpha - beta - t + p)};
    }
    case DubinsWord::LRL: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
      if (std::abs(c) > 1.0) return std::nullopt;
      const double p = mod2pi(kTwoPi - std::acos(c));
      const double t = mod2pi(-alpha - std::atan2(ca - cb, d + sa - sb) + p / 2.0);
      return std::array{t, p, mod2pi(beta - alpha - t + p)};
    }
  }
  return std::nullopt;
}

}  // namespace

std::string to_string(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return "LSL";
    case DubinsWord::LSR: return "LSR";
    case DubinsWord::RSL: return "RSL";
    case DubinsWord::RSR: return "RSR";
    case DubinsWord::RLR: return "RLR";
    case DubinsWord::LRL: return "LRL";
  }
  return "?";
}

Pose2 advance(const Pose2& p, int turn, double radius_m, double s_m) {
  if (turn == 0) {
    return Pose2{p.x_m + s_m * std::cos(p.heading_rad), p.y_m + s_m * std::sin(p.heading_rad), p.heading_rad};
  }
  const double side = static_cast<double>(turn);  // centre to the left (+1) or right (-1)
  const double cx = p.x_m - side * radius_m * std::sin(p.heading_rad);
  const double cy = p.y_m + side * radius_m * std::cos(p.heading_rad);
  const double h = p.heading_rad + side * s_m / radius_m;
  return Pose2{cx + side * radius_m * std::sin(h), cy - side * radius_m * std::cos(h), h};
}

double DubinsPath::turning_length_m() const {
  const auto t = turns(word);
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (t[static_cast<std::size_t>(i)] != 0) s += lengths_m[static_cast<std::size_t>(i)];
  }
  return s;
}

double DubinsPath::straight_length_m() const { return length_m() - turning_length_m(); }

Pose2 DubinsPath::at(double s_m) const {
  const auto t = turns(word);
  Pose2 p = start;
  double remaining = std::max(0.0, s_m);
  for (std::size_t i = 0; i < 3; ++i) {
    const double piece = std::min(remaining, lengths_m[i]);
    p = advance(p, t[i], radius_m, piece);
    remaining -= piece;
  }
  return p;
}

std::optional<DubinsPath> dubins_word(const Pose2& a, const Pose2& b, double radius_m, DubinsWord word) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double d = std::hypot(dx, dy) / radius_m;
  const double phi = d > 0.0 ? std::atan2(dy, dx) : 0.0;
  const double alpha = mod2pi(a.heading_rad - phi);
  const double beta = mod2pi(b.heading_rad - phi);
  const auto n = normalised(word, d, alpha, beta);
  if (!n) return std::nullopt;
  DubinsPath path;
  path.start = a;
  path.radius_m = radius_m;
  path.word = word;
  for (std::size_t i = 0; i < 3; ++i) path.lengths_m[i] = (*n)[i] * radius_m;
  return path;
}

DubinsPath dubins_shortest(const Pose2& a, const Pose2& b, double radius_m) {
  std::optional<DubinsPath> best;
  for (DubinsWord w : kDubinsWords) {
    auto p = dubins_word(a, b, radius_m, w);
    if (p && (!best || p->length_m() < best->length_m() - 1e-12)) best = p;
  }
  // LSL and RSR cannot both be infeasible: the sum of their p^2 is 4 + 2d^2 - 4cos(alpha - beta) >= 0.
  return *best;
}

std::vector<PathSegment> to_segments(const DubinsPath& path, double depth_m, double speed_mps, Activity activity,
                                     const std::string& action) {
  const auto t = turns(path.word);
  std::vector<PathSegment> out;
  Pose2 p = path.start;
  for (std::size_t i = 0; i < 3; ++i) {
    const double s = path.lengths_m[i];
    const Pose2 q = advance(p, t[i], path.radius_m, s);
    if (s > 1e-9) {
      PathSegment seg;
      seg.kind = t[i] == 0 ? PathSegment::Kind::Straight : PathSegment::Kind::Arc;
      seg.activity = activity;
      seg.start = p;
      seg.end = q;
      seg.start_depth_m = depth_m;
      seg.end_depth_m = depth_m;
      if (t[i] != 0) {
        seg.signed_radius_m = t[i] * path.radius_m;
        seg.centre_x_m = p.x_m - t[i] * path.radius_m * std::sin(p.heading_rad);
        seg.centre_y_m = p.y_m + t[i] * path.radius_m * std::cos(p.heading_rad);
      }
      seg.length_m = s;
      seg.speed_mps = speed_mps;
      seg.duration_s = s / speed_mps;
      seg.action = action;
      out.push_back(seg);
    }
    p = q;
  }
  return out;
}

}  // namespace auvplan::generator
