// The exact binomial interval against closed forms: at 0 or n successes one bound is (alpha/2)^(1/n) away from 0 or 1.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "sim/confidence.hpp"

using auvplan::sim::clopper_pearson_95;

TEST_CASE("Clopper-Pearson 95 % intervals") {
  const auto none = clopper_pearson_95(0, 10);
  CHECK(none.first == 0.0);
  CHECK(none.second == doctest::Approx(1.0 - std::pow(0.025, 0.1)).epsilon(1e-9));  // 0.30850
  const auto all = clopper_pearson_95(10, 10);
  CHECK(all.first == doctest::Approx(std::pow(0.025, 0.1)).epsilon(1e-9));  // 0.69150
  CHECK(all.second == 1.0);
  const auto half = clopper_pearson_95(5, 10);  // symmetric about 0.5
  CHECK(half.first == doctest::Approx(0.187086).epsilon(1e-5));
  CHECK(half.second == doctest::Approx(1.0 - half.first).epsilon(1e-9));
  const auto target = clopper_pearson_95(97, 100);  // the issue-6 target's count: the interval reaches below 97 %
  CHECK(target.first == doctest::Approx(0.914824).epsilon(1e-5));
  CHECK(target.second == doctest::Approx(0.993770).epsilon(1e-5));
  CHECK_THROWS_AS(clopper_pearson_95(3, 2), std::invalid_argument);
  CHECK_THROWS_AS(clopper_pearson_95(0, 0), std::invalid_argument);
}
