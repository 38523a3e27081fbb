#include "verify/rational.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <utility>

namespace auvplan::verify {

namespace mp = boost::multiprecision;

struct Rational::Impl {
  mp::cpp_rational value;
};

namespace {

__extension__ typedef __int128 i128;  // GCC and Clang: exact products of two 63-bit numbers
__extension__ typedef unsigned __int128 u128;
constexpr std::int64_t kInlineMax = std::numeric_limits<std::int64_t>::max();

mp::cpp_int parse_integer(std::string_view text) {
  std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  if (i == text.size()) throw std::invalid_argument("malformed integer '" + std::string(text) + "'");
  for (std::size_t j = i; j < text.size(); ++j) {
    if (!std::isdigit(static_cast<unsigned char>(text[j]))) {
      throw std::invalid_argument("malformed integer '" + std::string(text) + "'");
    }
  }
  mp::cpp_int value(std::string(text.substr(i)));
  return text[0] == '-' ? mp::cpp_int(-value) : value;
}

// Decimal text of `scaled` / 10^places, e.g. (31, 1) -> "3.1", (-5, 2) -> "-0.05".
std::string place_point(const mp::cpp_int& scaled, unsigned places) {
  std::string digits = mp::cpp_int(mp::abs(scaled)).str();
  std::string sign = scaled < 0 ? "-" : "";
  if (places == 0) return sign + digits;
  if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
  return sign + digits.substr(0, digits.size() - places) + "." + digits.substr(digits.size() - places);
}

u128 magnitude(i128 v) {
  return v < 0 ? static_cast<u128>(-v) : static_cast<u128>(v);
}

// One Euclid step first: a numerator much larger than its denominator (a value of many units in hundredths) then
// leaves the binary gcd only the denominator's bits to run over.
std::uint64_t gcd64(std::uint64_t a, std::uint64_t b) {
  if (a > b) {
    if (b != 0) a %= b;
  } else if (a != 0) {
    b %= a;
  }
  return std::gcd(a, b);
}

u128 gcd128(u128 a, u128 b) {
  if (a <= std::numeric_limits<std::uint64_t>::max() && b <= std::numeric_limits<std::uint64_t>::max())
    return std::gcd(static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b));
  while (b != 0) a = std::exchange(b, a % b);
  return a;
}

// Knuth's sum of two reduced fractions (TAOCP vol. 2, 4.5.1) in 64 bits: the gcds are taken of the denominators,
// g = gcd(b, d), and of t = a (d / g) +- c (b / g) with g, instead of the products' gcd; the result
// (t / g2) / ((b / g) (d / g2)), g2 = gcd(t, g), is reduced. False on a 64-bit overflow (the caller's 128-bit path
// decides; nothing is written).
bool knuth_sum(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, bool subtract, std::int64_t& num,
               std::int64_t& den) {
  const auto g = static_cast<std::int64_t>(gcd64(static_cast<std::uint64_t>(b), static_cast<std::uint64_t>(d)));
  const std::int64_t b1 = b / g;
  std::int64_t x = 0, y = 0, t = 0;
  if (__builtin_mul_overflow(a, d / g, &x) || __builtin_mul_overflow(c, b1, &y)) return false;
  if (subtract ? __builtin_sub_overflow(x, y, &t) : __builtin_add_overflow(x, y, &t)) return false;
  if (t == std::numeric_limits<std::int64_t>::min()) return false;
  if (t == 0) {
    num = 0;
    den = 1;
    return true;
  }
  const auto g2 =
      g == 1
          ? 1
          : static_cast<std::int64_t>(gcd64(static_cast<std::uint64_t>(magnitude(t)), static_cast<std::uint64_t>(g)));
  if (__builtin_mul_overflow(b1, d / g2, &den)) return false;
  num = t / g2;
  return true;
}

// Knuth's product (a / b) (c / d) of reduced fractions, b, d > 0: ((a / g1) (c / g2)) / ((b / g2) (d / g1)) with
// g1 = gcd(a, d), g2 = gcd(c, b) is reduced. False on a 64-bit overflow.
bool knuth_product(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, std::int64_t& num,
                   std::int64_t& den) {
  if (a == 0 || c == 0) {
    num = 0;
    den = 1;
    return true;
  }
  const auto g1 =
      static_cast<std::int64_t>(gcd64(static_cast<std::uint64_t>(magnitude(a)), static_cast<std::uint64_t>(d)));
  const auto g2 =
      static_cast<std::int64_t>(gcd64(static_cast<std::uint64_t>(magnitude(c)), static_cast<std::uint64_t>(b)));
  std::int64_t n = 0, m = 0;
  if (__builtin_mul_overflow(a / g1, c / g2, &n) || n == std::numeric_limits<std::int64_t>::min()) return false;
  if (__builtin_mul_overflow(b / g2, d / g1, &m)) return false;
  num = n;
  den = m;
  return true;
}

mp::cpp_int big_integer(i128 v) {
  const u128 m = magnitude(v);
  mp::cpp_int r = static_cast<std::uint64_t>(m >> 64);
  r <<= 64;
  r += static_cast<std::uint64_t>(m);
  return v < 0 ? mp::cpp_int(-r) : r;
}

}  // namespace

