// Doubles decide a comparison of rationals only where they are far apart (verify/approx_order.hpp); near equality
// the exact values do, in both directions the doubles would get wrong.
#include "verify/approx_order.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include "model/number.hpp"

using auvplan::model::Number;
using auvplan::verify::approx_order;
using auvplan::verify::exact_equal;
using auvplan::verify::exact_less_equal;
using auvplan::verify::Rational;

namespace {
Rational dec(const char* text) {
  return Rational(Number::parse(text));
}
}  // namespace

TEST_CASE("far apart doubles decide, near ones do not") {
  CHECK(approx_order(1.0, 2.0) == -1);
  CHECK(approx_order(2.0, 1.0) == 1);
  CHECK(approx_order(0.0, 1e-200) == -1);
  CHECK(approx_order(1.0, 1.0 + 1e-15) == 0);
  CHECK(approx_order(0.0, 1e-305) == 0);  // below the margin for numbers of no magnitude
  CHECK(approx_order(std::nan(""), 1.0) == 0);
  CHECK(approx_order(INFINITY, 1.0) == 0);
}

TEST_CASE("where doubles say unequal and the exact values are equal, the exact ones decide") {
  const Rational sum = dec("0.1") + dec("0.2");
  const Rational third = dec("0.3");
  const double da = 0.1 + 0.2, db = 0.3;  // 0.30000000000000004 > 0.3 in doubles
  REQUIRE(da > db);
  CHECK(exact_equal(sum, da, third, db));
  CHECK(exact_less_equal(sum, da, third, db));
  CHECK(exact_less_equal(third, db, sum, da));
}

TEST_CASE("where doubles are equal and the exact values differ, the exact ones decide") {
  const Rational one = Rational(1);
  const Rational above = Rational(1) + Rational(1) / Rational::fraction("100000000000000000000", "1");
  REQUIRE(above.to_double() == 1.0);
  CHECK_FALSE(exact_equal(above, above.to_double(), one, 1.0));
  CHECK(exact_less_equal(one, 1.0, above, above.to_double()));
  CHECK_FALSE(exact_less_equal(above, above.to_double(), one, 1.0));
}

TEST_CASE("far apart values are ordered by their doubles, as exactly") {
  CHECK(exact_less_equal(dec("2259.85"), 2259.85, dec("2260"), 2260.0));
  CHECK_FALSE(exact_less_equal(dec("2260"), 2260.0, dec("2259.85"), 2259.85));
  CHECK_FALSE(exact_equal(dec("1"), 1.0, dec("2"), 2.0));
}
