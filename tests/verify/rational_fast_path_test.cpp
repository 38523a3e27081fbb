// The inline fast paths of Rational (integer operands without a gcd, one gcd for an integer factor, the comparison of
// equal denominators, the inline double and bit length) against the general path: every result must be the same
// value in the same lowest-terms form, and every overflow must fall back to the general path.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "verify/rational.hpp"

using auvplan::verify::Rational;

namespace {

const Rational& huge() {  // big: an operation involving it takes the general (Boost) path
  static const Rational h = Rational::fraction("1000000000000000000000000000000", "1");
  return h;
}
// The same operations routed through the general path: (a + H) op' b - H, with H big.
Rational general_add(const Rational& a, const Rational& b) {
  return ((a + huge()) + b) - huge();
}
Rational general_subtract(const Rational& a, const Rational& b) {
  return ((a + huge()) - b) - huge();
}
Rational general_multiply(const Rational& a, const Rational& b) {
  return ((a * huge()) * b) / huge();
}
Rational general_divide(const Rational& a, const Rational& b) {
  return ((a * huge()) / b) / huge();
}
std::string form(const Rational& r) {
  return r.numerator() + "/" + r.denominator();
}

const std::int64_t kMax = std::numeric_limits<std::int64_t>::max();

}  // namespace

TEST_CASE("integer operands: no gcd, lowest terms kept, overflow to the big form") {
  CHECK(form(Rational(7) + Rational(5)) == "12/1");
  CHECK(form(Rational(7) - Rational(12)) == "-5/1");
  CHECK(form(Rational(-4) * Rational(6)) == "-24/1");
  // A fraction and an integer: (a + n b) / b is already reduced.
  CHECK(form(Rational::fraction("631", "100") + Rational(100)) == "10631/100");
  CHECK(form(Rational(100) - Rational::fraction("631", "100")) == "9369/100");
  CHECK(form(Rational::fraction("1", "3") - Rational(1)) == "-2/3");
  CHECK(form(Rational(0) + Rational::fraction("-5", "7")) == "-5/7");
  // An integer factor: one gcd of it and the denominator.
  CHECK(form(Rational(2) * Rational::fraction("631", "100")) == "631/50");
  CHECK(form(Rational::fraction("1", "2") * Rational(4)) == "2/1");
  CHECK(form(Rational(-3) * Rational::fraction("5", "6")) == "-5/2");
  CHECK(form(Rational(0) * Rational::fraction("7", "3")) == "0/1");
  CHECK(form(Rational::fraction("7", "3") * Rational(0)) == "0/1");
  // Aliasing: x op= x (through a reference: clang warns of a literal self-assignment).
  Rational x(9);
  const Rational& same = x;
  x += same;
  CHECK(form(x) == "18/1");
  x *= same;
  CHECK(form(x) == "324/1");
  x -= same;
  CHECK(form(x) == "0/1");

  // Overflows: the general path gives the exact value (big), and coming back it is inline again.
  const Rational max(kMax);
  CHECK((max + Rational(1)).to_string() == "9223372036854775808");
  CHECK((max + Rational(1)).bits() == 64);
  const Rational min_inline = -max;                                         // -(2^63 - 1): the least inline numerator
  CHECK((min_inline - Rational(1)).to_string() == "-9223372036854775808");  // -2^63 fits int64 but is not inline
  CHECK((min_inline - Rational(1)).bits() == 64);
  CHECK(min_inline - Rational(1) + Rational(1) == min_inline);
  CHECK((max * Rational(2)).to_string() == "18446744073709551614");
  CHECK((Rational(kMax / 2 + 1) * Rational(-2)).to_string() == "-9223372036854775808");
  // n b overflows in (a + n b) / b.
  const Rational third_of_max = Rational::fraction("1", "3074457345618258602");
  CHECK(form(third_of_max + Rational(4)) == "12297829382473034409/3074457345618258602");
  CHECK(form(Rational(4) - third_of_max) == "12297829382473034407/3074457345618258602");
  // a n overflows after the gcd.
  CHECK(form(Rational::fraction("9223372036854775807", "2") * Rational(3)) == "27670116110564327421/2");
}

