#pragma once
// Exact rational numbers for the plan validator. Boost.Multiprecision stays inside rational.cpp.
#include <compare>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "model/number.hpp"

namespace auvplan::verify {

// Thrown by Rational division (and scale-down) by zero.
class DivisionByZero : public std::domain_error {
 public:
  DivisionByZero() : std::domain_error("division by zero") {}
};

// A value type: an arbitrary-precision fraction in lowest terms. A value whose numerator and denominator fit in 63 bits
// is held inline (no allocation, arithmetic in 128-bit integers); a larger one in Boost's cpp_rational. Each value has
// one form: the inline one whenever it fits.
class Rational {
 public:
  Rational();
  Rational(std::int64_t value);  // NOLINT(google-explicit-constructor): integers convert implicitly
  // Exact: numerator() / denominator() of the decimal.
  explicit Rational(const model::Number& number);
  // From decimal integer strings ("-3108", "100"); throws std::invalid_argument on malformed text or a zero
  // denominator.
  static Rational fraction(std::string_view numerator, std::string_view denominator);

  // Copies, moves and destruction of the inline form are inline (the checker copies values by the million).
  Rational(const Rational& other)
      : num_(other.num_), den_(other.den_), impl_(other.impl_ ? clone(*other.impl_) : nullptr) {}
  Rational(Rational&& other) noexcept : num_(other.num_), den_(other.den_), impl_(other.impl_) {
    other.impl_ = nullptr;
  }
  Rational& operator=(const Rational& other) {
    if (impl_ || other.impl_) return assign_big(other);
    num_ = other.num_;
    den_ = other.den_;
    return *this;
  }
  Rational& operator=(Rational&& other) noexcept {
    std::swap(num_, other.num_);
    std::swap(den_, other.den_);
    std::swap(impl_, other.impl_);
    return *this;
  }
  ~Rational() {
    if (impl_) destroy(impl_);
  }

  Rational& operator+=(const Rational& other);
  Rational& operator-=(const Rational& other);
  Rational& operator*=(const Rational& other);
  Rational& operator/=(const Rational& other);  // throws DivisionByZero
  friend Rational operator+(Rational a, const Rational& b) { return a += b; }
  friend Rational operator-(Rational a, const Rational& b) { return a -= b; }
  friend Rational operator*(Rational a, const Rational& b) { return a *= b; }
  friend Rational operator/(Rational a, const Rational& b) { return a /= b; }
  Rational operator-() const;

  friend bool operator==(const Rational& a, const Rational& b);
  friend std::strong_ordering operator<=>(const Rational& a, const Rational& b);

  bool is_zero() const { return impl_ ? big_is_zero() : num_ == 0; }
  int sign() const { return impl_ ? big_sign() : (num_ > 0) - (num_ < 0); }  // -1, 0, 1
  // The bit length of the larger of |numerator| and denominator (0 for zero): the number's size in memory.
  std::size_t bits() const;
  std::string numerator() const;    // carries the sign
  std::string denominator() const;  // > 0
  // True when the value has a finite decimal expansion (the reduced denominator has no prime factors but 2, 5).
  bool is_finite_decimal() const;
  // Exact decimal when finite ("31.08", "-0.5", "12"), else the fraction and a rounded decimal:
  // "10/3 (~3.333333)".
  std::string to_string() const;
  // Exact only: the decimal when finite, else "numerator/denominator" ("10/3"); what machine-read output carries.
  std::string exact_string() const;
  // The nearest double (exact conversion, correctly rounded by Boost).
  double to_double() const;

 private:
  struct Impl;
  static Impl* clone(const Impl& impl);
  static void destroy(Impl* impl) noexcept;
  Rational& assign_big(const Rational& other);  // either is big
  bool big_is_zero() const;
  int big_sign() const;
  // The inline form (impl_ null): num_ / den_, den_ > 0, coprime, |num_| and den_ at most 2^63 - 1. Else impl_
  // (owned, allocated by clone() or RationalAccess) holds the value.
  std::int64_t num_ = 0;
  std::int64_t den_ = 1;
  Impl* impl_ = nullptr;
  friend struct RationalAccess;
};

}  // namespace auvplan::verify
