#include "planner/system/full_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <utility>

#include "generator/comm_planner.hpp"
#include "generator/detour.hpp"
#include "generator/dubins.hpp"
#include "generator/geometry.hpp"
#include "generator/gps_path.hpp"
#include "generator/no_go_check.hpp"
#include "generator/problem_generator.hpp"
#include "generator/revisit_planner.hpp"
#include "generator/rounding.hpp"
#include "generator/transit_planner.hpp"
#include "generator/uncertainty.hpp"
#include "model/error.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"

namespace auvplan::system {

using generator::Activity;
using generator::Mission;
using generator::Move;
using generator::PathSegment;
using generator::Point2;
using generator::Pose2;
using generator::SurveyLayout;

MissionAreas::MissionAreas(const Mission& m) : revisit(generator::revisit_areas(m)), comm(generator::comm_centres(m)) {}

const generator::RevisitArea* MissionAreas::find_revisit(const std::string& name) const {
  for (const auto& a : revisit) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const generator::CommCentre* MissionAreas::find_comm(const std::string& name) const {
  for (const auto& c : comm) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

namespace {

constexpr std::size_t kNoCell = static_cast<std::size_t>(-1);

PathSegment straight(const Pose2& a, const Pose2& b, double depth, double speed, Activity activity,
                     const std::string& action) {
  PathSegment s;
  s.kind = PathSegment::Kind::Straight;
  s.activity = activity;
  s.start = a;
  s.end = b;
  s.start_depth_m = s.end_depth_m = depth;
  s.length_m = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  s.speed_mps = speed;
  s.duration_s = s.length_m / speed;
  s.action = action;
  return s;
}

void append(std::vector<PathSegment>& out, const std::vector<PathSegment>& more) {
  out.insert(out.end(), more.begin(), more.end());
}

// One move flown between two poses: its numbers (unrounded) and its path.
struct Flown {
  Move move;
  bool assigns = false;  // GPS and revisit assign the uncertainty; transit and communication add to it
  bool enters = false;   // transits flown with the zones given: the path enters a grown no-go zone
  std::vector<PathSegment> segments;
};

// A transit whose direct Dubins path enters a grown no-go zone goes around it when `detours` is given and finds a
// clear detour between the actual poses (detour.hpp; the decomposed areas' realisation), else it is flown direct.
Flown fly(const Visit& v, const Pose2& from, const Pose2& to, const Mission& m, const MissionAreas& areas,
          double data_bytes, const std::string& action, const generator::NoGoCheck* zones = nullptr,
          const generator::DetourPlanner* detours = nullptr) {
  const double rho = m.vehicle.min_turn_radius_m;
  const double vt = m.vehicle.transit_speed_mps;
  const double z = m.depth_m;
  Flown f;
  f.move.via = v.via;
  switch (v.move) {
    case MoveKind::Transit: {
      generator::TransitFlight t = generator::fly_transit(from, to, m, zones, detours);
      f.enters = !t.clear;
      t.move.via = f.move.via;
      f.move = std::move(t.move);
      for (const generator::DubinsPath& p : t.paths)
        append(f.segments, generator::to_segments(p, z, vt, Activity::Transit, action));
      break;
    }
    case MoveKind::Gps: {
      if (!m.gps.allowed) throw model::InputError("the plan makes a GPS fix but the mission does not allow them");
      const auto g = generator::plan_gps_transit(from, to, m);
      f.assigns = true;
      f.move.length_m = g.length_m;
      f.move.time_s = g.time_s;
      f.move.uncertainty_m = g.reset_uncertainty_m;
      f.move.helix = g.helix();
      f.segments = generator::gps_segments(g, m, action);
      break;
    }
    case MoveKind::Revisit: {
      const generator::RevisitArea* a = areas.find_revisit(v.via);
      if (a == nullptr) throw model::InputError("the plan revisits an unknown area " + v.via);
      const auto in = generator::dubins_shortest(from, a->entry, rho);
      const auto out = generator::dubins_shortest(a->exit, to, rho);
      f.assigns = true;
      f.move.length_m = in.length_m() + a->length_m + out.length_m();
      f.move.time_s = (in.length_m() + out.length_m()) / vt + a->length_m / m.vehicle.survey_speed_mps;
      f.move.uncertainty_m = a->fix_uncertainty_m +
                             generator::growth_m(m.navigation, a->length_m - a->fix_along_m, 0.0) +
                             generator::growth_m(m.navigation, out);
      f.segments = generator::to_segments(in, z, vt, Activity::Transit, action);
      f.segments.push_back(straight(a->entry, a->exit, z, m.vehicle.survey_speed_mps, Activity::Revisit, action));
      append(f.segments, generator::to_segments(out, z, vt, Activity::Transit, action));
      break;
    }
    case MoveKind::Comm: {
      const generator::CommCentre* c = areas.find_comm(v.via);
      if (c == nullptr) throw model::InputError("the plan communicates in an unknown area " + v.via);
      const auto via = generator::plan_comm_via(from, to, c->centre, c->radius_m);
      f.move.length_m = via.length_m();
      f.move.time_s = via.length_m() / vt;
      f.move.uncertainty_m = generator::growth_m(m.navigation, via.in) + generator::growth_m(m.navigation, via.out);
      f.segments = generator::to_segments(via.in, z, vt, Activity::Transit, action);
      PathSegment hold;  // position keeping at the centre while the data is sent (eq. 4-3: d / r_b)
      hold.kind = PathSegment::Kind::SurfaceHold;
      hold.activity = Activity::Communicate;
      hold.start = hold.end = via.in.end();
      hold.start_depth_m = hold.end_depth_m = z;
      hold.duration_s = c->bit_rate_bytes_per_s > 0.0 ? data_bytes / c->bit_rate_bytes_per_s : 0.0;
      hold.action = action;
      f.segments.push_back(hold);
      append(f.segments, generator::to_segments(via.out, z, vt, Activity::Transit, action));
      break;
    }
  }
  return f;
}

struct LegState {
  double across = 0.0;  // centre line
  double run = 0.0;     // run-in / run-out used for the geometry
};

struct Pass {
  std::vector<Flown> moves;
  std::vector<double> leg_u;  // per visit: uncertainty at the leg's start (surveyed visits)
  Pose2 end;
  double end_u = 0.0, end_data = 0.0;
};

Pose2 leg_pose(const SurveyLayout& base, double along, double across, bool forward) {
  const Point2 p = base.leg_point(along, across);
  const double h = forward ? std::atan2(base.along.y_m, base.along.x_m) : std::atan2(-base.along.y_m, -base.along.x_m);
  return Pose2{p.x_m, p.y_m, h};
}

// A visit's move: its plan step in the final problem's names, its path labelled with it, and the move in the layout.
void add_move(Realisation& out, const Visit& v, const std::string& at, const std::string& entry, Flown& f) {
  verify::PlanStep move;
  move.action = to_string(v.move);
  move.arguments = {at, entry};
  if (!v.via.empty()) move.arguments.push_back(v.via);
  move.line = static_cast<int>(out.steps.size()) + 1;
  out.steps.push_back(move);
  f.move.from = at;
  f.move.to = entry;
  const std::string label = move.to_string();
  for (PathSegment& s : f.segments) s.action = label;
  append(out.path.segments, f.segments);
  out.moves.push_back(f.move);
  switch (v.move) {
    case MoveKind::Transit:
      out.layout.transits.push_back(f.move);
      break;
    case MoveKind::Gps:
      out.layout.gps_transits.push_back(f.move);
      break;
    case MoveKind::Revisit:
      out.layout.revisits.push_back(f.move);
      break;
    case MoveKind::Comm:
      out.layout.comms.push_back(f.move);
      break;
  }
}

// The final problem of the realised layout, and the exact validator's verdict on the plan in it.
void validate_realisation(Realisation& out, const Mission& m) {
  out.data = generator::problem_data(out.layout, m);
  out.domain = model::survey_domain(out.options);
  out.problem = model::survey_problem(out.data, out.options);
  verify::ValidationOptions vo;
  vo.keep_trace = false;  // every state of a long plan would hold memory quadratic in the mission's size
  vo.on_state = [&out](std::size_t, const verify::State& state) {
    const auto t = state.value(verify::GroundName{"total_time", {}});
    out.step_end_times_s.push_back(t ? t->to_double() : 0.0);
  };
  out.validation = verify::validate(out.domain, out.problem, out.steps, vo);
}

}  // namespace

Realisation realise(const Mission& m, const SurveyLayout& base, const MissionAreas& areas, const MissionPlan& plan,
                    const RealiseOptions& options) {
  const int d = m.parameters.decimals;
  const auto up = [d](double v) { return generator::round_up(v, d); };
  const double r = generator::round_down(2.0 * m.sonar_range_per_side_m, d);
  const double l = base.leg_length_m;
  const double leg_growth = up(base.uncertainty_survey_m);
  const double leg_data = up(m.data_per_leg_bytes);
  const double g = m.navigation.growth_straight_per_m;
  const std::size_t n_legs = plan.leg_across.size();

  // Which visit flies each leg; the surveyed legs in across order.
  // A last move that is not followed by a survey (a final data hand-over) may end at a leg an earlier visit flew:
  // only has_survey keeps it from a surveyed leg's end (the original domain does not, the repaired one lets it
  // end the mission anywhere once the width is covered and no data is on board).
  // Such a leg keeps the visit that surveyed it; the last move only ends at its entry pose.
  std::vector<int> visit_of(n_legs, -1);
  for (std::size_t i = 0; i < plan.visits.size(); ++i) {
    const Visit& v = plan.visits[i];
    const bool bad = v.leg < 0 || static_cast<std::size_t>(v.leg) >= n_legs;
    const bool last_to_flown_leg =
        !bad && i + 1 == plan.visits.size() && !v.surveyed && visit_of[static_cast<std::size_t>(v.leg)] != -1;
    if (bad || (visit_of[static_cast<std::size_t>(v.leg)] != -1 && !last_to_flown_leg))
      throw model::InputError("mission plan: visit " + std::to_string(i) + " names a bad or repeated leg");
    if (!last_to_flown_leg) visit_of[static_cast<std::size_t>(v.leg)] = static_cast<int>(i);
  }
  std::vector<int> order(n_legs);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return plan.leg_across[static_cast<std::size_t>(a)] < plan.leg_across[static_cast<std::size_t>(b)];
  });

  std::vector<LegState> state(n_legs);
  for (std::size_t k = 0; k < n_legs; ++k) state[k].across = plan.leg_across[k];

  const auto forward_pass = [&](const std::vector<LegState>& s) {
    Pass p;
    Pose2 pose = m.start;
    double u = up(m.navigation.initial_uncertainty_m);
    double data = 0.0;
    double extra = 0.0;  // growth over the previous leg's run-in and run-out
    for (const Visit& v : plan.visits) {
      const LegState& ls = s[static_cast<std::size_t>(v.leg)];
      const double along_in = v.forward ? -ls.run : l + ls.run;
      const Pose2 to = leg_pose(base, along_in, ls.across, v.forward);
      Flown f = fly(v, pose, to, m, areas, data, "");
      if (f.assigns) {
        u = up(f.move.uncertainty_m);
      } else {
        f.move.uncertainty_m += extra;
        u += up(f.move.uncertainty_m);
      }
      if (v.move == MoveKind::Gps || v.move == MoveKind::Comm) data = 0.0;
      p.moves.push_back(std::move(f));
      p.leg_u.push_back(u);
      if (v.surveyed) {
        u += leg_growth;
        data += leg_data;
        extra = g * 2.0 * ls.run;
        pose = leg_pose(base, v.forward ? l + ls.run : -ls.run, ls.across, v.forward);
      } else {
        extra = 0.0;
        pose = to;
      }
    }
    p.end = pose;
    p.end_u = u + up(extra);
    p.end_data = data;
    return p;
  };

  // Bands are packed `slack` narrower than the pass credits them (see the cycle below).
  double slack = 0.0;
  const auto pack = [&](const Pass& p) {
    std::vector<LegState> next(n_legs);
    std::vector<int> surveyed;
    for (int k : order) {
      const int vi = visit_of[static_cast<std::size_t>(k)];
      next[static_cast<std::size_t>(k)].across = plan.leg_across[static_cast<std::size_t>(k)];
      if (vi >= 0 && plan.visits[static_cast<std::size_t>(vi)].surveyed) {
        surveyed.push_back(k);
        const double u_k = p.leg_u[static_cast<std::size_t>(vi)];
        next[static_cast<std::size_t>(k)].run = u_k;
      }
    }
    const double width = base.area_width_m;
    // The domain credits a leg with the uncertainty it ends with (credit_leg_end): u at its start + leg_growth.
    const auto band = [&](int k) {
      return r - p.leg_u[static_cast<std::size_t>(visit_of[static_cast<std::size_t>(k)])] - leg_growth - slack;
    };
    if (options.pack == Realisation::Pack::Spread) {
      if (surveyed.size() == 1) {
        next[static_cast<std::size_t>(surveyed[0])].across = width / 2.0;
      } else if (!surveyed.empty()) {
        // The places where coverage can be lost: the two outer edges and the n - 1 lanes between neighbours. Eq. 4-1
        // gives each its minimum (the bands touch: an edge keeps u/2 of swath beyond it, a lane (u_i + u_j)/2 of
        // overlap). The width the bands credit beyond the area goes to the places in proportion to what the plan's
        // own model needs there beyond that minimum: the 3-sigma where it is largest along the leg (an edge: the
        // outer leg's, at the end it is flown towards; a lane: the sum of both legs' at the end where that sum is
        // largest), since a leg flown with start uncertainty u ends it with u + growth x (l + 2u).
        const std::size_t n = surveyed.size();
        std::vector<double> u0(n), credited(n), u_at0(n), u_atl(n);
        for (std::size_t i = 0; i < n; ++i) {
          const int vi = visit_of[static_cast<std::size_t>(surveyed[i])];
          u0[i] = p.leg_u[static_cast<std::size_t>(vi)] + slack;
          credited[i] = u0[i] + leg_growth;
          const bool fwd = plan.visits[static_cast<std::size_t>(vi)].forward;
          const double near = u0[i] + g * u0[i], far = u0[i] + g * (l + u0[i]);
          u_at0[i] = fwd ? near : far;
          u_atl[i] = fwd ? far : near;
        }
        std::vector<double> minimum(n + 1), need(n + 1);  // place 0: first edge, i: lane i-1|i, n: last edge
        minimum[0] = credited[0] / 2.0;
        need[0] = std::max(u_at0[0], u_atl[0]);
        minimum[n] = credited[n - 1] / 2.0;
        need[n] = std::max(u_at0[n - 1], u_atl[n - 1]);
        for (std::size_t i = 1; i < n; ++i) {
          minimum[i] = (credited[i - 1] + credited[i]) / 2.0;
          need[i] = std::max(u_at0[i - 1] + u_at0[i], u_atl[i - 1] + u_atl[i]);
        }
        // Swath beyond the area: n r - width = sum of the places' margins.
        double extra = static_cast<double>(n) * r - width;
        double weight = 0.0;
        for (std::size_t i = 0; i <= n; ++i) {
          extra -= minimum[i];
          weight += std::max(0.0, need[i] - minimum[i]);
        }
        std::vector<double> margin(n + 1);
        for (std::size_t i = 0; i <= n; ++i) {
          // A deficit (extra < 0: the bands do not cover) is shared by the lanes only, as equal overlap did.
          const double share = extra >= 0.0 ? (weight > 0.0 ? std::max(0.0, need[i] - minimum[i]) / weight
                                                            : 1.0 / static_cast<double>(n + 1))
                                            : (i == 0 || i == n ? 0.0 : 1.0 / static_cast<double>(n - 1));
          margin[i] = minimum[i] + extra * share;
        }
        double centre = r / 2.0 - margin[0];
        for (std::size_t i = 0; i < n; ++i) {
          next[static_cast<std::size_t>(surveyed[i])].across = centre;
          if (i + 1 < n) centre += r - margin[i + 1];
        }
      }
    } else if (options.from_first_side) {
      double start = 0.0;
      for (int k : surveyed) {
        next[static_cast<std::size_t>(k)].across = start + band(k) / 2.0;
        start += band(k);
      }
    } else {
      double end = width;
      for (auto it = surveyed.rbegin(); it != surveyed.rend(); ++it) {
        next[static_cast<std::size_t>(*it)].across = end - band(*it) / 2.0;
        end -= band(*it);
      }
    }
    return next;
  };

  Realisation out;
  Pass pass;
  int cycle_from = 0;
  for (int iteration = 1; iteration <= 60; ++iteration) {
    pass = forward_pass(state);
    const std::vector<LegState> next = pack(pass);
    double change = 0.0;
    for (std::size_t k = 0; k < n_legs; ++k) {
      change = std::max({change, std::abs(next[k].across - state[k].across), std::abs(next[k].run - state[k].run)});
    }
    out.fixed_point_iterations = iteration;
    if (change < 1e-7) {
      out.converged = true;
      break;
    }
    // Rounding the uncertainties up to 10^-d can leave a cycle of one rounding unit (a leg moves by 0.01 m, a growth
    // crosses a rounding step, a band changes by 0.01 m, ...). Then the bands are packed one unit narrower than
    // credited, so that the bands of any state of the cycle still cover what the positions assumed, and the loop
    // stops with the pass of the current state: moves, path and final problem come from the same positions.
    const double unit = std::pow(10.0, -d);
    if (iteration >= 3 && change <= unit + 1e-9) {
      if (slack > 0.0 && iteration >= cycle_from + 2) {
        out.converged = true;
        break;
      }
      if (slack == 0.0) {
        slack = unit;
        cycle_from = iteration;
        state = pack(pass);
        continue;
      }
    }
    state = next;
  }

  // The final layout: legs in across order, waypoints at the rectangle's edges.
  out.area_width_m = base.area_width_m;
  out.layout = base;
  out.layout.waypoints.assign(1, generator::Waypoint{"start", {m.start.x_m, m.start.y_m}});
  out.layout.legs.clear();
  out.layout.transits.clear();
  out.layout.gps_transits.clear();
  out.layout.revisits.clear();
  out.layout.comms.clear();
  out.layout.revisit_areas = areas.revisit;
  out.layout.comm_centres = areas.comm;
  std::vector<std::string> name_a(n_legs), name_b(n_legs);
  for (std::size_t j = 0; j < order.size(); ++j) {
    const auto k = static_cast<std::size_t>(order[j]);
    name_a[k] = "wp" + std::to_string(2 * j);
    name_b[k] = "wp" + std::to_string(2 * j + 1);
    out.layout.waypoints.push_back({name_a[k], base.leg_point(0.0, state[k].across)});
    out.layout.waypoints.push_back({name_b[k], base.leg_point(l, state[k].across)});
    out.layout.legs.push_back({name_a[k], name_b[k], state[k].across, l, base.uncertainty_survey_m});
    RealisedLeg leg;
    leg.leg = order[j];
    leg.a = name_a[k];
    leg.b = name_b[k];
    leg.across_m = state[k].across;
    leg.visit = visit_of[k];
    leg.surveyed = leg.visit >= 0 && plan.visits[static_cast<std::size_t>(leg.visit)].surveyed;
    if (leg.visit >= 0) leg.uncertainty_m = pass.leg_u[static_cast<std::size_t>(leg.visit)];
    leg.band_m = leg.surveyed ? r - leg.uncertainty_m - leg_growth : 0.0;  // credited at the leg's end
    leg.run_m = state[k].run;
    out.credited_width_m += leg.band_m;
    out.legs.push_back(leg);
  }

  // Steps, moves and path in the final names.
  const double z = m.depth_m;
  std::string at = "start";
  for (std::size_t i = 0; i < plan.visits.size(); ++i) {
    const Visit& v = plan.visits[i];
    const auto k = static_cast<std::size_t>(v.leg);
    const std::string entry = v.forward ? name_a[k] : name_b[k];
    const std::string exit = v.forward ? name_b[k] : name_a[k];
    add_move(out, v, at, entry, pass.moves[i]);
    if (!v.surveyed) break;
    verify::PlanStep survey;
    survey.action = "survey";
    survey.arguments = {entry, exit};
    survey.line = static_cast<int>(out.steps.size()) + 1;
    out.steps.push_back(survey);
    const double run = state[k].run;
    out.path.segments.push_back(straight(leg_pose(base, v.forward ? -run : l + run, state[k].across, v.forward),
                                         leg_pose(base, v.forward ? l + run : -run, state[k].across, v.forward), z,
                                         m.vehicle.survey_speed_mps, Activity::Survey, survey.to_string()));
    at = exit;
  }
  out.end_pose = pass.end;
  out.end_uncertainty_m = pass.end_u;
  out.end_data_bytes = pass.end_data;

  out.options = model::domain_options(m.parameters.domain, m.parameters.comm_guard).with_navigation_model();
  if (options.validate) validate_realisation(out, m);
  return out;
}

Realisation realise_cells(const Mission& m, const SurveyLayout& base, const MissionAreas& areas,
                          const MissionPlan& plan) {
  const int d = m.parameters.decimals;
  const auto up = [d](double v) { return generator::round_up(v, d); };
  const double r = generator::round_down(2.0 * m.sonar_range_per_side_m, d);
  const double leg_data = up(m.data_per_leg_bytes);
  const double g = m.navigation.growth_straight_per_m;
  const double unit = std::pow(10.0, -d);
  const std::size_t n_legs = plan.leg_across.size();
  if (plan.layout_leg.size() != n_legs) throw model::InputError("mission plan: legs without their layout legs");
  const auto limit = [&](const std::string& waypoint) {
    const auto it = base.extension_limit_m.find(waypoint);
    return it == base.extension_limit_m.end() ? std::numeric_limits<double>::infinity() : it->second;
  };

  // Per plan leg: its base leg, cell, ends, and the visit that surveys it.
  struct CellLegState {
    const generator::Leg* leg = nullptr;
    std::size_t cell = kNoCell;  // headland passes are in no cell (not re-packed)
    Point2 a, b;                 // current ends: moved across, and clipped along to the part of the cell it covers
    double shift = 0.0;
    double run_in = 0.0, run_out = 0.0;   // at the entry and exit ends of its visit
    double limit_a = 0.0, limit_b = 0.0;  // how far it may run on beyond a and b (before a no-go zone)
    double growth_m = 0.0;                // its growth over its length
    int visit = -1;
  };
  std::vector<CellLegState> state(n_legs);
  for (std::size_t k = 0; k < n_legs; ++k) {
    const int bl = plan.layout_leg[k];
    if (bl < 0 || static_cast<std::size_t>(bl) >= base.legs.size())
      throw model::InputError("mission plan: a leg that is not a leg of the layout");
    state[k].leg = &base.legs[static_cast<std::size_t>(bl)];
    state[k].a = base.find_waypoint(state[k].leg->a)->position;
    state[k].b = base.find_waypoint(state[k].leg->b)->position;
    state[k].limit_a = limit(state[k].leg->a);
    state[k].limit_b = limit(state[k].leg->b);
    state[k].growth_m = state[k].leg->uncertainty_m;
    for (std::size_t c = 0; c < base.cells.size(); ++c) {
      const auto& cell = base.cells[c];
      if (static_cast<std::size_t>(bl) >= cell.first_leg && static_cast<std::size_t>(bl) < cell.first_leg + cell.legs)
        state[k].cell = c;
    }
  }
  for (std::size_t i = 0; i < plan.visits.size(); ++i) {
    const Visit& v = plan.visits[i];
    if (v.leg < 0 || static_cast<std::size_t>(v.leg) >= n_legs)
      throw model::InputError("mission plan: visit " + std::to_string(i) + " names a bad leg");
    if (v.surveyed || state[static_cast<std::size_t>(v.leg)].visit < 0)
      state[static_cast<std::size_t>(v.leg)].visit = static_cast<int>(i);
  }
  const auto pose_at = [](Point2 p, Point2 from, Point2 to, double beyond) {
    const double l = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
    const Point2 u{(to.x_m - from.x_m) / l, (to.y_m - from.y_m) / l};
    return Pose2{p.x_m + beyond * u.x_m, p.y_m + beyond * u.y_m, std::atan2(u.y_m, u.x_m)};
  };

  // Transits between the actual poses go around the grown no-go zones as the transit planner's do (the runs move
  // the poses: a direct path between them may cut into a zone the layout's avoided).
  const generator::NoGoCheck zones(m);
  const std::optional<generator::DetourPlanner> detours =
      zones.empty() ? std::nullopt
                    : std::optional<generator::DetourPlanner>(std::in_place, zones, m.vehicle.min_turn_radius_m);
  Pass pass;
  const auto forward_pass = [&] {
    Pass p;
    Pose2 pose = m.start;
    double u = up(m.navigation.initial_uncertainty_m);
    double data = 0.0, extra = 0.0;
    for (const Visit& v : plan.visits) {
      const CellLegState& ls = state[static_cast<std::size_t>(v.leg)];
      const Point2 entry = v.forward ? ls.a : ls.b, exit = v.forward ? ls.b : ls.a;
      const Pose2 to = pose_at(entry, entry, exit, -ls.run_in);
      Flown f = fly(v, pose, to, m, areas, data, "", &zones, detours ? &*detours : nullptr);
      if (f.assigns) {
        u = up(f.move.uncertainty_m);
      } else {
        f.move.uncertainty_m += extra;
        u += up(f.move.uncertainty_m);
      }
      if (v.move == MoveKind::Gps || v.move == MoveKind::Comm) data = 0.0;
      p.moves.push_back(std::move(f));
      p.leg_u.push_back(u);
      if (v.surveyed) {
        u += up(ls.growth_m);
        data += leg_data;
        extra = g * (ls.run_in + ls.run_out);
        pose = pose_at(exit, entry, exit, ls.run_out);
      } else {
        extra = 0.0;
        pose = to;
      }
    }
    p.end = pose;
    p.end_u = u + up(extra);
    p.end_data = data;
    return p;
  };
  const auto band = [&](std::size_t k, const Pass& p) {
    const int vi = state[k].visit;
    if (vi < 0 || !plan.visits[static_cast<std::size_t>(vi)].surveyed) return 0.0;
    return r - p.leg_u[static_cast<std::size_t>(vi)] - up(state[k].growth_m);
  };

  // Whether a leg from a to b, run on by run_a before a and run_b beyond b, comes into a grown no-go zone (sampled
  // every metre, as the certificate's check; a sample within half that of a zone counts, NoGoCheck::enters).
  const auto enters = [&zones](Point2 a, Point2 b, double run_a, double run_b) {
    if (zones.empty()) return false;
    const double l = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    if (l <= 0.0) return zones.inside(a);
    const Point2 u{(b.x_m - a.x_m) / l, (b.y_m - a.y_m) / l};
    const double total = l + run_a + run_b;
    const int n = static_cast<int>(std::ceil(total));
    for (int i = 0; i <= n; ++i) {
      const double s = -run_a + total * static_cast<double>(i) / static_cast<double>(std::max(n, 1));
      if (zones.near({a.x_m + s * u.x_m, a.y_m + s * u.y_m}, total / std::max(n, 1) / 2.0 + 1e-6)) return true;
    }
    return false;
  };
  // A leg as the layout has it.
  const auto unpacked = [&](const CellLegState& ls) {
    CellLegState x = ls;
    x.shift = 0.0;
    x.a = base.find_waypoint(ls.leg->a)->position;
    x.b = base.find_waypoint(ls.leg->b)->position;
    x.limit_a = limit(ls.leg->a);
    x.limit_b = limit(ls.leg->b);
    x.growth_m = ls.leg->uncertainty_m;
    return x;
  };

  Realisation out;
  // Leg ends whose run-in or run-out a transit, flown between the run-on poses, could not keep out of a grown no-go
  // zone (not even around it): they get none (the layout's poses, between which the transit planner found the move
  // clear). Only ever added to, so the loop still settles.
  std::set<std::string> no_run;
  std::set<std::size_t> as_laid_out;  // cells not re-packed
  // Nor cells with a line of legs split at a no-go zone (its pieces share the line: packing is by line).
  for (std::size_t c = 0; c < base.cells.size(); ++c) {
    const generator::LayoutCell& cell = base.cells[c];
    for (std::size_t i = cell.first_leg; i < cell.first_leg + cell.legs; ++i) {
      for (std::size_t j = i + 1; j < cell.first_leg + cell.legs; ++j) {
        if (std::abs(base.legs[i].across_m - base.legs[j].across_m) < 1e-6) as_laid_out.insert(c);
      }
    }
  }
  for (int iteration = 1; iteration <= 60; ++iteration) {
    pass = forward_pass();
    double change = 0.0;
    for (std::size_t i = 0; i < plan.visits.size(); ++i) {
      if (!pass.moves[i].enters) continue;
      const Visit& v = plan.visits[i];
      const generator::Leg& into = *state[static_cast<std::size_t>(v.leg)].leg;
      std::vector<std::string> ends{v.forward ? into.a : into.b};
      if (i > 0 && plan.visits[i - 1].surveyed) {
        const Visit& w = plan.visits[i - 1];
        const generator::Leg& from = *state[static_cast<std::size_t>(w.leg)].leg;
        ends.push_back(w.forward ? from.b : from.a);
      }
      bool added = false;
      for (const std::string& e : ends) added = no_run.insert(e).second || added;
      if (added) {
        change = std::max(change, 1.0);
        continue;
      }
      // Without runs still in: the legs' cells keep the layout's equidistant legs (the transit planner's poses,
      // across as well as along).
      for (std::size_t k :
           {static_cast<std::size_t>(v.leg), static_cast<std::size_t>(i > 0 ? plan.visits[i - 1].leg : v.leg)}) {
        if (state[k].cell != kNoCell && as_laid_out.insert(state[k].cell).second) change = std::max(change, 1.0);
      }
    }
    // Runs: u at the leg's start, capped where a no-go zone is near.
    for (std::size_t k = 0; k < n_legs; ++k) {
      CellLegState& ls = state[k];
      if (ls.visit < 0) continue;
      const Visit& v = plan.visits[static_cast<std::size_t>(ls.visit)];
      const double u0 = pass.leg_u[static_cast<std::size_t>(ls.visit)];
      const double cap_a = no_run.count(ls.leg->a) ? 0.0 : ls.limit_a,
                   cap_b = no_run.count(ls.leg->b) ? 0.0 : ls.limit_b;
      const double in = std::min(u0, v.forward ? cap_a : cap_b);
      const double run_out = std::min(u0, v.forward ? cap_b : cap_a);
      change = std::max({change, std::abs(in - ls.run_in), std::abs(run_out - ls.run_out)});
      ls.run_in = in;
      ls.run_out = run_out;
    }
    // Packing per cell, bands one rounding unit narrower than credited (a cycle of one unit then still covers).
    for (std::size_t c = 0; c < base.cells.size(); ++c) {
      const generator::LayoutCell& cell = base.cells[c];
      const Point2 across{-std::sin(cell.heading_rad), std::cos(cell.heading_rad)};
      double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
      for (const Point2& q : cell.outline) {
        t_lo = std::min(t_lo, q.x_m * across.x_m + q.y_m * across.y_m);
        t_hi = std::max(t_hi, q.x_m * across.x_m + q.y_m * across.y_m);
      }
      std::vector<std::size_t> surveyed;
      for (std::size_t k = 0; k < n_legs; ++k) {
        if (state[k].cell == c && band(k, pass) > 0.0) surveyed.push_back(k);
      }
      if (surveyed.empty()) continue;
      std::sort(surveyed.begin(), surveyed.end(),
                [&](std::size_t x, std::size_t y) { return state[x].leg->across_m < state[y].leg->across_m; });
      double sum = 0.0;
      for (std::size_t k : surveyed) sum += band(k, pass) - unit;
      const double extra = sum - (t_hi - t_lo);
      if (extra < 0.0) continue;  // the bands cannot cover the cell: the legs stay (the coverage check says so)
      const double margin = extra / static_cast<double>(surveyed.size() + 1);
      // Each band covers its leg's share of the cell across: neighbouring bands overlap, and the share ends at the
      // layout's own boundary between the two legs (midway between their equidistant positions) where it lies in
      // the overlap, else at the overlap's nearer end.
      std::vector<double> centre(surveyed.size()), share_lo(surveyed.size()), share_hi(surveyed.size());
      double edge = t_lo - margin;  // where the next band starts
      for (std::size_t i = 0; i < surveyed.size(); ++i) {
        const double b = band(surveyed[i], pass) - unit;
        centre[i] = edge + b / 2.0;
        share_lo[i] = i == 0 ? t_lo : share_hi[i - 1];
        const double next_edge = edge + b - margin;
        if (i + 1 < surveyed.size()) {
          const double layout_boundary =
              (state[surveyed[i]].leg->across_m + state[surveyed[i + 1]].leg->across_m) / 2.0;
          share_hi[i] = std::clamp(layout_boundary, next_edge, edge + b);
        } else {
          share_hi[i] = t_hi;
        }
        edge = next_edge;
      }
      const Point2 along{std::cos(cell.heading_rad), std::sin(cell.heading_rad)};
      const auto dot = [](Point2 p, Point2 q) { return p.x_m * q.x_m + p.y_m * q.y_m; };
      std::vector<CellLegState> packed;
      bool clear = as_laid_out.count(c) == 0;
      for (std::size_t i = 0; i < surveyed.size(); ++i) {
        CellLegState ls = state[surveyed[i]];
        const double shift = centre[i] - ls.leg->across_m;
        const Point2 a0 = base.find_waypoint(ls.leg->a)->position;
        const Point2 b0 = base.find_waypoint(ls.leg->b)->position;
        // Along: the leg spans the cell over its share (a share only touching a part of the cell at its edge does
        // not image it), never further than its ends may run on before a no-go zone, and keeps a metre at least.
        const double sa0 = dot(a0, along), sb0 = dot(b0, along);
        double sa = sa0, sb = sb0;
        double limit_a = limit(ls.leg->a), limit_b = limit(ls.leg->b);
        const auto span = generator::strip_extent(cell.outline, along, across, share_lo[i] + 1e-6, share_hi[i] - 1e-6);
        if (span && share_hi[i] - share_lo[i] > 2e-6) {
          const bool a_low = sa0 <= sb0;
          const double want_a = a_low ? span->first : span->second, want_b = a_low ? span->second : span->first;
          // How much further each end goes out (negative: drawn in).
          const double out_a = a_low ? sa0 - want_a : want_a - sa0, out_b = a_low ? want_b - sb0 : sb0 - want_b;
          const double go_a = std::min(out_a, limit_a), go_b = std::min(out_b, limit_b);
          if (std::abs(sb0 - sa0) + go_a + go_b > 1.0) {
            sa = a_low ? sa0 - go_a : sa0 + go_a;
            sb = a_low ? sb0 + go_b : sb0 - go_b;
            limit_a -= go_a;
            limit_b -= go_b;
          }
        }
        const double t = dot(a0, across) + shift;
        const Point2 a{sa * along.x_m + t * across.x_m, sa * along.y_m + t * across.y_m};
        const Point2 b{sb * along.x_m + t * across.x_m, sb * along.y_m + t * across.y_m};
        ls.shift = shift;
        ls.a = a;
        ls.b = b;
        ls.limit_a = limit_a;
        ls.limit_b = limit_b;
        ls.growth_m = g * std::abs(sb - sa);
        // Moved across, a leg beside a no-go zone may cut into it, with its runs (up to u at either end).
        const double u0 = ls.visit >= 0 ? pass.leg_u[static_cast<std::size_t>(ls.visit)] : 0.0;
        clear = clear && !enters(a, b, std::min(u0, limit_a), std::min(u0, limit_b));
        packed.push_back(ls);
      }
      // Packed legs that would enter a zone: the cell keeps the layout's equidistant legs (the coverage check then
      // says whether their bands cover it).
      for (std::size_t i = 0; i < surveyed.size(); ++i) {
        CellLegState& ls = state[surveyed[i]];
        const CellLegState next = clear ? packed[i] : unpacked(ls);
        change =
            std::max({change, std::abs(next.shift - ls.shift), std::hypot(next.a.x_m - ls.a.x_m, next.a.y_m - ls.a.y_m),
                      std::hypot(next.b.x_m - ls.b.x_m, next.b.y_m - ls.b.y_m)});
        ls = next;
      }
    }
    out.fixed_point_iterations = iteration;
    if (change < 1e-7) {
      out.converged = true;
      break;
    }
  }
  pass = forward_pass();

  out.area_width_m = base.area_width_m;
  out.layout = base;
  out.layout.transits.clear();
  out.layout.gps_transits.clear();
  out.layout.revisits.clear();
  out.layout.comms.clear();
  out.layout.revisit_areas = areas.revisit;
  out.layout.comm_centres = areas.comm;
  for (std::size_t k = 0; k < n_legs; ++k) {
    for (generator::Waypoint& w : out.layout.waypoints) {
      if (w.name == state[k].leg->a) w.position = state[k].a;
      if (w.name == state[k].leg->b) w.position = state[k].b;
    }
    for (generator::Leg& l : out.layout.legs) {
      if (l.a != state[k].leg->a) continue;
      l.across_m = state[k].leg->across_m + state[k].shift;
      l.length_m = std::hypot(state[k].b.x_m - state[k].a.x_m, state[k].b.y_m - state[k].a.y_m);
      l.uncertainty_m = state[k].growth_m;
    }
    out.layout.extension_limit_m[state[k].leg->a] = state[k].limit_a;
    out.layout.extension_limit_m[state[k].leg->b] = state[k].limit_b;
    out.layout.leg_length_m = k == 0 ? 0.0 : out.layout.leg_length_m;
    out.layout.leg_length_m =
        std::max(out.layout.leg_length_m, std::hypot(state[k].b.x_m - state[k].a.x_m, state[k].b.y_m - state[k].a.y_m));
    out.layout.uncertainty_survey_m = g * out.layout.leg_length_m;
    RealisedLeg leg;
    leg.leg = static_cast<int>(k);
    leg.a = state[k].leg->a;
    leg.b = state[k].leg->b;
    leg.across_m = state[k].leg->across_m + state[k].shift;
    leg.visit = state[k].visit;
    leg.surveyed = leg.visit >= 0 && plan.visits[static_cast<std::size_t>(leg.visit)].surveyed;
    if (leg.visit >= 0) leg.uncertainty_m = pass.leg_u[static_cast<std::size_t>(leg.visit)];
    leg.band_m = band(k, pass);
    leg.run_m = std::max(state[k].run_in, state[k].run_out);
    out.credited_width_m += leg.band_m;
    out.legs.push_back(leg);
  }

  const double z = m.depth_m;
  std::string at = "start";
  for (std::size_t i = 0; i < plan.visits.size(); ++i) {
    const Visit& v = plan.visits[i];
    const CellLegState& ls = state[static_cast<std::size_t>(v.leg)];
    const std::string entry = v.forward ? ls.leg->a : ls.leg->b;
    const std::string exit = v.forward ? ls.leg->b : ls.leg->a;
    add_move(out, v, at, entry, pass.moves[i]);
    if (!v.surveyed) break;
    verify::PlanStep survey;
    survey.action = "survey";
    survey.arguments = {entry, exit};
    survey.line = static_cast<int>(out.steps.size()) + 1;
    out.steps.push_back(survey);
    const Point2 pe = v.forward ? ls.a : ls.b, px = v.forward ? ls.b : ls.a;
    out.path.segments.push_back(straight(pose_at(pe, pe, px, -ls.run_in), pose_at(px, pe, px, ls.run_out), z,
                                         m.vehicle.survey_speed_mps, Activity::Survey, survey.to_string()));
    at = exit;
  }
  out.end_pose = pass.end;
  out.end_uncertainty_m = pass.end_u;
  out.end_data_bytes = pass.end_data;

  out.options = model::domain_options(m.parameters.domain, m.parameters.comm_guard).with_navigation_model();
  validate_realisation(out, m);
  return out;
}

std::optional<double> operation_time_s(const Realisation& r) {
  if (!r.validation || !r.validation->valid) return std::nullopt;
  return r.validation->metric_value();
}

}  // namespace auvplan::system
