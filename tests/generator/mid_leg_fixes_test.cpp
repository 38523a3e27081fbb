#include "generator/mid_leg_fixes.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "generator/gps_path.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

Mission coverage_example() { return load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350.json"); }

TEST_CASE("mid-leg fixes on the 600 x 350 m example: 4 legs, equal overlap, a GPS loop in every leg's middle") {
  const Mission m = coverage_example();
  const MidLegFixPattern p = mid_leg_fix_pattern(m);
  CHECK(p.legs == 4);                                  // floor(350 / 100) + 1
  CHECK(p.overlap_m == doctest::Approx(10.0));         // (400 - 350) / 5
  // The loop's reset: the 1.0 m fix plus 0.05 per metre over the 54.9 m descent (z / tan 20 deg).
  CHECK(p.fix_uncertainty_m == doctest::Approx(1.0 + 0.05 * 20.0 / std::tan(20.0 * M_PI / 180.0)));
  CHECK(p.run_m == doctest::Approx((p.fix_uncertainty_m + 0.05 * 300.0) / 0.95));  // eq. 4-2 at the leg's end
  // The restart overlaps the along-track 3-sigma on both sides of the fix: u_f + 0.05 x the 90 m leg spacing. Eq.
  // 5-1 needs 2 x 54.9 + 20 m: one inserted full turn with it (a loop back b behind is about 2 pi 10 + b long; the
  // 4.2 m that one turn would need is less).
  CHECK(p.restart_back_m == doctest::Approx(p.fix_uncertainty_m + 0.05 * 90.0));
  CHECK(p.restart_back_m > 2.0 * 20.0 / std::tan(20.0 * M_PI / 180.0) + 20.0 - 4.0 * M_PI * 10.0);

  std::vector<const PathSegment*> survey;
  int holds = 0;
  double duration = 0.0;
  for (std::size_t i = 0; i < p.path.segments.size(); ++i) {
    const PathSegment& s = p.path.segments[i];
    duration += s.duration_s;
    if (s.activity == Activity::Survey) survey.push_back(&s);
    if (s.kind == PathSegment::Kind::SurfaceHold) {
      ++holds;
      // Every fix is taken between the two halves of one leg, never in a turn.
      std::size_t before = i, after = i;
      while (p.path.segments[before].activity == Activity::GpsFix) --before;
      while (p.path.segments[after].activity == Activity::GpsFix) ++after;
      CHECK(p.path.segments[before].activity == Activity::Survey);
      CHECK(p.path.segments[after].activity == Activity::Survey);
      CHECK(p.path.segments[before].action == p.path.segments[after].action);
    }
  }
  CHECK(holds == 4);
  REQUIRE(survey.size() == 8);
  const double across[4] = {40.0, 130.0, 220.0, 310.0};  // r - o, then swath - o apart
  for (int leg = 0; leg < 4; ++leg) {
    const PathSegment& first = *survey[2 * leg];
    const PathSegment& second = *survey[2 * leg + 1];
    const bool forward = leg % 2 == 0;
    CHECK(first.start.y_m == doctest::Approx(across[leg]));
    CHECK(second.end.y_m == doctest::Approx(across[leg]));
    CHECK(first.start.x_m == doctest::Approx(forward ? -p.run_m : 600.0 + p.run_m));
    CHECK(first.end.x_m == doctest::Approx(300.0));  // the split is at the leg's middle
    CHECK(second.start.x_m == doctest::Approx(forward ? 300.0 - p.restart_back_m : 300.0 + p.restart_back_m));
    CHECK(second.end.x_m == doctest::Approx(forward ? 600.0 + p.run_m : -p.run_m));
    CHECK(first.length_m == doctest::Approx(300.0 + p.run_m));
    CHECK(second.length_m == doctest::Approx(300.0 + p.run_m + p.restart_back_m));
  }
  // One loop: the Dubins loop back (2 pi 10 + b) plus one inserted turn, climbs at cos(20 deg) of the speed, 10 s.
  const double climb = 20.0 / std::tan(20.0 * M_PI / 180.0);
  const double loop_m = 4.0 * M_PI * 10.0 + p.restart_back_m;
  CHECK(p.loop_time_s == doctest::Approx(2.0 * climb / (1.2 * std::cos(20.0 * M_PI / 180.0)) +
                                         (loop_m - 2.0 * climb) / 1.2 + 10.0));
  CHECK(duration == doctest::Approx(2991.1233).epsilon(1e-6));
}

TEST_CASE("mid-leg fixes: a given restart distance replaces the rule, the legs keep their place") {
  const Mission m = coverage_example();
  const MidLegFixPattern rule = mid_leg_fix_pattern(m);
  const MidLegFixPattern given = mid_leg_fix_pattern(m, MidLegFixOptions{.restart_back_m = 15.0});
  CHECK(given.restart_back_m == 15.0);
  CHECK(given.run_m == rule.run_m);
  CHECK(given.loop_time_s == doctest::Approx(rule.loop_time_s + (15.0 - rule.restart_back_m) / 1.2));
  double survey_rule = 0.0, survey_given = 0.0;
  for (const PathSegment& s : rule.path.segments) survey_rule += s.activity == Activity::Survey ? s.length_m : 0.0;
  for (const PathSegment& s : given.path.segments) survey_given += s.activity == Activity::Survey ? s.length_m : 0.0;
  CHECK(survey_given - survey_rule == doctest::Approx(4.0 * (15.0 - rule.restart_back_m)));  // re-imaged per leg
}

TEST_CASE("mid-leg fixes need a mission that allows GPS fixes and a growth below 1") {
  Mission m = coverage_example();
  m.gps.allowed = false;
  CHECK_THROWS_AS(mid_leg_fix_pattern(m), model::InputError);
  m = coverage_example();
  m.navigation.growth_straight_per_m = 1.0;
  CHECK_THROWS_AS(mid_leg_fix_pattern(m), model::InputError);
}

}  // namespace
}  // namespace auvplan::generator
