#include "sim/confidence.hpp"

#include <boost/math/distributions/binomial.hpp>
#include <stdexcept>

namespace auvplan::sim {

std::pair<double, double> clopper_pearson_95(int successes, int trials) {
  if (trials <= 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("clopper_pearson_95: needs 0 <= successes <= trials, trials > 0");
  }
  using boost::math::binomial_distribution;
  const auto k = static_cast<double>(successes), n = static_cast<double>(trials);
  const double half_alpha = 0.025;  // each tail
  return {binomial_distribution<>::find_lower_bound_on_p(n, k, half_alpha),
          binomial_distribution<>::find_upper_bound_on_p(n, k, half_alpha)};
}

}  // namespace auvplan::sim
