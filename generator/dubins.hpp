#pragma once
// Dubins shortest paths for a vehicle with a minimum turning radius (section 5-2): the six words LSL, LSR, RSL, RSR,
// RLR and LRL (Dubins 1957; formulas as in Shkel & Lumelsky 2001).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "generator/path.hpp"

namespace auvplan::generator {

enum class DubinsWord { LSL, LSR, RSL, RSR, RLR, LRL };
inline constexpr std::array<DubinsWord, 6> kDubinsWords{DubinsWord::LSL, DubinsWord::LSR, DubinsWord::RSL,
                                                        DubinsWord::RSR, DubinsWord::RLR, DubinsWord::LRL};
std::string to_string(DubinsWord word);

struct DubinsPath {
  Pose2 start;
  double radius_m = 1.0;
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> lengths_m{};  // the three pieces, metres

  double length_m() const { return lengths_m[0] + lengths_m[1] + lengths_m[2]; }
  double turning_length_m() const;   // on the arcs
  double straight_length_m() const;  // on the straight piece (0 for RLR / LRL)
  Pose2 at(double s_m) const;        // pose after s_m metres, clamped to [0, length]
  Pose2 end() const { return at(length_m()); }
};

// The path of one word from a to b, or nullopt when that word has no solution for this pair.
std::optional<DubinsPath> dubins_word(const Pose2& a, const Pose2& b, double radius_m, DubinsWord word);
// The shortest of the six words.
DubinsPath dubins_shortest(const Pose2& a, const Pose2& b, double radius_m);

// Pose after moving `s_m` along a straight line (turn = 0), a left arc (+1) or a right arc (-1) of `radius_m`.
Pose2 advance(const Pose2& p, int turn, double radius_m, double s_m);

// The path's pieces as straight and arc segments at a constant depth (zero-length pieces are left out).
std::vector<PathSegment> to_segments(const DubinsPath& path, double depth_m, double speed_mps, Activity activity,
                                     const std::string& action);

}  // namespace auvplan::generator
