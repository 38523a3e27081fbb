#include "model/number.hpp"

#include <doctest/doctest.h>

#include <stdexcept>

using auvplan::model::Number;

TEST_CASE("decimal text is kept exactly") {
  const Number n = Number::parse("31.08");
  CHECK(n.text() == "31.08");
  CHECK(n.numerator() == "3108");
  CHECK(n.denominator() == "100");
  CHECK(n.value() == doctest::Approx(31.08));
  CHECK(n.canonical() == "31.08");
}

TEST_CASE("equal values compare equal whatever their text") {
  CHECK(Number::parse("1.50") == Number::parse("1.5"));
  CHECK(Number::parse("-0") == Number::parse("0"));
  CHECK(Number::parse(".5") == Number::parse("0.5"));
  CHECK(Number::parse("5.") == Number::parse("5"));
  CHECK(Number::parse("1e3") == Number::parse("1000"));
  CHECK_FALSE(Number::parse("0.1") == Number::parse("0.10001"));
}

TEST_CASE("canonical text has no exponent and no superfluous zeros") {
  CHECK(Number::parse("1200").canonical() == "1200");
  CHECK(Number::parse("-0.050").canonical() == "-0.05");
  CHECK(Number::parse("2.5e-3").canonical() == "0.0025");
  CHECK(Number::parse("0").canonical() == "0");
  CHECK(Number::parse("-0.0").canonical() == "0");
}

TEST_CASE("fractions for negative and large numbers") {
  const Number n = Number::parse("-12.5e2");
  CHECK(n.numerator() == "-1250");
  CHECK(n.denominator() == "1");
  CHECK(n.value() == -1250.0);
  CHECK(Number::parse("1e400").numerator().size() == 401);
}

TEST_CASE("malformed numbers are rejected") {
  CHECK_THROWS_AS(Number::parse(""), std::invalid_argument);
  CHECK_THROWS_AS(Number::parse("."), std::invalid_argument);
  CHECK_THROWS_AS(Number::parse("1.2.3"), std::invalid_argument);
  CHECK_THROWS_AS(Number::parse("1e"), std::invalid_argument);
  CHECK_THROWS_AS(Number::parse("abc"), std::invalid_argument);
  CHECK_THROWS_AS(Number::parse("1e99999"), std::invalid_argument);
}
