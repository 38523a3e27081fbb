// The lane model's overlaps measured from the layout's waypoints (planner/system/lane_geometry_check.cpp).
#include "planner/system/lane_geometry_check.hpp"

#include <doctest/doctest.h>

#include <string>

#include "generator/lane_problem.hpp"
#include "generator/rounding.hpp"

namespace auvplan::system {
namespace {

generator::Mission coverage_example() {
  return generator::load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350.json");
}

TEST_CASE("lane geometry: the generator's overlaps hold against the waypoints, rounded down by at most 0.01 m") {
  const generator::Mission m = coverage_example();
  for (const auto split :
       {generator::LaneLayoutOptions::Split::Parallel, generator::LaneLayoutOptions::Split::Joined}) {
    for (int extra = 0; extra <= 3; ++extra) {
      CAPTURE(extra);
      const generator::GeneratedProblem g = generate_lane_problem(m, {split, extra});
      const LaneGeometryCheck c = check_lane_geometry(m, g);
      CAPTURE(c.first_violation);
      CHECK(c.holds);
      CHECK(c.first_violation.empty());
      CHECK(c.overlaps_checked == 3 * g.data.legs.size() + 3);
      CHECK(c.least_margin_m >= 0.0);
      CHECK(c.least_margin_m < 0.01 + 1e-9);  // the decimals' rounding down, nothing more
    }
  }
}

TEST_CASE("lane geometry: a stated overlap the layout does not have is refused, naming the leg and the place") {
  const generator::Mission m = coverage_example();
  generator::GeneratedProblem g = generate_lane_problem(m);
  auto& stated = g.data.legs[2].lane.overlap_end;
  stated = generator::to_number(stated.value() + 0.05, 2);
  const LaneGeometryCheck c = check_lane_geometry(m, g);
  CHECK_FALSE(c.holds);
  CHECK(c.least_margin_m < -0.03);
  CHECK(c.first_violation.find("leg " + g.data.legs[2].a + " -> " + g.data.legs[2].b + ": overlap at its end ") == 0);

  // A leg moved 1 m across: its lanes change on both sides (one wider, one narrower than stated).
  g = generate_lane_problem(m);
  for (auto& w : g.layout.waypoints) {
    if (w.name == g.data.legs[1].a || w.name == g.data.legs[1].b) {
      w.position.x_m += g.layout.across.x_m;
      w.position.y_m += g.layout.across.y_m;
    }
  }
  const LaneGeometryCheck moved = check_lane_geometry(m, g);
  CHECK_FALSE(moved.holds);
  CHECK(moved.first_violation.find("leg " + g.data.legs[1].a) == 0);

  // A leg shortened at its end: it no longer runs the rectangle's length.
  g = generate_lane_problem(m);
  for (auto& w : g.layout.waypoints) {
    if (w.name == g.data.legs[0].b) {
      w.position.x_m -= 5.0 * g.layout.along.x_m;
      w.position.y_m -= 5.0 * g.layout.along.y_m;
    }
  }
  const LaneGeometryCheck shortened = check_lane_geometry(m, g);
  CHECK_FALSE(shortened.holds);
  CHECK(shortened.first_violation.find("does not run the rectangle's length") != std::string::npos);
}

}  // namespace
}  // namespace auvplan::system
