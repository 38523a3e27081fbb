#include "verify/rational.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cctype>
#include <utility>

namespace auvplan::verify {

namespace mp = boost::multiprecision;

struct Rational::Impl {
  mp::cpp_rational value;
};

namespace {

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

}  // namespace

Rational::Rational() : impl_(std::make_unique<Impl>()) {}
Rational::Rational(std::int64_t value) : impl_(std::make_unique<Impl>(Impl{mp::cpp_rational(value)})) {}
Rational::Rational(const model::Number& number) : impl_(std::make_unique<Impl>()) {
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
    impl_->value = mp::cpp_rational(number.negative() ? -n : n, d);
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
  r.impl_->value = mp::cpp_rational(n, d);
  return r;
}

Rational::Rational(const Rational& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Rational::Rational(Rational&& other) noexcept : impl_(std::exchange(other.impl_, nullptr)) {}
Rational& Rational::operator=(const Rational& other) {
  if (this == &other) return *this;
  if (impl_) {
    impl_->value = other.impl_->value;  // reuses this number's storage
  } else {
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}
Rational& Rational::operator=(Rational&& other) noexcept {
  std::swap(impl_, other.impl_);
  return *this;
}
Rational::~Rational() = default;

// A moved-from Rational has no Impl; only assignment and destruction are valid on it.
Rational& Rational::operator+=(const Rational& other) {
  impl_->value += other.impl_->value;
  return *this;
}
Rational& Rational::operator-=(const Rational& other) {
  impl_->value -= other.impl_->value;
  return *this;
}
Rational& Rational::operator*=(const Rational& other) {
  impl_->value *= other.impl_->value;
  return *this;
}
Rational& Rational::operator/=(const Rational& other) {
  if (other.is_zero()) throw DivisionByZero();
  impl_->value /= other.impl_->value;
  return *this;
}
Rational Rational::operator-() const {
  Rational r(*this);
  r.impl_->value = -r.impl_->value;
  return r;
}

bool operator==(const Rational& a, const Rational& b) {
  return a.impl_->value == b.impl_->value;
}
std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
  const int c = a.impl_->value.compare(b.impl_->value);
  return c < 0 ? std::strong_ordering::less : c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal;
}

bool Rational::is_zero() const {
  return impl_->value.is_zero();
}
std::size_t Rational::bits() const {
  if (impl_->value.is_zero()) return 0;
  const mp::cpp_int n = mp::abs(mp::numerator(impl_->value)), d = mp::denominator(impl_->value);
  return static_cast<std::size_t>(mp::msb(n > d ? n : d)) + 1;
}
int Rational::sign() const {
  return impl_->value.sign();
}
std::string Rational::numerator() const {
  return mp::numerator(impl_->value).str();
}
std::string Rational::denominator() const {
  return mp::denominator(impl_->value).str();
}

bool Rational::is_finite_decimal() const {
  mp::cpp_int d = mp::denominator(impl_->value);
  while (d % 2 == 0) d /= 2;
  while (d % 5 == 0) d /= 5;
  return d == 1;
}

std::string Rational::to_string() const {
  const mp::cpp_int n = mp::numerator(impl_->value);
  const mp::cpp_int d = mp::denominator(impl_->value);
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

double Rational::to_double() const {
  return impl_->value.convert_to<double>();
}

}  // namespace auvplan::verify
