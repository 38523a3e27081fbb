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

// beyond_from cuts a row of doubles sorted ascending (the checker's dominance groups, by g): only where the doubles
// are farther apart than both rounding errors, so every exact value from the cut on is above the other one.
TEST_CASE("beyond_from: far apart doubles cut, near equal ones leave the exact values to decide") {
  using auvplan::verify::beyond_from;
  CHECK(beyond_from(2.0, 1.0));
  CHECK(beyond_from(1e-200, 0.0));
  CHECK_FALSE(beyond_from(1.0, 2.0));
  CHECK_FALSE(beyond_from(1.0, 1.0));
  CHECK_FALSE(beyond_from(-1.0, -2.0));  // negative: never (the argument needs a, b >= 0)
  CHECK_FALSE(beyond_from(INFINITY, 1.0));
  CHECK_FALSE(beyond_from(std::nan(""), 1.0));
  CHECK_FALSE(beyond_from(1.0, std::nan("")));
  // 0.1 + 0.2 in doubles is above 0.3, but the exact sum equals 0.3: no cut, and the exact comparison says <=.
  const Rational sum = dec("0.1") + dec("0.2");
  const Rational third = dec("0.3");
  const double da = 0.1 + 0.2, db = 0.3;
  REQUIRE(da > db);
  CHECK_FALSE(beyond_from(da, db));
  CHECK(exact_less_equal(sum, da, third, db));
  // 1 + 10^-20 has the double 1: no cut against 1, and exactly it is above 1.
  const Rational above = Rational(1) + Rational(1) / Rational::fraction("100000000000000000000", "1");
  CHECK_FALSE(beyond_from(above.to_double(), 1.0));
  CHECK_FALSE(exact_less_equal(above, above.to_double(), Rational(1), 1.0));
  // Every value from a cut on in an ascending row is beyond too, and exactly greater.
  const char* row[] = {"2259.85", "2259.850000001", "2260", "1e300"};
  const Rational bound = dec("2259.849");
  bool cut = false;
  for (const char* text : row) {
    const Rational v = dec(text);
    cut = cut || beyond_from(v.to_double(), bound.to_double());
    if (cut) {
      CHECK(beyond_from(v.to_double(), bound.to_double()));
      CHECK(v > bound);
    }
  }
  CHECK(cut);
}
