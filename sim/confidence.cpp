#include "sim/confidence.hpp"

#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <stdexcept>

namespace auvplan::sim {

namespace {

constexpr double kAlpha = 0.05;  // 95 % confidence

void check_counts(const char* what, int count, int trials) {
  if (trials <= 0 || count < 0 || count > trials) {
    throw std::invalid_argument(std::string(what) + ": needs 0 <= count <= trials, trials > 0");
  }
}

}  // namespace

std::pair<double, double> clopper_pearson_95(int successes, int trials) {
  check_counts("clopper_pearson_95", successes, trials);
  using boost::math::binomial_distribution;
  const auto k = static_cast<double>(successes), n = static_cast<double>(trials);
  const double half_alpha = kAlpha / 2.0;  // each tail
  return {binomial_distribution<>::find_lower_bound_on_p(n, k, half_alpha),
          binomial_distribution<>::find_upper_bound_on_p(n, k, half_alpha)};
}

double clopper_pearson_upper_95(int failures, int trials) {
  check_counts("clopper_pearson_upper_95", failures, trials);
  if (failures == trials) return 1.0;
  using boost::math::binomial_distribution;
  return binomial_distribution<>::find_upper_bound_on_p(static_cast<double>(trials), static_cast<double>(failures),
                                                        kAlpha);
}

int runs_needed_for_bound_95(double target_rate) {
  if (!(target_rate > 0.0 && target_rate < 1.0)) {
    throw std::invalid_argument("runs_needed_for_bound_95: needs 0 < target_rate < 1");
  }
  // With no failure the one-sided bound is 1 - alpha^(1/n); the closed form can land one off when
  // (1 - rate)^n is within rounding of alpha, so the answer is checked against the bound itself.
  int n = static_cast<int>(std::ceil(std::log(kAlpha) / std::log1p(-target_rate)));
  while (n > 1 && clopper_pearson_upper_95(0, n - 1) <= target_rate) --n;
  while (clopper_pearson_upper_95(0, n) > target_rate) ++n;
  return n;
}

}  // namespace auvplan::sim
