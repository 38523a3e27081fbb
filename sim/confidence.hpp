#pragma once
// Confidence bounds for the Monte Carlo summaries (Boost.Math stays inside confidence.cpp).
#include <utility>

namespace auvplan::sim {

// The exact (Clopper-Pearson) two-sided 95 % interval of a success probability from `successes` of `trials`
// independent runs. Throws std::invalid_argument unless 0 <= successes <= trials and trials > 0.
std::pair<double, double> clopper_pearson_95(int successes, int trials);

// The exact (Clopper-Pearson) one-sided 95 % upper bound of a failure probability from `failures` of `trials`
// independent runs: the claim "the rate is at most this" holds with 95 % confidence (1 when failures == trials).
// Throws std::invalid_argument unless 0 <= failures <= trials and trials > 0.
double clopper_pearson_upper_95(int failures, int trials);

// The least number of runs that, all without a failure, bound the failure rate by `target_rate` with 95 %
// confidence: the least n with (1 - target_rate)^n <= 0.05 (2995 for 0.001). Throws std::invalid_argument unless
// 0 < target_rate < 1.
int runs_needed_for_bound_95(double target_rate);

}  // namespace auvplan::sim
