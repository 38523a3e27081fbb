#include "generator/navigation_model.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "generator/gps_path.hpp"
#include "generator/json_reader.hpp"
#include "generator/survey_planner.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

constexpr double kStepS = 1.0;        // propagation step: the error model is smooth at this scale (tests)
constexpr double kMaxSteps = 1000.0;  // longer stretches take longer steps (a 1e8 m area must not take 1e8 steps)

// P propagated over `distance_m` flown straight (east) at `speed_mps`.
void advance(const NavigationSensors& s, ErrorCovariance& P, double speed_mps, double distance_m) {
  const double total_s = distance_m / speed_mps;
  const double step_s = std::max(kStepS, total_s / kMaxSteps);
  const Eigen::Vector2d v(speed_mps, 0.0);
  for (double t = 0.0; t < total_s - 1e-9;) {
    const double dt = std::min(step_s, total_s - t);
    predict_error_covariance(P, v, dt, step_noise(s, dt));
    t += dt;
  }
}

// A lawnmower's U-turn between legs `spacing_m` apart: two quarter arcs (or a half circle) and the straight between.
double u_turn_m(double spacing_m, double rho_m) {
  return std::numbers::pi * std::max(spacing_m / 2.0, rho_m) + std::max(0.0, spacing_m - 2.0 * rho_m);
}

double slowest_speed(const Mission& m) {
  return std::min(m.vehicle.survey_speed_mps, m.vehicle.transit_speed_mps);
}

// The generator's GPS transits join the end of one leg to the start of the next (gps_path.hpp): the climb, the
// surface stretch and the descent lie on the U-turn between them (or on its helix loops, of the minimum turning
// radius), so the fixes are taken while turning, which makes the heading bias observable.
ErrorCovariance fix_of(const Mission& m, const NavigationSensors& s, const ErrorCovariance& before) {
  const double rho = m.vehicle.min_turn_radius_m;
  const double turn_radius = std::max(m.sonar_range_per_side_m * 0.9, rho);  // a spacing of about one swath
  const double climb = m.depth_m / std::tan(m.vehicle.max_pitch_rad);
  const double turn = std::numbers::pi * turn_radius;
  const bool helix = turn < 2.0 * climb + m.gps.surface_distance_m;
  const double surface = helix ? m.gps.surface_distance_m : std::max(m.gps.surface_distance_m, turn - 2.0 * climb);
  return covariance_after_surface_fix(s, before, m.vehicle.transit_speed_mps, surface, m.gps.surface_time_s,
                                      helix ? rho : turn_radius);
}

// 3 sigma of the position error in its worst direction.
double three_sigma_radial(const ErrorCovariance& P) {
  const Eigen::Matrix2d position = P.topLeftCorner<2, 2>();
  return 3.0 *
         std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(position).eigenvalues().maxCoeff()));
}

struct Candidate {
  LinearNavigationModel model;
  double estimated_time_s = std::numeric_limits<double>::infinity();
};

// The mission with the linear model's numbers, as the Problem Generator will see it.
Mission with_model(const Mission& m, const LinearNavigationModel& lm) {
  Mission c = m;
  c.navigation.growth_straight_per_m = lm.growth_per_m;
  c.navigation.growth_turning_per_m = lm.growth_per_m;
  c.navigation.horizon_m = lm.horizon_m;
  c.navigation.max_uncertainty_m = lm.max_uncertainty_m;
  if (m.gps.allowed) c.gps.fix_uncertainty_m = std::max(m.gps.fix_uncertainty_m, lm.fix_uncertainty_m);
  return c;
}

