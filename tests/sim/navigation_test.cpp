// The navigation filter against the truth: its error stays inside its own 3-sigma bound, and GPS fixes collapse it.
#include <doctest/doctest.h>

#include <cmath>

#include "generator/navigation_model.hpp"
#include "sim/current.hpp"
#include "sim/guidance.hpp"
#include "sim/navigation.hpp"
#include "sim/random.hpp"
#include "sim/sensors.hpp"
#include "sim/simulation.hpp"
#include "sim/vehicle.hpp"
#include "tests/sim/test_paths.hpp"

namespace {

using namespace auvplan::sim;

SensorParams drifting_sensors() {
  SensorParams s;
  s.heading_bias_initial_rad = 0.01;
  s.heading_bias_walk_rad_rts = 5e-4;
  s.velocity_scale_sigma = 0.005;
  return s;
}

struct Counts {
  long steps = 0;
  long inside = 0;
  double nees = 0.0;
};

// Drives the vehicle along `path` with the tracker on the estimate; counts steps with both position errors inside
// 3 sigma of the filter's covariance.
Counts run(const auvplan::generator::Path& path, const SensorParams& sensors, std::uint64_t seed, double dt) {
  Rng rng(seed);
  VehicleState initial;
  initial.position = {path.segments[0].start.x_m, path.segments[0].start.y_m, path.segments[0].start_depth_m};
  initial.heading_rad = path.segments[0].start.heading_rad;
  initial.surge_mps = 1.2;
  Vehicle vehicle(VehicleParams{}, initial);
  SensorSuite suite(sensors, rng);
  CurrentParams water;
  water.mean_mps = {0.1, 0.05};
  water.variation_sigma_mps = 0.05;
  OceanCurrent current(water);
  Navigation nav(initial.position + Eigen::Vector3d(rng.normal(0.0, 1.5), rng.normal(0.0, 1.5), 0.0), 1.5, sensors);
  Tracker tracker(path, GuidanceParams{});
  Counts c;
  while (!tracker.finished() && vehicle.state().time_s < 4000.0) {
    const auto command = tracker.update(nav.estimate(), vehicle.state().time_s, dt);
    vehicle.step(command, current.step(dt, rng), dt);
    nav.step(suite.read(vehicle.state(), dt, rng), dt);
    const Eigen::Vector2d error = vehicle.state().position.head<2>() - nav.horizontal().position();
    const Eigen::Matrix2d P = nav.horizontal().position_covariance();
    ++c.steps;
    c.nees += error.x() * error.x() / P(0, 0) + error.y() * error.y() / P(1, 1);
    if (std::abs(error.x()) <= 3.0 * std::sqrt(P(0, 0)) && std::abs(error.y()) <= 3.0 * std::sqrt(P(1, 1))) ++c.inside;
  }
  return c;
}

}  // namespace

TEST_CASE("the filter's horizontal error stays inside its 3-sigma bound in at least 99 % of the steps") {
  const auto path = auvplan::sim::testing::lawnmower(600.0, 350.0, 50.0, 20.0, 1.2);
  Counts total;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Counts c = run(path, drifting_sensors(), seed, 0.2);
    CHECK(c.steps > 10000);  // about 2400 s of survey at 0.2 s per step
    total.steps += c.steps;
    total.inside += c.inside;
    total.nees += c.nees;
  }
  const double fraction = static_cast<double>(total.inside) / static_cast<double>(total.steps);
  MESSAGE("inside 3 sigma: " << fraction * 100.0 << " % of " << total.steps << " steps; mean normalised squared error per axis " << total.nees / (2.0 * static_cast<double>(total.steps)));
  CHECK(fraction >= 0.99);
  // And not by being loose: the normalised squared error averages near 1 (a consistent filter).
  const double nees = total.nees / (2.0 * static_cast<double>(total.steps));
  CHECK(nees > 0.5);
  CHECK(nees < 2.0);
}

