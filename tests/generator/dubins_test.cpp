#include "generator/dubins.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <doctest/doctest.h>

namespace auvplan::generator {
namespace {

constexpr double kPi = std::numbers::pi;

double heading_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

void check_reaches(const DubinsPath& p, const Pose2& goal) {
  const Pose2 e = p.end();
  CHECK(e.x_m == doctest::Approx(goal.x_m).epsilon(1e-9).scale(100));
  CHECK(e.y_m == doctest::Approx(goal.y_m).epsilon(1e-9).scale(100));
  CHECK(heading_error(e.heading_rad, goal.heading_rad) < 1e-7);
}

TEST_CASE("straight ahead is a zero-turn LSL of the distance") {
  const DubinsPath p = dubins_shortest({0, 0, 0}, {100, 0, 0}, 10.0);
  CHECK(p.length_m() == doctest::Approx(100.0));
  CHECK(p.turning_length_m() == doctest::Approx(0.0));
  check_reaches(p, {100, 0, 0});
}

TEST_CASE("a U-turn onto the adjacent leg 2r away is a half circle") {
  const double r = 10.0;
  const DubinsPath p = dubins_shortest({0, 0, 0}, {0, 2 * r, kPi}, r);
  CHECK(p.word == DubinsWord::LSL);
  CHECK(p.length_m() == doctest::Approx(kPi * r));
  check_reaches(p, {0, 2 * r, kPi});
}

TEST_CASE("a U-turn onto a leg 4r away: quarter, 2r straight, quarter = (pi + 2) r") {
  const double r = 7.5;
  const DubinsPath p = dubins_shortest({0, 0, 0}, {0, 4 * r, kPi}, r);
  CHECK(p.length_m() == doctest::Approx((kPi + 2.0) * r));
  CHECK(p.straight_length_m() == doctest::Approx(2.0 * r));
  check_reaches(p, {0, 4 * r, kPi});
}

TEST_CASE("reversing on the spot takes three arcs of 7 pi r / 3 (CCC)") {
  // Derived geometrically: arcs of pi/3, 5 pi/3 and pi/3 on circles whose centres form an equilateral triangle.
  const double r = 10.0;
  const DubinsPath p = dubins_shortest({0, 0, 0}, {0, 0, kPi}, r);
  CHECK((p.word == DubinsWord::LRL || p.word == DubinsWord::RLR));
  CHECK(p.length_m() == doctest::Approx(7.0 * kPi * r / 3.0));
  CHECK(p.straight_length_m() == doctest::Approx(0.0));
  check_reaches(p, {0, 0, kPi});
}

TEST_CASE("a quarter turn to a point on the turning circle is one arc") {
  const double r = 5.0;
  const DubinsPath right = dubins_shortest({0, 0, kPi / 2}, {r, r, 0}, r);
  CHECK(right.length_m() == doctest::Approx(kPi * r / 2.0));
  CHECK(right.straight_length_m() == doctest::Approx(0.0).scale(1));
  check_reaches(right, {r, r, 0});
}

TEST_CASE("start and goal on one turning circle: a single arc, whichever way the rounding falls") {
  const double r = 10.0;
  for (int k = 1; k < 12; ++k) {
    const double a = k * kPi / 6.0;  // arc angle on the left circle centred at (0, r)
    const Pose2 goal{r * std::sin(a), r - r * std::cos(a), a};
    CHECK(dubins_shortest({0, 0, 0}, goal, r).length_m() == doctest::Approx(a * r));
    const Pose2 right_goal{r * std::sin(a), -(r - r * std::cos(a)), -a};
    CHECK(dubins_shortest({0, 0, 0}, right_goal, r).length_m() == doctest::Approx(a * r));
  }
}

TEST_CASE("every feasible word ends at the goal pose and the shortest is the minimum (random configurations)") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-60.0, 60.0), ang(-kPi, kPi);
  int feasible[6] = {0, 0, 0, 0, 0, 0};
  for (int trial = 0; trial < 400; ++trial) {
    const Pose2 a{pos(rng), pos(rng), ang(rng)};
    const Pose2 b{pos(rng) / (trial % 4 == 0 ? 10.0 : 1.0), pos(rng) / (trial % 4 == 0 ? 10.0 : 1.0), ang(rng)};
    const double r = 5.0 + (trial % 5) * 3.0;
    const DubinsPath best = dubins_shortest(a, b, r);
    for (std::size_t w = 0; w < kDubinsWords.size(); ++w) {
      const auto p = dubins_word(a, b, r, kDubinsWords[w]);
      if (!p) continue;
      ++feasible[w];
      check_reaches(*p, b);
      CHECK(best.length_m() <= p->length_m() + 1e-9);
      CHECK(p->length_m() >= std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) - 1e-9);
    }
  }
  for (int count : feasible) CHECK(count > 0);  // each of the six words was exercised
}

TEST_CASE("segments are continuous in position and heading and sum to the path length") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-40.0, 40.0), ang(-kPi, kPi);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose2 a{pos(rng), pos(rng), ang(rng)}, b{pos(rng), pos(rng), ang(rng)};
    const DubinsPath p = dubins_shortest(a, b, 8.0);
    const auto segs = to_segments(p, 12.0, 2.0, Activity::Transit, "(transit a b)");
    double total = 0.0;
    Pose2 at = a;
    for (const PathSegment& s : segs) {
      CHECK(s.start.x_m == doctest::Approx(at.x_m));
      CHECK(s.start.y_m == doctest::Approx(at.y_m));
      CHECK(heading_error(s.start.heading_rad, at.heading_rad) < 1e-9);
      if (s.kind == PathSegment::Kind::Arc) {
        CHECK(std::hypot(s.start.x_m - s.centre_x_m, s.start.y_m - s.centre_y_m) == doctest::Approx(8.0));
        CHECK(std::hypot(s.end.x_m - s.centre_x_m, s.end.y_m - s.centre_y_m) == doctest::Approx(8.0));
      }
      CHECK(s.duration_s == doctest::Approx(s.length_m / 2.0));
      total += s.length_m;
      at = s.end;
    }
    CHECK(total == doctest::Approx(p.length_m()));
    if (!segs.empty()) check_reaches(p, segs.back().end);
  }
}

}  // namespace
}  // namespace auvplan::generator