// The operation time of the lawnmower the survey planner lays out for these numbers: legs, U-turns, and the fixes
// its count needed (each priced as a GPS transit instead of the U-turn).
Candidate evaluate(const Mission& m, const LinearNavigationModel& lm) {
  Candidate c;
  c.model = lm;
  const Mission mm = with_model(m, lm);
  LegCount count;
  SurveyLayout layout;
  try {
    layout = plan_survey(mm, &count);
  } catch (const model::InputError&) {
    return c;  // no lawnmower under this horizon
  }
  const double s = layout.spacing_m;
  const double turn_s = u_turn_m(s, m.vehicle.min_turn_radius_m) / m.vehicle.transit_speed_mps;
  double fix_extra_s = 0.0;
  if (count.assumed_fixes > 0) {
    const GpsTransit g =
        plan_gps_transit(Pose2{layout.leg_length_m, 0.0, 0.0}, Pose2{layout.leg_length_m, s, std::numbers::pi}, mm);
    fix_extra_s = std::max(0.0, g.time_s - turn_s);
  }
  const int n = count.legs;
  // Each leg flown l + 2u (eq. 4-2), u taken as half the cap.
  const double leg_s = (layout.leg_length_m + lm.max_uncertainty_m) / m.vehicle.survey_speed_mps;
  c.estimated_time_s = n * leg_s + (n - 1) * turn_s + count.assumed_fixes * fix_extra_s;
  return c;
}

}  // namespace

ErrorCovariance start_covariance(const NavigationSensors& s, double start_three_sigma_m) {
  ErrorVector d;
  const double p = start_three_sigma_m / 3.0;
  d << p * p, p * p, s.heading_bias_initial_rad * s.heading_bias_initial_rad,
      s.velocity_scale_sigma * s.velocity_scale_sigma;
  return d.asDiagonal();
}

ErrorCovariance covariance_after_surface_fix(const NavigationSensors& s, ErrorCovariance P, double speed_mps,
                                             double surface_run_m, double hold_s, double turn_radius_m) {
  const double run_s = speed_mps > 0.0 ? surface_run_m / speed_mps : 0.0;
  // At least one fix: the generator's surface phase lasts the sensors' time to a fix (gps_path.hpp).
  const double total_s = std::max(run_s + hold_s, s.gps_time_to_fix_s);
  const double variance = s.gps_noise_m * s.gps_noise_m;
  const double period = std::max(s.gps_period_s, 1e-3);
  // Beyond a few hundred fixes the covariance has converged; a surface hold of 1e8 s must not take 1e8 updates.
  const double last_fix_s = std::min(total_s, s.gps_time_to_fix_s + 300.0 * period);
  const auto heading_at = [&](double t) {
    return turn_radius_m > 0.0 ? speed_mps * std::min(t, run_s) / turn_radius_m : 0.0;
  };
  const auto velocity_at = [&](double t) {
    const double v = t < run_s ? speed_mps : 0.0;
    return Eigen::Vector2d(v * std::cos(heading_at(t)), v * std::sin(heading_at(t)));
  };
  double t = 0.0;
  for (double fix_at = s.gps_time_to_fix_s; fix_at <= last_fix_s + 1e-9; fix_at += period) {
    // Move (or hold) up to the fix, then update.
    while (t < fix_at - 1e-12) {
      const double dt = std::min(kStepS, fix_at - t);
      predict_error_covariance(P, velocity_at(t + dt / 2.0), dt, step_noise(s, dt));
      t += dt;
    }
    position_fix_update(P, variance);
  }
  // Into the frame of the final heading, so the straight that follows can be flown east.
  const double end_heading = heading_at(run_s);
  ErrorCovariance T = ErrorCovariance::Identity();
  T(0, 0) = T(1, 1) = std::cos(end_heading);
  T(0, 1) = std::sin(end_heading);
  T(1, 0) = -std::sin(end_heading);
  return T * P * T.transpose();
}

