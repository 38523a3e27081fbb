#include "planner/system/sub_problem.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "generator/cell_survey_planner.hpp"
#include "generator/comm_planner.hpp"
#include "generator/gps_planner.hpp"
#include "generator/problem_generator.hpp"
#include "generator/revisit_planner.hpp"
#include "generator/rounding.hpp"
#include "generator/transit_planner.hpp"
#include "generator/uncertainty.hpp"
#include "model/survey_domain_variant.hpp"
#include "model/survey_problem.hpp"

namespace auvplan::system {

using generator::Move;
using generator::SurveyLayout;

namespace {

void lay(SurveyLayout& L, double from, double width, int n) {
  L.spacing_m = width / n;
  L.waypoints.resize(1);
  L.legs.clear();
  for (int i = 0; i < n; ++i) {
    const double across = from + (i + 0.5) * L.spacing_m;
    const std::string a = "wp" + std::to_string(2 * i), b = "wp" + std::to_string(2 * i + 1);
    L.waypoints.push_back({a, L.leg_point(0.0, across)});
    L.waypoints.push_back({b, L.leg_point(L.leg_length_m, across)});
    L.legs.push_back({a, b, across, L.leg_length_m, L.uncertainty_survey_m});
  }
}

const Move* find_move(const std::vector<Move>& moves, const std::string& from, const std::string& to) {
  for (const Move& m : moves) {
    if (m.from == from && m.to == to) return &m;
  }
  return nullptr;
}

// The no-fix (or fix-when-needed) lawnmower over the strip after the forced move, in the problem's rounded numbers.
bool lawnmower_covers(const SurveyLayout& L, const generator::Mission& m, const std::vector<Move>& forced,
                      bool sweep_up, double width) {
  const int d = m.parameters.decimals;
  const auto up = [d](double v) { return generator::round_up(v, d); };
  const double r = generator::round_down(2.0 * m.sonar_range_per_side_m, d);
  double u = 0.0;
  for (const Move& f : forced) u = std::max(u, up(f.uncertainty_m));
  double gps_reset = 0.0;
  for (const Move& g : L.gps_transits) gps_reset = std::max(gps_reset, up(g.uncertainty_m));
  // Each leg is credited with the uncertainty it ends with (survey_domain.hpp, credit_leg_end), within the cap.
  const double g = up(L.uncertainty_survey_m);
  const double cap = generator::uncertainty_cap(m.navigation, d);
  const std::size_t n = L.legs.size();
  double covered = 0.0;
  bool enter_a = true;
  for (std::size_t s = 0; s < n; ++s) {
    const generator::Leg& leg = L.legs[sweep_up ? s : n - 1 - s];
    if (s > 0) {
      const generator::Leg& prev = L.legs[sweep_up ? s - 1 : n - s];
      const std::string exit = enter_a ? prev.b : prev.a;  // the previous leg's exit
      const std::string entry = enter_a ? leg.b : leg.a;   // U-turn: enter the next leg at the same side
      const Move* t = find_move(L.transits, exit, entry);
      u += t != nullptr ? up(t->uncertainty_m) : up(2.0 * L.spacing_m * m.navigation.growth_turning_per_m);
      enter_a = !enter_a;
    }
    if (!(r > u + g) || u + g > cap || (m.gps.allowed && r - u - g < 0.5 * r)) {
      if (!m.gps.allowed) return false;
      u = gps_reset;
    }
    if (!(r > u + g) || u + g > cap) return false;
    covered += r - u - g;
    u += g;
    if (covered >= up(width)) return true;
  }
  return false;
}

}  // namespace

std::string problem_name(const std::string& mission_name, const std::string& suffix) {
  std::string s;
  for (char c : mission_name + suffix) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    s += (std::isalnum(static_cast<unsigned char>(l)) || l == '_' || l == '-') ? l : '_';
  }
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s.front()))) s = "p_" + s;
  return s;
}

namespace {

// The moves and the problem of a re-laid layout.
generator::GeneratedProblem with_moves_and_problem(generator::GeneratedProblem g, const generator::Mission& m) {
  generator::plan_transits(g.layout, m);
  generator::plan_gps(g.layout, m);
  generator::plan_revisits(g.layout, m);
  generator::plan_comms(g.layout, m);
  g.data = generator::problem_data(g.layout, m);
  g.data.name = problem_name(m.name, "");
  g.problem = model::survey_problem(g.data, g.options);
  return g;
}

}  // namespace