TEST_CASE("GPS fixes at the surface collapse the horizontal covariance") {
  using namespace auvplan::sim::testing;
  auvplan::generator::Path path;
  path.segments.push_back(straight(0.0, 0.0, 1200.0, 0.0, 0.0, 0.0, 1.5, Activity::Transit));  // at the surface
  SensorParams sensors = drifting_sensors();
  sensors.gps_time_to_fix_s = 1e9;  // no fix during the run
  // First the drift builds up without fixes ...
  Rng rng(7);
  Navigation nav(Eigen::Vector3d::Zero(), 1.5, sensors);
  VehicleState truth;
  truth.surge_mps = 1.5;
  truth.ground_velocity = {1.5, 0.0, 0.0};
  SensorSuite no_gps(sensors, rng);
  for (int i = 0; i < 8000; ++i) {  // 800 s at 0.1 s, straight east at the surface
    truth.time_s += 0.1;
    truth.position.x() += 0.15;
    nav.step(no_gps.read(truth, 0.1, rng), 0.1);
  }
  const double drifted = std::sqrt(nav.horizontal().position_covariance()(1, 1));
  const double bias_sigma_before = std::sqrt(nav.horizontal().covariance()(2, 2));
  CHECK(drifted > 5.0);  // across-track sigma grows with the heading-bias walk
  // ... then the same vehicle receives a fix per second once it has been at the surface for 7.5 s.
  SensorParams with_fix = sensors;
  with_fix.gps_time_to_fix_s = 7.5;
  SensorSuite gps(with_fix, rng);
  int fixes = 0;
  for (int i = 0; i < 300; ++i) {  // 30 s
    truth.time_s += 0.1;
    truth.position.x() += 0.15;
    const SensorReadings r = gps.read(truth, 0.1, rng);
    fixes += r.gps ? 1 : 0;
    nav.step(r, 0.1);
  }
  CHECK(fixes == 23);  // the first after 7.5 s, then one per second until 30 s
  const Eigen::Matrix2d P = nav.horizontal().position_covariance();
  MESSAGE("across-track sigma " << drifted << " m before, " << std::sqrt(P(1, 1)) << " m after the fixes");
  CHECK(std::sqrt(P(0, 0)) < 1.0);
  CHECK(std::sqrt(P(1, 1)) < 1.0);
  // The heading bias becomes observable from the fixes while moving: its sigma shrinks below the prior's.
  CHECK(std::sqrt(nav.horizontal().covariance()(2, 2)) < 0.5 * bias_sigma_before);
}

TEST_CASE("the heading-bias error is continuous through a turn: neighbouring legs stay together at the joined end") {
  // Why GPS fixes belong in the middle of the legs (docs/simulation.md, "Where to take the fixes"): two 600 m legs
  // 100 m apart joined by a half circle, calibrated noise, no fix. The across-track navigation errors of the two
  // legs differ little where the turn joins them and much at the far end, where the lane opens.
  using namespace auvplan::sim::testing;
  auvplan::generator::Path path;
  path.segments.push_back(straight(0.0, 0.0, 600.0, 0.0, 20.0, 20.0, 1.2));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 600.0, 50.0, 50.0, -M_PI / 2, M_PI, 20.0, 20.0, 1.2));
  path.segments.push_back(straight(600.0, 100.0, 0.0, 100.0, 20.0, 20.0, 1.2));
  SimulationParams params;  // the calibrated defaults: heading-bias walk 1.3e-3 rad/sqrt(s)
  double joined2 = 0.0, far2 = 0.0, end2 = 0.0;
  const int runs = 30;
  for (int seed = 1; seed <= runs; ++seed) {
    const Trajectory t = simulate(path, params, static_cast<std::uint64_t>(seed));
    REQUIRE(t.completed);
    const TrajectorySample *a0 = nullptr, *a1 = nullptr, *b0 = nullptr, *b1 = nullptr;
    for (const TrajectorySample& s : t.samples) {
      if (s.segment == 0 && a0 == nullptr) a0 = &s;
      if (s.segment == 0) a1 = &s;
      if (s.segment == 2 && b0 == nullptr) b0 = &s;
      if (s.segment == 2) b1 = &s;
    }
    REQUIRE(b1 != nullptr);
    const auto across = [](const TrajectorySample* s) { return s->true_y_m - s->est_y_m; };
    joined2 += std::pow(across(a1) - across(b0), 2) / runs;  // both legs at x = 600
    far2 += std::pow(across(a0) - across(b1), 2) / runs;     // both legs at x = 0
    end2 += std::pow(across(b1), 2) / runs;
  }
  MESSAGE("RMS difference of the legs' across-track errors: joined end " << std::sqrt(joined2) << " m, far end "
                                                                          << std::sqrt(far2) << " m");
  CHECK(std::sqrt(far2) > 10.0);                      // 1 sigma of the lane's opening after 1,160 m without a fix
  CHECK(std::sqrt(joined2) < 2.0);                    // measured 0.56 m against 18.4 m: the turn keeps them together
  CHECK(std::sqrt(joined2) < 0.1 * std::sqrt(far2));
  CHECK(std::sqrt(far2) == doctest::Approx(std::sqrt(end2)).epsilon(0.2));  // the far end: the second leg's error
}

