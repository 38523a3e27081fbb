#include "planner/cli/navigation_summary.hpp"

#include <cstdio>

namespace auvplan::cli {

namespace {

const char* source_name(generator::NavigationSource s) {
  switch (s) {
    case generator::NavigationSource::Propagated:
      return "propagated";
    case generator::NavigationSource::GrowthOnly:
      return "growth_only";
    case generator::NavigationSource::GrowthOverride:
      return "growth_override";
  }
  return "unknown";
}

}  // namespace

nlohmann::json navigation_summary(const generator::Mission& m) {
  const generator::Navigation& n = m.navigation;
  nlohmann::json j{{"source", source_name(n.source)},
                   {"grade", n.grade.empty() ? nlohmann::json() : nlohmann::json(n.grade)},
                   {"growth_straight_per_m", n.growth_straight_per_m},
                   {"growth_turning_per_m", n.growth_turning_per_m},
                   {"horizon_m", n.horizon_m},
                   {"max_uncertainty_m", n.max_uncertainty_m},
                   {"gps_fix_uncertainty_m", m.gps.fix_uncertainty_m},
                   {"simulated_noise_scale", n.simulated_noise_scale}};
  return j;
}

std::string navigation_line(const generator::Mission& m) {
  const generator::Navigation& n = m.navigation;
  char text[400];
  switch (n.source) {
    case generator::NavigationSource::Propagated:
      std::snprintf(text, sizeof text,
                    "navigation: propagated from grade %s: 3-sigma %.4g + %.4g per m, valid up to %.0f m after a fix "
                    "(cap %.2f m)",
                    n.grade.c_str(), m.gps.allowed ? m.gps.fix_uncertainty_m : n.initial_uncertainty_m,
                    n.growth_straight_per_m, n.horizon_m, n.max_uncertainty_m);
      break;
    case generator::NavigationSource::GrowthOnly:
      std::snprintf(text, sizeof text,
                    "navigation: the mission's growth %.4g per m (no vehicle sensors named); the simulated vehicle "
                    "flies the calibrated grade x %.3g, matched at %.0f m",
                    n.growth_straight_per_m, n.simulated_noise_scale, n.horizon_m);
      break;
    case generator::NavigationSource::GrowthOverride:
      std::snprintf(text, sizeof text,
                    "navigation: the mission's growth %.4g per m overrides grade %s's propagation; the simulated "
                    "vehicle flies the grade as named",
                    n.growth_straight_per_m, n.grade.c_str());
      break;
  }
  return text;
}

}  // namespace auvplan::cli