std::vector<PropagatedError> propagate_straight(const NavigationSensors& s, const CurrentDescription& current,
                                                const ErrorCovariance& initial, double speed_mps,
                                                const std::vector<double>& distances_m) {
  std::vector<PropagatedError> out;
  ErrorCovariance P = initial;
  const double initial_trace = initial(0, 0) + initial(1, 1);
  const double initial_worst =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(initial.topLeftCorner<2, 2>()).eigenvalues().maxCoeff();
  const double mean_current = std::hypot(current.east_mps, current.north_mps);
  double d = 0.0;
  for (double target : distances_m) {
    if (target > d) advance(s, P, speed_mps, target - d);
    d = std::max(d, target);
    const double t = d / speed_mps;
    // Without a DVL the current is not seen: its variation is an error per axis, its mean a drift.
    const double current_variance = s.velocity_over_ground ? 0.0 : integrated_current_variance(current, t);
    const double drift = s.velocity_over_ground ? 0.0 : mean_current * t;
    PropagatedError e;
    e.distance_m = d;
    e.across_track_sigma_m = std::sqrt(std::max(0.0, P(1, 1) + current_variance));
    // Along any path: the initial error in its worst direction plus what the straight added across and along
    // track (a turn can rotate either into the direction that matters), plus the current's without a DVL.
    const double grown = P(0, 0) + P(1, 1) - initial_trace;
    e.radial_three_sigma_m = 3.0 * std::sqrt(std::max(0.0, initial_worst + grown + 2.0 * current_variance)) + drift;
    out.push_back(e);
  }
  return out;
}

LinearNavigationModel linear_model(const Mission& m, const NavigationSensors& s, double horizon_m) {
  LinearNavigationModel lm;
  lm.horizon_m = horizon_m;
  const double v = slowest_speed(m);
  std::vector<double> grid;
  const int points = 50;
  for (int i = 1; i <= points; ++i) grid.push_back(horizon_m * i / points);
  const auto slope_of = [&](const ErrorCovariance& P0, double* r0) {
    *r0 = three_sigma_radial(P0);
    double slope = 0.0;
    for (const PropagatedError& e : propagate_straight(s, m.current, P0, v, grid)) {
      slope = std::max(slope, (e.radial_three_sigma_m - *r0) / e.distance_m);
    }
    return slope;
  };
  const ErrorCovariance start = start_covariance(s, m.navigation.initial_uncertainty_m);
  double r_start = 0.0;  // the start's 3-sigma: the mission's own, by construction
  lm.growth_per_m = slope_of(start, &r_start);
  double u_min = m.navigation.initial_uncertainty_m;
  if (m.gps.allowed) {
    // The fix a vehicle reaches when it fixes every H metres: iterate to the periodic state.
    ErrorCovariance P = fix_of(m, s, start);
    for (int i = 0; i < 6; ++i) {  // converges in 2-4 (the bias variance after the fix to 0.1 %)
      ErrorCovariance before = P;
      advance(s, before, v, horizon_m);
      const double bias_before = P(2, 2);
      P = fix_of(m, s, before);
      if (std::abs(P(2, 2) - bias_before) <= 1e-3 * std::max(bias_before, 1e-18)) break;
    }
    double r_fix = 0.0;
    lm.growth_per_m = std::max(lm.growth_per_m, slope_of(P, &r_fix));
    lm.fix_uncertainty_m = std::max(r_fix, m.gps.fix_uncertainty_m);
    u_min = std::min(u_min, lm.fix_uncertainty_m);
  }
  lm.max_uncertainty_m = u_min + lm.growth_per_m * horizon_m;
  return lm;
}

