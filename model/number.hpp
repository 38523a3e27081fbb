#pragma once
// Exact numeric constants: kept as the decimal the user wrote, so SMT encodings and the validator can be exact.
#include <cstdint>
#include <string>
#include <string_view>

namespace auvplan::model {

// A decimal number sign * digits * 10^exponent, plus its text as written and its nearest double.
class Number {
public:
  Number() = default;
  // Parses PDDL number text ("12", "-0.5", ".5", "5.", "1e3"); throws std::invalid_argument on malformed text
  // or an exponent beyond +-kMaxExponent.
  static Number parse(std::string_view text);
  static Number from_integer(std::int64_t value);

  const std::string& text() const { return text_; }
  double value() const { return value_; }
  bool negative() const { return negative_; }
  // Significant digits without leading or trailing zeros ("0" for zero); value = +-digits * 10^exponent.
  const std::string& digits() const { return digits_; }
  std::int64_t exponent() const { return exponent_; }
  bool is_zero() const { return digits_ == "0"; }
  bool is_integer() const { return exponent_ >= 0; }

  // Exact fraction as decimal digit strings (numerator carries the sign), e.g. "3108" / "100" for 31.08.
  std::string numerator() const;
  std::string denominator() const;
  // Canonical text: no exponent, no superfluous zeros ("31.08", "-0.5", "12"); what the PDDL writer emits.
  std::string canonical() const;

  // Exact equality of the values, not of the texts ("1.50" == "1.5", "-0" == "0").
  friend bool operator==(const Number& a, const Number& b) {
    return a.negative_ == b.negative_ && a.digits_ == b.digits_ && a.exponent_ == b.exponent_;
  }

  static constexpr std::int64_t kMaxExponent = 4000;

private:
  std::string canonical_scientific() const;

  std::string text_ = "0";
  double value_ = 0.0;
  bool negative_ = false;
  std::string digits_ = "0";
  std::int64_t exponent_ = 0;
};

}  // namespace auvplan::model
