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

  // Inline fast paths where the result needs no gcd to be in lowest terms (an integer operand: (a + n b) / b and
  // a n / b after one gcd of n and b are already reduced), each checked for 64-bit overflow; everything else, and every
  // overflow, takes the general path (128-bit products, then Boost).
  Rational& operator+=(const Rational& other) {
    if (!impl_ && !other.impl_ && add_integer(other, false)) return *this;
    return add_general(other, false);
  }
  Rational& operator-=(const Rational& other) {
    if (!impl_ && !other.impl_ && add_integer(other, true)) return *this;
    return add_general(other, true);
  }
  Rational& operator*=(const Rational& other) {
    if (!impl_ && !other.impl_ && multiply_integer(other)) return *this;
    return multiply_general(other);
  }
  Rational& operator/=(const Rational& other);  // throws DivisionByZero
  friend Rational operator+(Rational a, const Rational& b) { return a += b; }
  friend Rational operator-(Rational a, const Rational& b) { return a -= b; }
  friend Rational operator*(Rational a, const Rational& b) { return a *= b; }
  friend Rational operator/(Rational a, const Rational& b) { return a /= b; }
  Rational operator-() const;

  // Inline operands: one form per value, so equality is equality of the pairs; the order by exact 128-bit products.
  friend bool operator==(const Rational& a, const Rational& b) {
    if (!a.impl_ && !b.impl_) return a.num_ == b.num_ && a.den_ == b.den_;
    return equal_general(a, b);
  }
  friend std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
    if (!a.impl_ && !b.impl_) {
      if (a.den_ == b.den_) return a.num_ <=> b.num_;
      return static_cast<Wide>(a.num_) * b.den_ <=> static_cast<Wide>(b.num_) * a.den_;
    }
    return compare_general(a, b);
  }

  bool is_zero() const { return impl_ ? big_is_zero() : num_ == 0; }
  int sign() const { return impl_ ? big_sign() : (num_ > 0) - (num_ < 0); }  // -1, 0, 1
  // The bit length of the larger of |numerator| and denominator (0 for zero): the number's size in memory.
  std::size_t bits() const {
    if (impl_) return big_bits();
    const std::uint64_t n = abs64(num_);
    const std::uint64_t m = n > static_cast<std::uint64_t>(den_) ? n : static_cast<std::uint64_t>(den_);
    return num_ == 0 ? 0 : static_cast<std::size_t>(64 - __builtin_clzll(m));
  }
  std::string numerator() const;    // carries the sign
  std::string denominator() const;  // > 0
  // True when the value has a finite decimal expansion (the reduced denominator has no prime factors but 2, 5).
  bool is_finite_decimal() const;
  // Exact decimal when finite ("31.08", "-0.5", "12"), else the fraction and a rounded decimal:
  // "10/3 (~3.333333)".
  std::string to_string() const;
  // Exact only: the decimal when finite, else "numerator/denominator" ("10/3"); what machine-read output carries.
  std::string exact_string() const;
  // The nearest double (exact conversion, correctly rounded by Boost; inline where both parts are exact doubles,
  // at most 2^53: IEEE division rounds correctly).
  double to_double() const {
    constexpr std::int64_t kExact = std::int64_t{1} << 53;
    if (!impl_ && num_ <= kExact && num_ >= -kExact && den_ <= kExact)
      return static_cast<double>(num_) / static_cast<double>(den_);
    return to_double_general();
  }

 private:
  struct Impl;
  static Impl* clone(const Impl& impl);
  static void destroy(Impl* impl) noexcept;
  Rational& assign_big(const Rational& other);  // either is big
  bool big_is_zero() const;
  int big_sign() const;
  std::size_t big_bits() const;
  double to_double_general() const;
  __extension__ typedef __int128 Wide;                          // GCC and Clang: exact products of two 63-bit numbers
  Rational& add_general(const Rational& other, bool subtract);  // this + other, or this - other
  Rational& multiply_general(const Rational& other);
  static bool equal_general(const Rational& a, const Rational& b);
  static std::strong_ordering compare_general(const Rational& a, const Rational& b);
  // this +- other with one of them an integer (both inline), when it fits in 63 bits: the result is in lowest terms
  // without a gcd (gcd(a + n b, b) = gcd(a, b) = 1). False (nothing changed): the general path decides.
  bool add_integer(const Rational& other, bool subtract) {
    std::int64_t n = 0, r = 0;
    if (other.den_ == 1) {  // a / b +- c
      if (__builtin_mul_overflow(other.num_, den_, &n)) return false;
      if (subtract ? __builtin_sub_overflow(num_, n, &r) : __builtin_add_overflow(num_, n, &r)) return false;
      if (r == kMinInt) return false;  // the inline form holds |numerator| <= 2^63 - 1
      num_ = r;
      return true;
    }
    if (den_ != 1) return false;
    // a +- c / d = (a d +- c) / d
    if (__builtin_mul_overflow(num_, other.den_, &n)) return false;
    if (subtract ? __builtin_sub_overflow(n, other.num_, &r) : __builtin_add_overflow(n, other.num_, &r)) return false;
    if (r == kMinInt) return false;
    num_ = r;
    den_ = other.den_;
    return true;
  }
  // this * other with one of them an integer n (both inline): a n / b in lowest terms after dividing n and b by
  // their gcd (gcd(a, b) = 1); false when a product would overflow.
  bool multiply_integer(const Rational& other) {
    if (den_ != 1 && other.den_ != 1) return false;
    const std::int64_t n = den_ == 1 ? num_ : other.num_;  // the integer
    const Rational& f = den_ == 1 ? other : *this;         // the other factor, a / b
    std::int64_t a = f.num_, b = f.den_, m = n;
    if (b != 1) {
      const std::uint64_t g = small_gcd(abs64(m), static_cast<std::uint64_t>(b));
      if (g > 1) {
        m /= static_cast<std::int64_t>(g);
        b /= static_cast<std::int64_t>(g);
      }
    }
    std::int64_t r = 0;
    if (__builtin_mul_overflow(a, m, &r) || r == kMinInt) return false;
    num_ = r;
    den_ = b;
    return true;
  }
  static std::uint64_t small_gcd(std::uint64_t a, std::uint64_t b);  // gcd(0, b) = b
  // |v| without overflow (2^63 for the least int64).
  static std::uint64_t abs64(std::int64_t v) {
    return v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  }
  static constexpr std::int64_t kMinInt = -0x7fffffffffffffffLL - 1;
  // The inline form (impl_ null): num_ / den_, den_ > 0, coprime, |num_| and den_ at most 2^63 - 1. Else impl_
  // (owned, allocated by clone() or RationalAccess) holds the value.
  std::int64_t num_ = 0;
  std::int64_t den_ = 1;
  Impl* impl_ = nullptr;
  friend struct RationalAccess;
};

}  // namespace auvplan::verify