namespace {

// 3 x the RMS of the true-minus-estimated across-track error at each distance of a straight flown at 1.2 m/s (no
// current, no GPS), over `runs` runs of the simulated vehicle's sensors and filter.
std::vector<double> monte_carlo_across_3sigma(const SensorParams& sensors, double start_sigma_m,
                                              const std::vector<double>& distances_m, int runs) {
  const double dt = 0.2, v = 1.2;
  std::vector<double> sum2(distances_m.size(), 0.0);
  for (int run = 0; run < runs; ++run) {
    Rng rng(7000 + static_cast<std::uint64_t>(run));
    VehicleState initial;
    initial.position = Eigen::Vector3d(0.0, 0.0, 10.0);  // submerged: no GPS
    initial.surge_mps = v;
    initial.ground_velocity = Eigen::Vector3d(v, 0.0, 0.0);
    Vehicle vehicle(VehicleParams{}, initial);
    SensorSuite suite(sensors, rng);
    Navigation nav(Eigen::Vector3d(rng.normal(0.0, start_sigma_m), rng.normal(0.0, start_sigma_m), 10.0),
                   start_sigma_m, sensors);
    std::size_t next = 0;
    while (next < distances_m.size()) {
      // Hold the true heading east (the truth flies the line; only the navigation errs).
      vehicle.step(ActuatorCommand{v, 0.0, 0.0}, Eigen::Vector2d::Zero(), dt);
      nav.step(suite.read(vehicle.state(), dt, rng), dt);
      if (vehicle.state().position.x() >= distances_m[next]) {
        const double e = vehicle.state().position.y() - nav.horizontal().position().y();
        sum2[next++] += e * e;
      }
    }
  }
  std::vector<double> out;
  for (double s : sum2) out.push_back(3.0 * std::sqrt(s / runs));
  return out;
}

}  // namespace

TEST_CASE("the planner's error propagation matches Monte Carlo of the simulator's own error model within 10 %") {
  // Issue 14: the 3-sigma the plan credits comes from generator/navigation_model.hpp; here its across-track figure
  // against 300 runs of the sensors and filter the simulated vehicle flies, for the calibrated grade and the
  // fibre-optic INS (whose turn-on heading bias makes the error grow linearly).
  const std::vector<double> distances{150.0, 300.0, 600.0};
  for (const std::string name : {"mems_ahrs_dvl", "fog_ins_dvl"}) {
    CAPTURE(name);
    const auto grade = auvplan::generator::find_navigation_grade(name);
    REQUIRE(grade);
    const double start_sigma = 1.5;
    const auto model = auvplan::generator::propagate_straight(
        grade->sensors, {}, auvplan::generator::start_covariance(grade->sensors, 3.0 * start_sigma), 1.2, distances);
    const std::vector<double> mc = monte_carlo_across_3sigma(grade->sensors, start_sigma, distances, 300);
    for (std::size_t i = 0; i < distances.size(); ++i) {
      CAPTURE(distances[i]);
      MESSAGE(name << " at " << distances[i] << " m: propagated 3-sigma " << 3.0 * model[i].across_track_sigma_m
                   << " m, Monte Carlo " << mc[i] << " m");
      CHECK(3.0 * model[i].across_track_sigma_m == doctest::Approx(mc[i]).epsilon(0.10));
      // The radial bound the planner uses is at least the across-track figure.
      CHECK(model[i].radial_three_sigma_m >= 3.0 * model[i].across_track_sigma_m);
    }
  }
}
