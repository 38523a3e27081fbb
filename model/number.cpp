#include "model/number.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace auvplan::model {

namespace {

[[noreturn]] void malformed(std::string_view text, const char* why) {
  throw std::invalid_argument("malformed number '" + std::string(text) + "': " + why);
}

std::int64_t parse_exponent(std::string_view text, std::string_view all) {
  if (text.empty()) malformed(all, "exponent has no digits");
  bool negative = false;
  std::size_t i = 0;
  if (text[0] == '+' || text[0] == '-') {
    negative = text[0] == '-';
    ++i;
  }
  if (i == text.size()) malformed(all, "exponent has no digits");
  std::int64_t value = 0;
  for (; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) malformed(all, "exponent is not an integer");
    value = value * 10 + (text[i] - '0');
    if (value > Number::kMaxExponent * 2) malformed(all, "exponent out of range");
  }
  return negative ? -value : value;
}

}  // namespace

Number Number::parse(std::string_view text) {
  Number n;
  n.text_ = std::string(text);
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    n.negative_ = text[i] == '-';
    ++i;
  }
  std::string mantissa;
  std::int64_t fraction_digits = 0;
  bool seen_point = false;
  bool seen_digit = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      mantissa.push_back(c);
      seen_digit = true;
      if (seen_point) ++fraction_digits;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else if ((c == 'e' || c == 'E') && seen_digit) {
      break;
    } else {
      malformed(text, "unexpected character");
    }
  }
  if (!seen_digit) malformed(text, "no digits");
  std::int64_t exponent = -fraction_digits;
  if (i < text.size()) exponent += parse_exponent(text.substr(i + 1), text);

  const auto first = mantissa.find_first_not_of('0');
  if (first == std::string::npos) {
    n.digits_ = "0";
    n.exponent_ = 0;
    n.negative_ = false;  // -0 == 0
  } else {
    mantissa.erase(0, first);
    const auto last = mantissa.find_last_not_of('0');
    exponent += static_cast<std::int64_t>(mantissa.size() - last - 1);
    mantissa.erase(last + 1);
    n.digits_ = mantissa;
    n.exponent_ = exponent;
  }
  const std::int64_t magnitude = n.exponent_ + static_cast<std::int64_t>(n.digits_.size());
  if (magnitude > kMaxExponent || n.exponent_ < -kMaxExponent) malformed(text, "exponent out of range");
  n.value_ = std::strtod(n.canonical_scientific().c_str(), nullptr);
  return n;
}

Number Number::from_integer(std::int64_t value) { return parse(std::to_string(value)); }

std::string Number::canonical_scientific() const {
  return (negative_ ? "-" : "") + digits_ + "e" + std::to_string(exponent_);
}

std::string Number::numerator() const {
  std::string s = negative_ ? "-" : "";
  s += digits_;
  if (exponent_ > 0 && !is_zero()) s.append(static_cast<std::size_t>(exponent_), '0');
  return s;
}

std::string Number::denominator() const {
  if (exponent_ >= 0) return "1";
  return "1" + std::string(static_cast<std::size_t>(-exponent_), '0');
}

std::string Number::canonical() const {
  std::string s = negative_ ? "-" : "";
  if (exponent_ >= 0) {
    s += digits_;
    if (!is_zero()) s.append(static_cast<std::size_t>(exponent_), '0');
    return s;
  }
  const auto fraction = static_cast<std::size_t>(-exponent_);
  if (digits_.size() > fraction) {
    s += digits_.substr(0, digits_.size() - fraction);
    s += '.';
    s += digits_.substr(digits_.size() - fraction);
  } else {
    s += "0.";
    s.append(fraction - digits_.size(), '0');
    s += digits_;
  }
  return s;
}

}  // namespace auvplan::model