TEST_CASE("two fractions: Knuth's gcds of the denominators, overflow to the 128-bit and big paths") {
  const auto f = [](const char* n, const char* d) { return Rational::fraction(n, d); };
  CHECK(form(f("1", "3") + f("1", "4")) == "7/12");   // coprime denominators: no gcd of the sum
  CHECK(form(f("1", "6") + f("1", "3")) == "1/2");    // g = 3, t = 3, g2 = 3
  CHECK(form(f("1", "10") + f("1", "15")) == "1/6");  // g = 5, t = 5, g2 = 5
  CHECK(form(f("631", "100") - f("131", "100")) == "5/1");
  CHECK(form(f("1", "3") - f("1", "3")) == "0/1");
  CHECK(form(f("-7", "12") + f("5", "18")) == "-11/36");
  CHECK(form(f("2", "3") * f("9", "4")) == "3/2");
  CHECK(form(f("-2", "3") * f("9", "-4")) == "3/2");
  CHECK(form(f("2", "3") / f("4", "9")) == "3/2");
  CHECK(form(f("1", "2") / f("-1", "3")) == "-3/2");
  CHECK(form(Rational(0) / f("-1", "3")) == "0/1");
  CHECK(form(Rational(6) / Rational(-4)) == "-3/2");
  // 64-bit overflow: the denominators' product beyond 2^63, back inline after reduction, or big.
  CHECK(form(f("1", "4611686018427387904") + f("1", "4611686018427387903")) ==
        "9223372036854775807/21267647932558653961849226946058125312");
  CHECK(form(f("1", "4611686018427387904") + f("1", "4611686018427387904")) == "1/2305843009213693952");
  CHECK(form(f("3037000500", "7") * f("3037000500", "11")) == "9223372037000250000/77");  // numerator > 2^63 - 1
  CHECK(form(f("3037000499", "7") * f("3037000499", "11")) == "9223372030926249001/77");  // just inline
  CHECK(form(f("1", "3037000500") / f("3037000500", "1")) == "1/9223372037000250000");
}

TEST_CASE("the fast paths agree with the general path, form included") {
  std::mt19937_64 rnd(17);
  std::vector<Rational> values;
  const std::vector<std::int64_t> edges = {
      0, 1, -1, 2, 3, 100, -631, 1LL << 31, (1LL << 32) + 1, 1LL << 62, kMax, -kMax, kMax / 3, -(kMax / 7)};
  for (std::int64_t n : edges) values.emplace_back(n);
  for (std::int64_t n : edges)
    for (const char* d : {"2", "3", "100", "600", "4611686018427387904", "9223372036854775807"})
      values.push_back(Rational::fraction(std::to_string(n), d));
  for (int k = 0; k < 200; ++k) {
    const auto n = static_cast<std::int64_t>(rnd() % 2000001) - 1000000;
    const auto d = static_cast<std::int64_t>(rnd() % 1000 + 1);
    values.push_back(Rational::fraction(std::to_string(n), std::to_string(k % 3 == 0 ? 1 : d)));
  }
  std::size_t checked = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < values.size(); j += 1 + i % 5) {
      const Rational& a = values[i];
      const Rational& b = values[j];
      REQUIRE(form(a + b) == form(general_add(a, b)));
      REQUIRE(form(a - b) == form(general_subtract(a, b)));
      REQUIRE(form(a * b) == form(general_multiply(a, b)));
      if (!b.is_zero()) REQUIRE(form(a / b) == form(general_divide(a, b)));
      REQUIRE(a + b == general_add(a, b));
      REQUIRE((a < b) == (general_subtract(a, b).sign() < 0));
      REQUIRE((a == b) == general_subtract(a, b).is_zero());
      ++checked;
    }
  CHECK(checked > 10000);
}

TEST_CASE("comparisons near ties: equal denominators and 128-bit products") {
  const Rational third = Rational::fraction("1", "3");
  CHECK(third == Rational::fraction("2", "6"));
  CHECK(Rational::fraction("333333333333333333", "1000000000000000000") < third);
  CHECK(Rational::fraction("333333333333333334", "1000000000000000000") > third);
  // Equal denominators: the numerators decide.
  CHECK(Rational::fraction("9223372036854775806", "7") < Rational::fraction("9223372036854775807", "7"));
  CHECK((Rational::fraction("-5", "7") <=> Rational::fraction("-5", "7")) == std::strong_ordering::equal);
  // Products beyond 64 bits: (2^62 + 1) / (2^62) against (2^62) / (2^62 - 1), 1 + 2^-62 < 1 + 1 / (2^62 - 1).
  const Rational a = Rational::fraction("4611686018427387905", "4611686018427387904");
  const Rational b = Rational::fraction("4611686018427387904", "4611686018427387903");
  CHECK(a < b);
  CHECK(b > a);
  CHECK(a.to_double() == b.to_double());  // the doubles cannot tell them apart
}

TEST_CASE("the inline double and bit length") {
  CHECK(Rational(1LL << 53).to_double() == 9007199254740992.0);
  // Beyond 2^53 the general path rounds (to even): 2^53 + 1 -> 2^53.
  CHECK(Rational((1LL << 53) + 1).to_double() == 9007199254740992.0);
  CHECK(Rational((1LL << 53) + 3).to_double() == 9007199254740996.0);
  // 1 / (2^53 + 1) = 2^-53 (1 - 2^-53 + ...): the double just below 2^-53 (the general path; a double division
  // would round 2^53 + 1 first and give 2^-53).
  CHECK(Rational::fraction("1", "9007199254740993").to_double() == std::nextafter(std::ldexp(1.0, -53), 0.0));
  CHECK(Rational::fraction("-631", "100").to_double() == -6.31);
  CHECK(Rational(1LL << 62).bits() == 63);
  CHECK(Rational(-(1LL << 62)).bits() == 63);
  CHECK(Rational::fraction("1", "1024").bits() == 11);
  CHECK(Rational(0).bits() == 0);
  CHECK(Rational(-1).bits() == 1);
}
