#pragma once
// Closed intervals of doubles for the relaxed (over-approximating) analysis of numeric variables.
// An empty interval (lo > hi) stands for "undefined / not yet reachable"; every operation on it is empty.
#include <algorithm>
#include <cmath>
#include <limits>

namespace auvplan::planner {

struct Interval {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = kInf;
  double hi = -kInf;

  static Interval point(double v) { return {v, v}; }
  static Interval all() { return {-kInf, kInf}; }
  static Interval empty() { return {}; }
  bool is_empty() const { return !(lo <= hi); }
  bool contains_zero() const { return lo <= 0.0 && hi >= 0.0; }
  Interval hull(const Interval& o) const {
    if (is_empty()) return o;
    if (o.is_empty()) return *this;
    return {std::min(lo, o.lo), std::max(hi, o.hi)};
  }
  friend bool operator==(const Interval&, const Interval&) = default;
};

// Products of a bound with infinity where the other factor is 0 count as 0 (the bound is attained only in the limit).
inline double interval_mul_bound(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  return a * b;
}

inline Interval operator+(const Interval& a, const Interval& b) {
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  double lo = a.lo + b.lo, hi = a.hi + b.hi;
  if (std::isnan(lo)) lo = -Interval::kInf;  // -inf + inf
  if (std::isnan(hi)) hi = Interval::kInf;
  return {lo, hi};
}

inline Interval operator-(const Interval& a) {
  if (a.is_empty()) return a;
  return {-a.hi, -a.lo};
}

inline Interval operator-(const Interval& a, const Interval& b) { return a + (-b); }

inline Interval operator*(const Interval& a, const Interval& b) {
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  const double p[4] = {interval_mul_bound(a.lo, b.lo), interval_mul_bound(a.lo, b.hi), interval_mul_bound(a.hi, b.lo),
                       interval_mul_bound(a.hi, b.hi)};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

// Division; a divisor interval containing 0 gives the whole line (division by zero is undefined, so an action doing it
// is inapplicable, but the relaxation stays an over-approximation).
inline Interval operator/(const Interval& a, const Interval& b) {
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  if (b.contains_zero()) return Interval::all();
  return a * Interval{1.0 / b.hi, 1.0 / b.lo};
}

}  // namespace auvplan::planner
