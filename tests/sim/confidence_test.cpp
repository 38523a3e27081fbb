// The exact binomial interval against closed forms: at 0 or n successes one bound is (alpha/2)^(1/n) away from 0 or 1.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "sim/confidence.hpp"

using auvplan::sim::clopper_pearson_95;
using auvplan::sim::clopper_pearson_upper_95;
using auvplan::sim::runs_needed_for_bound_95;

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

TEST_CASE("Clopper-Pearson one-sided 95 % upper bounds on a failure rate") {
  // No failure: the bound solves (1 - p)^n = 0.05.
  CHECK(clopper_pearson_upper_95(0, 10) == doctest::Approx(1.0 - std::pow(0.05, 0.1)).epsilon(1e-9));  // 0.25887
  CHECK(clopper_pearson_upper_95(1, 100) == doctest::Approx(0.0465598).epsilon(1e-5));  // binomial cdf(1) = 0.05
  CHECK(clopper_pearson_upper_95(3, 200) == doctest::Approx(0.0383097).epsilon(1e-5));
  CHECK(clopper_pearson_upper_95(10, 10) == 1.0);
  // One-sided at 95 % lies below the two-sided 95 % interval's upper end (which is one-sided at 97.5 %).
  CHECK(clopper_pearson_upper_95(2, 50) < 1.0 - clopper_pearson_95(48, 50).first);
  CHECK_THROWS_AS(clopper_pearson_upper_95(-1, 2), std::invalid_argument);
  CHECK_THROWS_AS(clopper_pearson_upper_95(0, 0), std::invalid_argument);
}

TEST_CASE("Runs needed, all without a failure, for a 95 % bound on the failure rate") {
  // The claim: fewer than 0.1 % of missions miss at 95 % confidence needs 2995 runs (2994 give 0.100008 %).
  CHECK(runs_needed_for_bound_95(0.001) == 2995);
  CHECK(clopper_pearson_upper_95(0, 2995) <= 0.001);
  CHECK(clopper_pearson_upper_95(0, 2994) > 0.001);
  CHECK(runs_needed_for_bound_95(0.05) == 59);  // the "rule of three": about 3 / rate
  CHECK(runs_needed_for_bound_95(0.5) == 5);    // 0.5^5 = 0.031 <= 0.05 < 0.5^4
  CHECK_THROWS_AS(runs_needed_for_bound_95(0.0), std::invalid_argument);
  CHECK_THROWS_AS(runs_needed_for_bound_95(1.0), std::invalid_argument);
}
