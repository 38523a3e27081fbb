// Swaths from a recorded trajectory: only sonar-on legs image, each leg is one strip, true and estimated tracks differ.
#include <doctest/doctest.h>

#include <cmath>

#include "sim/coverage.hpp"
#include "sim/swaths.hpp"

namespace {

using namespace auvplan::sim;

TrajectorySample sample(double t, double x, double y, double heading, std::size_t segment, bool sonar,
                        double est_offset_y = 0.0) {
  TrajectorySample s;
  s.time_s = t;
  s.true_x_m = x;
  s.true_y_m = y;
  s.true_heading_rad = heading;
  s.est_x_m = x;
  s.est_y_m = y + est_offset_y;
  s.est_heading_rad = heading;
  s.segment = segment;
  s.sonar_on = sonar;
  return s;
}

}  // namespace

TEST_CASE("one strip per sonar-on leg, ending where the sonar switched off; turns image nothing") {
  Trajectory t;
  for (int i = 0; i <= 100; ++i) t.samples.push_back(sample(i, 2.0 * i, 0.0, 0.0, 0, true, 0.05 * i));
  // A turn (sonar off), then a leg back west at y = 100.
  for (int i = 0; i < 10; ++i) {
    t.samples.push_back(sample(101 + i, 200.0 + 5 * std::sin(i * 0.3), 10.0 * i, 1.5, 1, false, 5.0));
  }
  for (int i = 0; i <= 50; ++i) t.samples.push_back(sample(111 + i, 200.0 - 4.0 * i, 100.0, M_PI, 2, true));
  t.samples.push_back(sample(162, 0.0, 110.0, M_PI, 3, false));

  const SwathParams params{30.0, 0.0, 5.0};
  const auto swaths = swath_polygons(t, params, TrackSource::True);
  REQUIRE(swaths.size() == 2);
  // Leg 1 from x = 0 to x = 200 (the turn's first sample at x = 200 ends it), leg 2 from x = 200 to x = 0.
  CHECK(std::abs(signed_area(swaths[0])) == doctest::Approx(200.0 * 60.0));
  CHECK(std::abs(signed_area(swaths[1])) == doctest::Approx(200.0 * 60.0));
  CHECK(signed_area(swaths[0]) > 0.0);  // counter-clockwise
  CHECK(signed_area(swaths[1]) > 0.0);
  // Thinned to at least 5 m spacing: x = 0, 6, ..., 192 and the end at 200 (replacing 198, closer than 2.5 m).
  CHECK(swaths[0].size() == 2 * 34);

  // The estimated track of leg 1 drifts north by 5 m over the leg: the estimate believes it imaged a sheared strip,
  // which leaves a 0.5 x 200 x 5 m^2 triangle of the strip's own area uncovered.
  const Ring area = {{0, -30}, {200, -30}, {200, 30}, {0, 30}};
  const double true_cover = compute_coverage(area, swaths).covered_m2;
  const double est_cover = compute_coverage(area, swath_polygons(t, params, TrackSource::Estimated)).covered_m2;
  CHECK(true_cover == doctest::Approx(200.0 * 60.0));
  CHECK(est_cover == doctest::Approx(200.0 * 60.0 - 0.5 * 200.0 * 5.0));
}
