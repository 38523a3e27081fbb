#include "verify/rational.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

using auvplan::model::Number;
using auvplan::verify::DivisionByZero;
using auvplan::verify::Rational;

namespace {
Rational dec(const char* text) {
  return Rational(Number::parse(text));
}
}  // namespace

TEST_CASE("a Number converts exactly") {
  const Rational r = dec("31.08");
  CHECK(r.numerator() == "777");
  CHECK(r.denominator() == "25");
  CHECK(r.to_string() == "31.08");
  CHECK(dec("-12.5e2").to_string() == "-1250");
  CHECK(dec("2.5e-3").to_string() == "0.0025");
  CHECK(dec("0").to_string() == "0");
  CHECK(dec("1e30").to_string() == "1000000000000000000000000000000");
  // Either side of the int64 fast path.
  CHECK(dec("999999999999999999").to_string() == "999999999999999999");
  CHECK(dec("9999999999999999999").to_string() == "9999999999999999999");
  CHECK(dec("-0.000000000000000001").to_string() == "-0.000000000000000001");
  CHECK(dec("0.0000000000000000001").to_string() == "0.0000000000000000001");
  CHECK(dec("123456789.123456789").numerator() == "123456789123456789");
  CHECK(dec("12e16").to_string() == "120000000000000000");
  CHECK(dec("12e17").to_string() == "1200000000000000000");
}

TEST_CASE("arithmetic is exact where double is not") {
  CHECK(dec("0.1") + dec("0.2") == dec("0.3"));
  CHECK((dec("0.1") + dec("0.2")).to_string() == "0.3");
  CHECK(dec("356.27") + Rational(2) * dec("6.31") == dec("368.89"));
  CHECK(((dec("356.27") + Rational(2) * dec("6.31")) / dec("1.2")).to_string() == "36889/120 (~307.408333)");
  CHECK((Rational(1) / Rational(3)) * Rational(3) == Rational(1));
  CHECK((dec("5") - dec("7.5")).to_string() == "-2.5");
  CHECK((-dec("0.05")).to_string() == "-0.05");
  CHECK((Rational(-2) / Rational(3)).to_string() == "-2/3 (~-0.666667)");
  CHECK((Rational(1) / Rational(8)).to_string() == "0.125");
  CHECK((Rational(1) / Rational(8)).exact_string() == "0.125");
  CHECK((Rational(-2) / Rational(3)).exact_string() == "-2/3");
}

TEST_CASE("comparisons") {
  CHECK(dec("100") < dec("104.2"));
  CHECK(dec("104.2") > dec("100"));
  CHECK(dec("1.50") == dec("1.5"));
  CHECK(dec("-1") < Rational(0));
  CHECK(Rational(1) / Rational(3) < dec("0.3333334"));
  CHECK(Rational(1) / Rational(3) > dec("0.3333333"));
  CHECK(dec("2") <= Rational(2));
  CHECK(dec("2") >= Rational(2));
  CHECK(dec("2") != dec("2.0000001"));
}

TEST_CASE("division by zero throws") {
  CHECK_THROWS_AS(Rational(1) / Rational(0), DivisionByZero);
  CHECK_THROWS_AS(Rational::fraction("1", "0"), std::invalid_argument);
  CHECK_THROWS_AS(Rational::fraction("1x", "2"), std::invalid_argument);
  CHECK_THROWS_AS(Rational::fraction("", "2"), std::invalid_argument);
}

TEST_CASE("fractions are reduced, sign on the numerator") {
  const Rational r = Rational::fraction("6", "-4");
  CHECK(r.numerator() == "-3");
  CHECK(r.denominator() == "2");
  CHECK(r.sign() == -1);
  CHECK(Rational().is_zero());
  CHECK(Rational().sign() == 0);
  CHECK_FALSE((Rational(1) / Rational(3)).is_finite_decimal());
  CHECK((Rational(1) / Rational(20)).is_finite_decimal());
}

TEST_CASE("conversion to double") {
  CHECK(dec("31.08").to_double() == 31.08);
  CHECK((Rational(1) / Rational(3)).to_double() == 1.0 / 3.0);
  CHECK(dec("-1250").to_double() == -1250.0);
  CHECK(dec("0.1").to_double() == 0.1);
}

TEST_CASE("copies are independent, moved-from objects can be reassigned") {
  Rational a = dec("1.5");
  Rational b = a;
  b += Rational(1);
  CHECK(a.to_string() == "1.5");
  CHECK(b.to_string() == "2.5");
  Rational c = std::move(b);
  b = Rational(7);
  CHECK(b == Rational(7));
  CHECK(c.to_string() == "2.5");
}

TEST_CASE("values move between the inline and the big form without changing") {
  const Rational max = Rational::fraction("9223372036854775807", "1");  // 2^63 - 1: the largest inline numerator
  const Rational beyond = max + Rational(1);                            // 2^63: big
  CHECK(beyond.to_string() == "9223372036854775808");
  CHECK(beyond - Rational(1) == max);  // back inline, equal to the inline value
  CHECK(beyond > max);
  CHECK(-beyond < -max);
  CHECK((max * max).to_string() == "85070591730234615847396907784232501249");
  CHECK((max * max) / max == max);
  CHECK(Rational(std::numeric_limits<std::int64_t>::min()).to_string() == "-9223372036854775808");
  CHECK(Rational(std::numeric_limits<std::int64_t>::min()) + Rational(1) == -max);
  // Denominators: 1 / (2^63 - 1) inline, its square big, the product of the two back to 1.
  const Rational tiny = Rational(1) / max;
  CHECK(tiny.denominator() == "9223372036854775807");
  CHECK((tiny * tiny).denominator() == "85070591730234615847396907784232501249");
  CHECK(tiny * tiny * max * max == Rational(1));
  CHECK(max.bits() == 63);
  CHECK(beyond.bits() == 64);
  CHECK(Rational(0).bits() == 0);
  CHECK(Rational(-5).sign() == -1);
  CHECK((Rational(3) / Rational(-6)).to_string() == "-0.5");
  CHECK((Rational(3) / Rational(-6)).denominator() == "2");
}

TEST_CASE("the nearest double, inline and big") {
  CHECK(dec("0.1").to_double() == 0.1);
  CHECK((Rational(1) / Rational(3)).to_double() == 1.0 / 3.0);
  CHECK(Rational::fraction("9223372036854775807", "3").to_double() == 3074457345618258602.0);
  CHECK(Rational::fraction("1", "100000000000000000000000").to_double() == 1e-23);
}

TEST_CASE("a copy assigned over another value, and a moved-from value reused") {
  Rational a = Rational::fraction("100000000000000000000000", "7");  // big
  const Rational b = dec("2.5");                                     // inline
  a = b;
  CHECK(a == b);
  Rational c = dec("1.5");
  c = Rational::fraction("100000000000000000000000", "7");
  CHECK(c.numerator() == "100000000000000000000000");
  Rational d = std::move(c);
  c = Rational(4);
  CHECK(c == Rational(4));
  CHECK(d.denominator() == "7");
}
