// The planner's navigation numbers from the vehicle's sensors (issue 14): propagation, the horizon's linear bound,
// and the growth-only missions' matched simulated vehicle.
#include "generator/navigation_model.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

nlohmann::json graded(const std::string& grade, bool gps) {
  nlohmann::json j = testing::box_mission();
  j.erase("navigation");
  j["vehicle"]["navigation_grade"] = grade;
  j["area"]["polygon"] = {{0, 0}, {600, 0}, {600, 350}, {0, 350}};
  j["start"]["uncertainty_m"] = 4.5;
  j["sonar"]["range_per_side_m"] = 50;
  if (gps) j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"surface_time_s", 10}};
  return j;
}

TEST_CASE("a heading-bias walk makes the error grow like distance^1.5: the analytic value on a straight") {
  // Only the walk (no white noise, no scale error, a perfect start): sigma = q v t^1.5 / sqrt(3) across track.
  NavigationSensors s;
  s.heading_noise_rad = s.velocity_noise_mps = s.velocity_scale_sigma = 0.0;
  s.heading_bias_walk_rad_rts = 1.3e-3;
  const double v = 1.2;
  const auto e = propagate_straight(s, {}, start_covariance(s, 0.0), v, {300.0, 600.0, 1200.0});
  for (const PropagatedError& x : e) {
    const double t = x.distance_m / v;
    CHECK(x.across_track_sigma_m == doctest::Approx(1.3e-3 * v * std::pow(t, 1.5) / std::sqrt(3.0)).epsilon(0.01));
  }
  CHECK(e[2].across_track_sigma_m / e[1].across_track_sigma_m == doctest::Approx(std::pow(2.0, 1.5)).epsilon(0.01));
}

TEST_CASE("the linear model bounds the propagated 3-sigma everywhere up to its horizon, and not far beyond") {
  const Mission m = parse_mission(graded("mems_ahrs_dvl", true).dump());
  REQUIRE(m.navigation.source == NavigationSource::Propagated);
  const double h = m.navigation.horizon_m;
  const LinearNavigationModel lm = linear_model(m, m.navigation.sensors, h);
  CHECK(lm.growth_per_m == doctest::Approx(m.navigation.growth_straight_per_m));
  CHECK(m.navigation.max_uncertainty_m == doctest::Approx(lm.max_uncertainty_m));
  // From the start (the mission's 4.5 m) the linear model stays above the propagated error up to H ...
  const ErrorCovariance start = start_covariance(m.navigation.sensors, 4.5);
  std::vector<double> d;
  for (int i = 1; i <= 20; ++i) d.push_back(h * i / 20.0);
  for (const PropagatedError& e : propagate_straight(m.navigation.sensors, m.current, start, 1.2, d)) {
    CHECK(4.5 + lm.growth_per_m * e.distance_m >= e.radial_three_sigma_m - 1e-9);
  }
  // ... and the error keeps growing faster than linearly: at 3 H the linear extrapolation is short.
  const auto far = propagate_straight(m.navigation.sensors, m.current, start, 1.2, {3.0 * h});
  CHECK(far[0].radial_three_sigma_m > 4.5 + lm.growth_per_m * 3.0 * h);
  // The cap is the smallest reset plus the growth over the horizon.
  CHECK(lm.max_uncertainty_m == doctest::Approx(std::min(4.5, lm.fix_uncertainty_m) + lm.growth_per_m * h));
  // A fix taken while turning at the surface leaves about 1 m (GPS 1.5 m per axis, 12 fixes and the filter).
  CHECK(lm.fix_uncertainty_m > 0.5);
  CHECK(lm.fix_uncertainty_m < 2.0);
}

