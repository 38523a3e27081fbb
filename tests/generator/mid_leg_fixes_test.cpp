#include "generator/mid_leg_fixes.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "generator/gps_path.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

Mission coverage_example() {
  return load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350.json");
}

TEST_CASE("mid-leg fixes on the 600 x 350 m example: 4 legs, tapered lanes, a GPS loop in every leg's middle") {
  const Mission m = coverage_example();
  const MidLegFixPattern p = mid_leg_fix_pattern(m);
  CHECK(p.legs == 4);                           // floor(350 / 100) + 1
  CHECK(p.overlap_m == doctest::Approx(10.0));  // (400 - 350) / 5
  // The loop's reset: the 1.0 m fix plus 0.05 per metre over the 54.9 m descent (z / tan 20 deg).
  CHECK(p.fix_uncertainty_m == doctest::Approx(1.0 + 0.05 * 20.0 / std::tan(20.0 * M_PI / 180.0)));
  // The run-in/out: the along-track 3-sigma at a leg's end, u_f + 0.05 x the 90 m spacing (as the restart).
  CHECK(p.run_m == doctest::Approx(p.fix_uncertainty_m + 0.05 * 90.0));
  // A lane's 20 m of overlap split in proportion to its opening's 3-sigma: the turn's 0.05 x pi 45 m at the joined
  // end, 0.05 x (600 + 3 run) + the turn's at the far end.
  const double joined = 0.05 * M_PI * 45.0, far = 0.05 * (600.0 + 3.0 * p.run_m) + joined;
  CHECK(p.joined_overlap_m == doctest::Approx(20.0 * joined / (joined + far)));
  CHECK(p.joined_overlap_m == doctest::Approx(3.116).epsilon(1e-3));
  CHECK(p.far_overlap_m == doctest::Approx(20.0 - p.joined_overlap_m));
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
  // Lane k is joined at x = 600 for even k. At each end the edges share what the lanes leave: at x = 0 the lanes
  // take far + joined + far, at x = 600 joined + far + joined.
  const double jo = p.joined_overlap_m, fo = p.far_overlap_m;
  double y0[4], y600[4];
  y0[0] = 50.0 - (50.0 - 2 * fo - jo) / 2;
  y600[0] = 50.0 - (50.0 - 2 * jo - fo) / 2;
  for (int k = 0; k < 3; ++k) {
    y0[k + 1] = y0[k] + 100.0 - (k % 2 == 0 ? fo : jo);
    y600[k + 1] = y600[k] + 100.0 - (k % 2 == 0 ? jo : fo);
  }
  CHECK(50.0 - y0[0] == doctest::Approx(y0[3] + 50.0 - 350.0));  // the two edges equal at each end
  CHECK(50.0 - y600[0] == doctest::Approx(y600[3] + 50.0 - 350.0));
  for (int leg = 0; leg < 4; ++leg) {
    CAPTURE(leg);
    const PathSegment& first = *survey[2 * leg];
    const PathSegment& second = *survey[2 * leg + 1];
    const bool forward = leg % 2 == 0;
    // The leg's line: through the first half's start and the second half's end, at y0 / y600 on the area's edges.
    const Pose2 a = first.start, b = second.end;
    const auto y_at = [&](double x) { return a.y_m + (b.y_m - a.y_m) * (x - a.x_m) / (b.x_m - a.x_m); };
    CHECK(y_at(0.0) == doctest::Approx(y0[leg]));
    CHECK(y_at(600.0) == doctest::Approx(y600[leg]));
    // Run-in and run-out of e along the leg beyond the area's edges.
    const double tilt = std::atan2(y600[leg] - y0[leg], 600.0);
    CHECK(a.x_m == doctest::Approx(forward ? -p.run_m : 600.0 + p.run_m));
    CHECK(b.x_m == doctest::Approx(forward ? 600.0 + p.run_m : -p.run_m));
    CHECK(first.end.x_m == doctest::Approx(300.0));  // the split at the leg's middle
    // The second half restarts b behind the split, on the same line.
    CHECK(second.start.y_m == doctest::Approx(y_at(second.start.x_m)));
    CHECK(std::hypot(second.start.x_m - first.end.x_m, second.start.y_m - first.end.y_m) ==
          doctest::Approx(p.restart_back_m));
    CHECK(first.length_m == doctest::Approx((300.0 + p.run_m) / std::cos(tilt)));
    CHECK(second.length_m == doctest::Approx((300.0 + p.run_m) / std::cos(tilt) + p.restart_back_m));
  }
  // One loop: the Dubins loop back (2 pi 10 + b) plus one inserted turn, climbs at cos(20 deg) of the speed, 10 s.
  const double climb = 20.0 / std::tan(20.0 * M_PI / 180.0);
  const double loop_m = 4.0 * M_PI * 10.0 + p.restart_back_m;
  CHECK(p.loop_time_s ==
        doctest::Approx(2.0 * climb / (1.2 * std::cos(20.0 * M_PI / 180.0)) + (loop_m - 2.0 * climb) / 1.2 + 10.0));
  CHECK(duration == doctest::Approx(2935.2025).epsilon(1e-6));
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
