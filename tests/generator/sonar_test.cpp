#include "generator/sonar.hpp"

#include <doctest/doctest.h>

namespace auvplan::generator {
namespace {

TEST_CASE("the range is where the POD falls below k outside the peak; the nadir gap is ignored") {
  const std::vector<PodPoint> curve{{0, 0.1}, {5, 1.0}, {30, 0.9}, {60, 0.3}};
  CHECK(range_from_pod(curve, 0.9) == doctest::Approx(30.0));
  CHECK(range_from_pod(curve, 0.6) == doctest::Approx(45.0));
  CHECK(range_from_pod(curve, 0.2) == doctest::Approx(60.0));  // still above at the last point
  CHECK(range_from_pod(curve, 1.01) < 0.0);                    // never reached
}

}  // namespace
}  // namespace auvplan::generator