generator::GeneratedProblem with_spare_leg(const generator::GeneratedProblem& generated, const generator::Mission& m) {
  generator::GeneratedProblem g = generated;
  lay(g.layout, 0.0, g.layout.area_width_m, static_cast<int>(generated.layout.legs.size()) + 1);
  return with_moves_and_problem(std::move(g), m);
}

generator::GeneratedProblem with_extra_cell_legs(const generator::GeneratedProblem& generated,
                                                 const generator::Mission& m, const std::vector<int>& extra_legs) {
  generator::GeneratedProblem g = generated;
  g.layout = generator::plan_cell_survey(m, &g.leg_count, extra_legs, generated.layout.cells_apart);
  return with_moves_and_problem(std::move(g), m);
}

std::optional<SubProblem> make_sub_problem(const generator::Mission& m, const SurveyLayout& base,
                                           const Realisation& prefix, bool prefix_on_first_side, MoveKind forced,
                                           const std::string& via, double width_margin_m, int extra_legs) {
  const double W = base.area_width_m;
  const double left = W - prefix.credited_width_m;
  if (left <= 1e-6) return std::nullopt;
  SubProblem sp;
  sp.mission = m;
  sp.mission.start = prefix.end_pose;
  sp.mission.navigation.initial_uncertainty_m = prefix.end_uncertainty_m;
  sp.strip_from_m = prefix_on_first_side ? prefix.credited_width_m : 0.0;
  sp.strip_to_m = sp.strip_from_m + left;
  const double r = 2.0 * m.sonar_range_per_side_m;

  SurveyLayout L = base;
  L.area_width_m = left + width_margin_m;
  L.waypoints.assign(1, generator::Waypoint{"start", {sp.mission.start.x_m, sp.mission.start.y_m}});
  const int n0 = std::max(1, static_cast<int>(std::ceil(left / r)));
  bool found = false;
  for (int n = n0; n <= n0 + 60 && !found; ++n) {
    lay(L, sp.strip_from_m, left, n);
    generator::plan_transits(L, sp.mission);
    generator::plan_gps(L, sp.mission);
    generator::plan_revisits(L, sp.mission);
    generator::plan_comms(L, sp.mission);
    // From "start" only the forced move.
    const auto keep_forced = [&](std::vector<Move>& moves, bool is_forced_kind) {
      std::erase_if(moves, [&](const Move& x) {
        return x.from == "start" && !(is_forced_kind && (via.empty() || x.via == via));
      });
    };
    keep_forced(L.transits, false);
    keep_forced(L.gps_transits, forced == MoveKind::Gps);
    keep_forced(L.revisits, forced == MoveKind::Revisit);
    keep_forced(L.comms, false);
    std::vector<Move> from_start;
    for (const auto* list : {&L.gps_transits, &L.revisits}) {
      for (const Move& x : *list) {
        if (x.from == "start") from_start.push_back(x);
      }
    }
    if (from_start.empty()) return std::nullopt;
    found = lawnmower_covers(L, sp.mission, from_start, prefix_on_first_side, left + width_margin_m);
    if (found && extra_legs > 0) {
      lay(L, sp.strip_from_m, left, n + extra_legs);
      generator::plan_transits(L, sp.mission);
      generator::plan_gps(L, sp.mission);
      generator::plan_revisits(L, sp.mission);
      generator::plan_comms(L, sp.mission);
      keep_forced(L.transits, false);
      keep_forced(L.gps_transits, forced == MoveKind::Gps);
      keep_forced(L.revisits, forced == MoveKind::Revisit);
      keep_forced(L.comms, false);
    }
  }
  if (!found) return std::nullopt;
  sp.layout = L;
  sp.data = generator::problem_data(L, sp.mission);
  sp.data.name = problem_name(m.name, "_sub");
  const int d = m.parameters.decimals;
  if (!m.data_threshold_bytes) {
    sp.data.data_threshold = generator::to_number(
        generator::round_up(prefix.end_data_bytes + m.data_per_leg_bytes * static_cast<double>(L.legs.size() + 1) + 1.0,
                            d),
        d);
  }
  sp.options = model::domain_options(m.parameters.domain, m.parameters.comm_guard).with_navigation_model();
  sp.problem = model::survey_problem(sp.data, sp.options);
  for (model::FluentValue& v : sp.problem.initial_values) {
    if (v.fluent.function == "total_data")
      v.value = generator::to_number(generator::round_up(prefix.end_data_bytes, d), d);
  }
  return sp;
}

}  // namespace auvplan::system