namespace {

// The length of the lawnmower the survey planner lays for `m` without fixes: the start's approach, the legs and
// the U-turns (an upper bound on any stretch between fixes of the plans the generated problem allows).
double lawnmower_length_m(const Mission& m, double run_in_out_per_leg_m = 0.0, bool allow_fixes = true) {
  Mission flat = m;
  flat.navigation.max_uncertainty_m = 0.0;  // the length the growth implies, not what a trial cap would allow
  flat.gps.allowed = flat.gps.allowed && allow_fixes;
  LegCount count;
  const SurveyLayout layout = plan_survey(flat, &count);
  const double rho = m.vehicle.min_turn_radius_m;
  const double turn_m = u_turn_m(layout.spacing_m, rho);
  const Point2 entry =
      layout.legs.empty() ? Point2{m.start.x_m, m.start.y_m} : layout.find_waypoint(layout.legs.front().a)->position;
  const double approach_m = std::hypot(entry.x_m - m.start.x_m, entry.y_m - m.start.y_m) + 2.0 * std::numbers::pi * rho;
  const double n = static_cast<double>(layout.legs.size());
  // Detours a plan may add between fixes: out to each communication area and contact and back.
  const Point2 c{(layout.rectangle[0].x_m + layout.rectangle[2].x_m) / 2.0,
                 (layout.rectangle[0].y_m + layout.rectangle[2].y_m) / 2.0};
  double detours_m = 0.0;
  // A hand-over may leave from one leg end and return to another: out to the area's farthest vertex and back, and
  // across the rectangle.
  const double diagonal =
      std::hypot(layout.rectangle[2].x_m - layout.rectangle[0].x_m, layout.rectangle[2].y_m - layout.rectangle[0].y_m);
  for (const CommArea& a : m.comm_areas) {
    double farthest = 0.0;
    for (const Point2& p : a.polygon) farthest = std::max(farthest, std::hypot(p.x_m - c.x_m, p.y_m - c.y_m));
    detours_m += 2.0 * farthest + diagonal;
  }
  for (const Contact& k : m.contacts) detours_m += 2.0 * std::hypot(k.position.x_m - c.x_m, k.position.y_m - c.y_m);
  return approach_m + n * (layout.leg_length_m + run_in_out_per_leg_m) + std::max(0.0, n - 1.0) * turn_m + detours_m;
}

// The noise scale k at which the default grade's propagated 3-sigma at the horizon meets the mission's own linear
// numbers there: the growth-only mission's vehicle (docs/mission-format.md, "Navigation model").
double matching_noise_scale(const Mission& m, double horizon_m) {
  const double target = m.navigation.growth_straight_per_m * horizon_m;
  if (!(target > 0.0)) return 0.0;
  // Every noise and the start's bias and scale scale by k, so the covariance (from a perfect start) scales by k^2
  // and its 3-sigma by k: one propagation gives k. (The calibrated grade has a DVL: no current enters.)
  const NavigationSensors& base = default_navigation_grade().sensors;
  const double unit = propagate_straight(base, m.current, start_covariance(base, 0.0), slowest_speed(m), {horizon_m})
                          .back()
                          .radial_three_sigma_m;
  return unit > 0.0 ? target / unit : 0.0;
}

// The candidate horizons, each handed to `consider`: the whole no-fix lawnmower (its length iterated to a fixed point:
// more legs, a longer horizon, faster growth) and, with GPS, k legs after a fix for k = 1..16 (the descent, k legs,
// k - 1 U-turns).
template <typename Consider>
void choose_horizon(const Mission& m, const Consider& consider) {
  const NavigationSensors& sensors = m.navigation.sensors;
  Mission probe = m;
  probe.navigation.growth_straight_per_m = probe.navigation.growth_turning_per_m = 0.0;
  double h = lawnmower_length_m(probe);
  for (int i = 0; i < 30; ++i) {
    double next = 0.0;
    try {
      // The final layout flies each leg l + 2u (eq. 4-2), u below the trial's cap and the swath (the guard).
      const LinearNavigationModel trial = linear_model(m, sensors, h);
      const double run_in_out = 2.0 * std::min(2.0 * m.sonar_range_per_side_m, trial.max_uncertainty_m);
      next = lawnmower_length_m(with_model(m, trial), run_in_out, false);  // the no-fix candidate
    } catch (const model::InputError&) {
      break;
    }
    if (next <= h * (1.0 + 1e-9)) {
      (void)consider(h * 1.02);  // 2 %: the problem's growths are rounded up move by move
      break;
    }
    h = next;
  }
  if (!m.gps.allowed) return;
  LegCount count;
  const SurveyLayout layout = plan_survey(probe, &count);
  const double descent_m =
      m.depth_m / std::tan(m.vehicle.max_pitch_rad) + 2.0 * std::numbers::pi * m.vehicle.min_turn_radius_m;
  const double turn_m = std::numbers::pi * std::max(m.sonar_range_per_side_m, m.vehicle.min_turn_radius_m);
  // The estimated time falls and then rises with k (fewer fixes, faster growth): stop 3 candidates past the best.
  double best_s = std::numeric_limits<double>::infinity();
  for (int k = 1, since_best = 0; k <= 16 && since_best < 3; ++k) {
    const double t = consider(descent_m + k * layout.leg_length_m + (k - 1) * turn_m);
    if (t < best_s) {
      best_s = t;
      since_best = 0;
    } else {
      ++since_best;
    }
  }
}

}  // namespace