// The two forms, and the one place that chooses between them.
struct RationalAccess {
  static mp::cpp_rational big(const Rational& r) { return r.impl_ ? r.impl_->value : mp::cpp_rational(r.num_, r.den_); }
  static void set(Rational& r, mp::cpp_rational v) {
    const mp::cpp_int& n = mp::numerator(v);
    const mp::cpp_int& d = mp::denominator(v);
    if (mp::abs(n) <= kInlineMax && d <= kInlineMax) {
      r.num_ = n.convert_to<std::int64_t>();
      r.den_ = d.convert_to<std::int64_t>();
      reset(r);
    } else if (r.impl_) {
      r.impl_->value = std::move(v);
    } else {
      r.impl_ = new Rational::Impl{std::move(v)};
    }
  }
  // n / d in lowest terms (d != 0; |n|, |d| < 2^127).
  static void set(Rational& r, i128 n, i128 d) {
    if (d < 0) {
      n = -n;
      d = -d;
    }
    // Both within 63 bits (the common case): gcd and divisions in 64 bits, not 128 (a library call).
    if (magnitude(n) <= static_cast<u128>(kInlineMax) && d <= kInlineMax) {
      auto n64 = static_cast<std::int64_t>(n), d64 = static_cast<std::int64_t>(d);
      if (d64 != 1) {
        const std::uint64_t g =
            gcd64(static_cast<std::uint64_t>(n64 < 0 ? -n64 : n64), static_cast<std::uint64_t>(d64));
        if (g > 1) {
          n64 /= static_cast<std::int64_t>(g);
          d64 /= static_cast<std::int64_t>(g);
        }
      }
      r.num_ = n64;
      r.den_ = d64;
      reset(r);
      return;
    }
    const u128 g = gcd128(magnitude(n), static_cast<u128>(d));
    if (g > 1) {
      n /= static_cast<i128>(g);
      d /= static_cast<i128>(g);
    }
    if (magnitude(n) <= static_cast<u128>(kInlineMax) && d <= kInlineMax) {
      r.num_ = static_cast<std::int64_t>(n);
      r.den_ = static_cast<std::int64_t>(d);
      reset(r);
      return;
    }
    set(r, mp::cpp_rational(big_integer(n), big_integer(d)));
  }
  static bool inline_pair(const Rational& a, const Rational& b) { return !a.impl_ && !b.impl_; }
  static void reset(Rational& r) {
    Rational::destroy(r.impl_);
    r.impl_ = nullptr;
  }
};

Rational::Rational() = default;
Rational::Rational(std::int64_t value) {
  if (value == std::numeric_limits<std::int64_t>::min()) {
    RationalAccess::set(*this, mp::cpp_rational(value));
  } else {
    num_ = value;
  }
}
Rational::Rational(const model::Number& number) {
  // Fast path: +-digits * 10^exponent with numerator and denominator within 18 decimal digits (int64).
  const std::string& digits = number.digits();
  const std::int64_t exponent = number.exponent();
  const auto magnitude = static_cast<std::int64_t>(digits.size()) + std::max<std::int64_t>(exponent, 0);
  if (magnitude <= 18 && exponent >= -18) {
    std::int64_t n = 0;
    for (const char c : digits) n = n * 10 + (c - '0');
    std::int64_t d = 1;
    for (std::int64_t i = 0; i < exponent; ++i) n *= 10;
    for (std::int64_t i = 0; i < -exponent; ++i) d *= 10;
    RationalAccess::set(*this, number.negative() ? -n : n, d);
    return;
  }
  *this = fraction(number.numerator(), number.denominator());
}

Rational Rational::fraction(std::string_view numerator, std::string_view denominator) {
  mp::cpp_int n = parse_integer(numerator);
  mp::cpp_int d = parse_integer(denominator);
  if (d < 0) {  // Boost 1.74 rejects negative denominators
    n = -n;
    d = -d;
  }
  if (d == 0) throw std::invalid_argument("zero denominator in " + std::string(numerator) + "/0");
  Rational r;
  RationalAccess::set(r, mp::cpp_rational(n, d));
  return r;
}

Rational::Impl* Rational::clone(const Impl& impl) {
  return new Impl(impl);
}
void Rational::destroy(Impl* impl) noexcept {
  delete impl;
}
Rational& Rational::assign_big(const Rational& other) {
  if (this == &other) return *this;
  num_ = other.num_;
  den_ = other.den_;
  if (!other.impl_) {
    RationalAccess::reset(*this);
  } else if (impl_) {
    impl_->value = other.impl_->value;  // reuses this number's storage
  } else {
    impl_ = clone(*other.impl_);
  }
  return *this;
}

