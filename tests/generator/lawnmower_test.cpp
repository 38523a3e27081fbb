#include "generator/lawnmower.hpp"

#include <doctest/doctest.h>

#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("the baseline lawnmower: one swath apart, no compensation, no fixes") {
  const Mission m = parse_mission(testing::box_mission().dump());
  const Path p = lawnmower_path(m);
  std::vector<const PathSegment*> legs;
  for (const PathSegment& s : p.segments) {
    if (s.sonar_on()) legs.push_back(&s);
    CHECK(s.start_depth_m == 10.0);
    CHECK(s.activity != Activity::GpsFix);
  }
  REQUIRE(legs.size() == 3);  // ceil(300 / 112)
  CHECK(legs[0]->start.x_m == doctest::Approx(56.0));
  CHECK(legs[1]->start.x_m == doctest::Approx(168.0));
  CHECK(legs[2]->start.x_m == doctest::Approx(280.0));
  CHECK(legs[0]->length_m == doctest::Approx(350.0));
  CHECK(legs[1]->start.y_m == doctest::Approx(350.0));  // flown back south
}

}  // namespace
}  // namespace auvplan::generator
