#pragma once
// The problem's numbers are decimals with a fixed number of digits, rounded in the safe direction: costs, growths,
// assigned uncertainties and widths to cover up; the sonar range, speeds, bit rates and guard radii down. A plan that
// reaches the goal with the rounded numbers then also reaches it with the exact ones.
#include <cmath>
#include <cstdio>
#include <string>

#include "model/number.hpp"

namespace auvplan::generator {

inline double round_up(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::ceil(value * scale - 1e-6) / scale;
}

inline double round_down(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::floor(value * scale + 1e-6) / scale;
}

inline model::Number to_number(double rounded, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, rounded);
  std::string text = buffer;
  if (text == "-0" || text.rfind("-0.", 0) == 0) {  // no negative zero in a problem
    bool zero = true;
    for (char c : text) zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero) text = text.substr(1);
  }
  return model::Number::parse(text);
}

}  // namespace auvplan::generator