// Inline operands: the exact result in 128 bits (each product of two 63-bit magnitudes is below 2^126).
Rational& Rational::add_general(const Rational& other, bool subtract) {
  if (RationalAccess::inline_pair(*this, other)) {
    if (std::int64_t n = 0, d = 0; knuth_sum(num_, den_, other.num_, other.den_, subtract, n, d)) {
      num_ = n;
      den_ = d;
      return *this;
    }
    const i128 c = subtract ? -static_cast<i128>(other.num_) : static_cast<i128>(other.num_);
    if (den_ == other.den_) {
      RationalAccess::set(*this, static_cast<i128>(num_) + c, den_);
    } else {
      RationalAccess::set(*this, static_cast<i128>(num_) * other.den_ + c * den_, static_cast<i128>(den_) * other.den_);
    }
    return *this;
  }
  if (subtract) {
    RationalAccess::set(*this, RationalAccess::big(*this) - RationalAccess::big(other));
  } else {
    RationalAccess::set(*this, RationalAccess::big(*this) + RationalAccess::big(other));
  }
  return *this;
}
Rational& Rational::multiply_general(const Rational& other) {
  if (RationalAccess::inline_pair(*this, other)) {
    if (std::int64_t n = 0, d = 0; knuth_product(num_, den_, other.num_, other.den_, n, d)) {
      num_ = n;
      den_ = d;
      return *this;
    }
    RationalAccess::set(*this, static_cast<i128>(num_) * other.num_, static_cast<i128>(den_) * other.den_);
    return *this;
  }
  RationalAccess::set(*this, RationalAccess::big(*this) * RationalAccess::big(other));
  return *this;
}
Rational& Rational::operator/=(const Rational& other) {
  if (other.is_zero()) throw DivisionByZero();
  if (RationalAccess::inline_pair(*this, other)) {
    // Times the reciprocal (sign on the numerator): |c| <= 2^63 - 1, so the reciprocal is inline and reduced.
    const std::int64_t rn = other.num_ < 0 ? -other.den_ : other.den_, rd = other.num_ < 0 ? -other.num_ : other.num_;
    if (std::int64_t n = 0, d = 0; knuth_product(num_, den_, rn, rd, n, d)) {
      num_ = n;
      den_ = d;
      return *this;
    }
    RationalAccess::set(*this, static_cast<i128>(num_) * other.den_, static_cast<i128>(den_) * other.num_);
    return *this;
  }
  RationalAccess::set(*this, RationalAccess::big(*this) / RationalAccess::big(other));
  return *this;
}
Rational Rational::operator-() const {
  Rational r(*this);
  if (r.impl_) {
    RationalAccess::set(r, -r.impl_->value);
  } else {
    r.num_ = -r.num_;  // |num_| <= 2^63 - 1
  }
  return r;
}

bool Rational::equal_general(const Rational& a, const Rational& b) {
  return RationalAccess::big(a) == RationalAccess::big(b);
}
std::strong_ordering Rational::compare_general(const Rational& a, const Rational& b) {
  const int c = RationalAccess::big(a).compare(RationalAccess::big(b));
  return c < 0 ? std::strong_ordering::less : c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal;
}

bool Rational::big_is_zero() const {
  return impl_->value.is_zero();
}
std::size_t Rational::big_bits() const {
  if (impl_->value.is_zero()) return 0;
  const mp::cpp_int n = mp::abs(mp::numerator(impl_->value)), d = mp::denominator(impl_->value);
  return static_cast<std::size_t>(mp::msb(n > d ? n : d)) + 1;
}
std::uint64_t Rational::small_gcd(std::uint64_t a, std::uint64_t b) {
  return gcd64(a, b);
}
int Rational::big_sign() const {
  return impl_->value.sign();
}
std::string Rational::numerator() const {
  return impl_ ? mp::numerator(impl_->value).str() : std::to_string(num_);
}
std::string Rational::denominator() const {
  return impl_ ? mp::denominator(impl_->value).str() : std::to_string(den_);
}

bool Rational::is_finite_decimal() const {
  mp::cpp_int d = mp::denominator(RationalAccess::big(*this));
  while (d % 2 == 0) d /= 2;
  while (d % 5 == 0) d /= 5;
  return d == 1;
}

std::string Rational::to_string() const {
  const mp::cpp_rational value = RationalAccess::big(*this);
  const mp::cpp_int n = mp::numerator(value);
  const mp::cpp_int d = mp::denominator(value);
  if (is_finite_decimal()) {
    // d = 2^a 5^b: multiply by 10^max(a, b) to make the value an integer.
    unsigned places = 0;
    mp::cpp_int scale = 1;
    while ((n * scale) % d != 0) {
      scale *= 10;
      ++places;
    }
    return place_point(n * scale / d, places);
  }
  constexpr unsigned kPlaces = 6;
  const mp::cpp_int scale = mp::pow(mp::cpp_int(10), kPlaces);
  // Round half away from zero: (|n| * scale * 2 + d) / (2 d).
  mp::cpp_int rounded = (mp::abs(n) * scale * 2 + d) / (2 * d);
  if (n < 0) rounded = -rounded;
  return n.str() + "/" + d.str() + " (~" + place_point(rounded, kPlaces) + ")";
}

std::string Rational::exact_string() const {
  if (is_finite_decimal()) return to_string();
  return numerator() + "/" + denominator();
}

double Rational::to_double_general() const {
  return RationalAccess::big(*this).convert_to<double>();
}

}  // namespace auvplan::verify
