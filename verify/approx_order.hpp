#pragma once
// Exact comparisons of rationals, decided by their doubles where those are far apart. A Rational's to_double() is
// within one unit in the last place of the exact value (Boost rounds correctly; below the normal range, within
// 2^-1074), so when two doubles differ by more than both errors together the exact values are ordered the same
// way; only near equality does the certificate checker compare the exact rationals (and a wrong double can only
// send it there, never decide).
#include <algorithm>
#include <cmath>
#include <optional>

#include "verify/rational.hpp"

namespace auvplan::verify {

// The double of a value, NaN for undefined.
inline double approx(const std::optional<Rational>& v) {
  return v ? v->to_double() : std::nan("");
}

// -1 (a < b) or 1 (a > b) when the doubles decide, 0 when the exact values must.
inline int approx_order(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return 0;
  const double margin = 1e-12 * std::max(std::abs(a), std::abs(b)) + 1e-300;
  return b - a > margin ? -1 : a - b > margin ? 1 : 0;
}

// For doubles a and b of exact values A and B (each within one unit in the last place, as above): true only when
// a >= 0, b >= 0 and every exact value whose double is >= a exceeds B, so that a row of doubles sorted ascending can
// be cut at its first entry beyond b. With a' >= a the double of A', A' >= a (1 - 2^-52) - 2^-1074 and
// B <= b (1 + 2^-52) + 2^-1074, and a - b > 1e-12 a + 1e-300 leaves A' - B > 0. False near equality, for NaN and for
// infinity (the exact values decide those).
inline bool beyond_from(double a, double b) {
  return a >= 0 && b >= 0 && a - b > 1e-12 * a + 1e-300;
}

inline bool exact_less_equal(const Rational& a, double da, const Rational& b, double db) {
  const int order = approx_order(da, db);
  return order != 0 ? order < 0 : a <= b;
}

inline bool exact_equal(const Rational& a, double da, const Rational& b, double db) {
  return approx_order(da, db) == 0 && a == b;
}

}  // namespace auvplan::verify