TEST_CASE("the grades order as their sensors: a fibre-optic INS grows slowest, no DVL fastest") {
  const Mission m = parse_mission(graded("mems_ahrs_dvl", true).dump());
  const auto growth = [&](const char* grade) {
    return linear_model(m, find_navigation_grade(grade)->sensors, 1000.0).growth_per_m;
  };
  CHECK(growth("fog_ins_dvl") < growth("mems_ahrs_dvl"));
  CHECK(growth("mems_ahrs_dvl") < growth("mems_ahrs_no_dvl"));
  // The FOG's error is the DVL's scale error and the turn-on bias: 3 x sqrt(0.2 %^2 + 0.0175 %^2) per m at most.
  CHECK(growth("fog_ins_dvl") < 3.0 * 0.0021);
  // Without GPS the MEMS AHRS cannot survey the 600 x 350 m area (its error passes the swath), the FOG INS can, with
  // the whole lawnmower as its horizon.
  const Mission fog = parse_mission(graded("fog_ins_dvl", false).dump());
  CHECK(fog.navigation.horizon_m > 4 * 600.0);
  CHECK_THROWS_AS(parse_mission(graded("mems_ahrs_dvl", false).dump()), model::InputError);
}

TEST_CASE("a growth-only mission flies the calibrated grade scaled to match its numbers at the horizon") {
  const Mission m = parse_mission(testing::box_mission().dump());  // 0.04 per m, no grade
  REQUIRE(m.navigation.source == NavigationSource::GrowthOnly);
  CHECK(m.navigation.growth_straight_per_m == 0.04);  // the mission's own numbers plan
  CHECK(m.navigation.max_uncertainty_m == 0.0);       // and hold at any distance: no cap
  const double k = m.navigation.simulated_noise_scale;
  CHECK(k > 0.0);
  CHECK(m.navigation.sensors.heading_bias_walk_rad_rts ==
        doctest::Approx(k * default_navigation_grade().sensors.heading_bias_walk_rad_rts));
  CHECK(m.navigation.sensors.gps_noise_m == default_navigation_grade().sensors.gps_noise_m);
  // The scaled vehicle's 3-sigma at the horizon is the mission's 0.04 per m there (the slowest speed: 1 m/s).
  const double h = m.navigation.horizon_m;
  const auto e =
      propagate_straight(m.navigation.sensors, m.current, start_covariance(m.navigation.sensors, 0.0), 1.0, {h});
  CHECK(e[0].radial_three_sigma_m == doctest::Approx(0.04 * h).epsilon(1e-3));
}

TEST_CASE("a mission that names its grade and also gives growth numbers keeps them, and flies the grade as named") {
  nlohmann::json j = graded("mems_ahrs_dvl", true);
  j["navigation"] = {{"growth_straight_per_m", 0.002}};
  const Mission m = parse_mission(j.dump());
  CHECK(m.navigation.source == NavigationSource::GrowthOverride);
  CHECK(m.navigation.growth_straight_per_m == 0.002);
  CHECK(m.navigation.simulated_noise_scale == 1.0);
  CHECK(m.navigation.sensors == find_navigation_grade("mems_ahrs_dvl")->sensors);
}

TEST_CASE("a horizon the mission fixes is used as given") {
  nlohmann::json j = graded("mems_ahrs_dvl", true);
  j["navigation"] = {{"horizon_m", 1500}};
  const Mission m = parse_mission(j.dump());
  CHECK(m.navigation.horizon_m == 1500.0);
  const Mission chosen = parse_mission(graded("mems_ahrs_dvl", true).dump());
  CHECK(m.navigation.growth_straight_per_m > chosen.navigation.growth_straight_per_m);  // a longer horizon, steeper
}

TEST_CASE("a grade whose error reaches the swath before the area is covered, without GPS, is rejected naming it") {
  nlohmann::json j = graded("mems_ahrs_no_dvl", false);
  try {
    parse_mission(j.dump(), "m.json");
    FAIL("expected an InputError");
  } catch (const model::InputError& e) {
    CHECK(std::string(e.what()).rfind("m.json: /navigation: the area cannot be covered: with the vehicle's navigation "
                                      "(grade \"mems_ahrs_no_dvl\")",
                                      0) == 0);
  }
}

}  // namespace
}  // namespace auvplan::generator