void derive_navigation(Mission& m) {
  Navigation& n = m.navigation;
  if (n.source == NavigationSource::GrowthOnly || n.source == NavigationSource::GrowthOverride) {
    // The mission's own linear numbers are its statement about the vehicle and are taken to hold at any distance:
    // no cap (old missions keep their plans). A growth-only mission's simulated vehicle is the calibrated grade
    // scaled so that its propagated 3-sigma meets those numbers at the length of the no-fix lawnmower, the stretch a
    // plan of the mission flies at most between fixes apart from detours; the model check of `plan` tells whether it
    // held.
    try {
      n.horizon_m = lawnmower_length_m(m);
    } catch (const model::InputError&) {
      // No lawnmower at all: the Problem Generator says why (naming /navigation); nothing to match.
      if (n.source == NavigationSource::GrowthOnly) n.sensors = default_navigation_grade().sensors;
      return;
    }
    if (n.source == NavigationSource::GrowthOnly) {
      n.simulated_noise_scale = matching_noise_scale(m, n.horizon_m);
      n.sensors = scaled(default_navigation_grade().sensors, n.simulated_noise_scale, false);
    }
    return;
  }
  // Propagated: the horizon whose lawnmower is estimated quickest. Without GPS only the whole mission will do; it
  // is found by iterating the lawnmower's length (more legs, longer horizon, faster growth) to a fixed point. A
  // mission that leaves the leg direction free gets the edge whose best horizon is quicker: with a growth that
  // makes long legs end near the swath, legs along the short edge can be several times faster.
  Candidate best;
  GeneratorParameters::LegsAlong best_edge = m.parameters.legs_along;
  using Along = GeneratorParameters::LegsAlong;
  const std::vector<Along> edges =
      m.parameters.legs_along_given
          ? std::vector<Along>{m.parameters.legs_along}
          : std::vector<Along>{m.parameters.legs_along, m.parameters.legs_along == Along::LongestEdge
                                                            ? Along::ShortestEdge
                                                            : Along::LongestEdge};
  for (const Along edge : edges) {
    Mission along = m;
    along.parameters.legs_along = edge;
    const auto consider = [&](double h) {
      const Candidate c = evaluate(along, linear_model(along, n.sensors, h));
      if (c.estimated_time_s < best.estimated_time_s) {
        best = c;
        best_edge = edge;
      }
      return c.estimated_time_s;
    };
    try {
      if (n.horizon_m > 0.0) {  // the mission fixes it (navigation.horizon_m)
        (void)consider(n.horizon_m);
      } else {
        choose_horizon(along, consider);
      }
    } catch (const model::InputError&) {
      // this edge lays no lawnmower at all; the other may
    }
  }
  m.parameters.legs_along = best_edge;
  if (!std::isfinite(best.estimated_time_s)) {
    throw_input_error(m.source, "/navigation",
                      "the area cannot be covered: with the vehicle's navigation (" +
                          (n.grade.empty() ? std::string("its sensors") : "grade \"" + n.grade + "\"") +
                          ") the propagated uncertainty reaches the sonar swath before the legs cover the area width" +
                          (m.gps.allowed ? ", with GPS fixes at any horizon too" : "; allow GPS fixes (/gps)"));
  }
  m = with_model(m, best.model);
}

}  // namespace auvplan::generator
