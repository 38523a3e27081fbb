#pragma once
// Confidence intervals for the Monte Carlo summaries (Boost.Math stays inside confidence.cpp).
#include <utility>

namespace auvplan::sim {

// The exact (Clopper-Pearson) two-sided 95 % interval of a success probability from `successes` of `trials`
// independent runs. Throws std::invalid_argument unless 0 <= successes <= trials and trials > 0.
std::pair<double, double> clopper_pearson_95(int successes, int trials);

}  // namespace auvplan::sim
