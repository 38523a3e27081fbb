#include "planner/goal_rate_heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "planner/relaxation_heuristic.hpp"

namespace auvplan::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The most one step of `a` adds to c * slot (+inf: no bound); a conditional effect may not fire (>= 0 then).
double most_growth(const CompiledAction& a, int slot, double c, const std::vector<Interval>& bounds) {
  double total = 0.0;
  auto take = [&](const CompiledNumericEffect& e, bool conditional) {
    if (e.slot != slot) return;
    if (e.op != model::NumericOp::Increase && e.op != model::NumericOp::Decrease) {
      total = kInf;
      return;
    }
    const Interval change = effect_change(e, bounds);
    const double hi = c > 0 ? c * change.hi : c * change.lo;
    total += conditional ? std::max(0.0, hi) : hi;
  };
  for (const auto& e : a.effects.numeric) take(e, false);
  for (const auto& ce : a.conditional)
    for (const auto& e : ce.effects.numeric) take(e, true);
  return std::isnan(total) ? kInf : total;
}

double least_cost(const CompiledAction& a) {
  if (!a.conditional.empty()) return 0.0;  // conditional costs: not bounded here
  return std::isfinite(a.cost_lower_bound) ? std::max(0.0, a.cost_lower_bound) : 0.0;
}

}  // namespace

GoalRateHeuristic::GoalRateHeuristic(const CompiledTask& task) {
  if (!task.monotone_cost()) return;
  const std::vector<Interval>& bounds = task.bounds();
  for (const auto& condition : task.ground().goal.numeric) {
    const auto form = difference_form(condition);
    if (!form || form->terms.size() != 1) continue;
    const auto [variable, coefficient] = form->terms.front();
    const int slot = task.slot_of(variable);
    if (slot < 0) continue;
    for (const double sign : implied_signs(condition.comparison)) {
      Term t;
      t.slot = slot;
      t.c = sign * coefficient;
      t.d = sign * form->constant;
      double rate = kInf;
      bool bounded = true;
      std::vector<int> growing;
      for (int a = 0; a < static_cast<int>(task.actions().size()) && bounded; ++a) {
        const CompiledAction& act = task.actions()[static_cast<std::size_t>(a)];
        if (!act.reachable) continue;
        const double g = most_growth(act, slot, t.c, bounds);
        if (!(g > 0.0)) continue;
        if (!std::isfinite(g)) bounded = false;
        growing.push_back(a);
        rate = std::min(rate, least_cost(act) / g);
      }
      if (!bounded || !std::isfinite(rate) || rate <= 0.0) continue;
      t.rate = rate;
      // The turns: a proposition every growing action requires and deletes, and none adds.
      std::optional<std::set<int>> shared;
      for (const int a : growing) {
        const CompiledAction& act = task.actions()[static_cast<std::size_t>(a)];
        std::set<int> q;
        for (const int p : act.precondition.positive)
          if (std::find(act.effects.del.begin(), act.effects.del.end(), p) != act.effects.del.end()) q.insert(p);
        for (const int p : act.effects.add) q.erase(p);
        for (const auto& ce : act.conditional)
          for (const int p : ce.effects.add) q.erase(p);
        if (shared) {
          std::erase_if(*shared, [&](int p) { return !q.contains(p); });
        } else {
          shared = std::move(q);
        }
      }
      for (const int q : shared.value_or(std::set<int>{})) {
        double turn = kInf;
        for (const auto& act : task.actions()) {
          if (!act.reachable) continue;
          bool adds = std::find(act.effects.add.begin(), act.effects.add.end(), q) != act.effects.add.end();
          for (const auto& ce : act.conditional)
            adds = adds || std::find(ce.effects.add.begin(), ce.effects.add.end(), q) != ce.effects.add.end();
          if (adds) turn = std::min(turn, least_cost(act));
        }
        if (!std::isfinite(turn) || turn <= 0.0) continue;
        double turn_rate = kInf;
        for (const int a : growing) {
          const CompiledAction& act = task.actions()[static_cast<std::size_t>(a)];
          turn_rate = std::min(turn_rate, (least_cost(act) + turn) / most_growth(act, slot, t.c, bounds));
        }
        if (turn_rate > t.turn_rate) {
          t.turn_proposition = q;
          t.turn_rate = turn_rate;
          t.turn_cost = turn;
        }
      }
      terms_.push_back(t);
    }
  }
}

double GoalRateHeuristic::evaluate(StateView s) {
  double best = 0.0;
  for (const Term& t : terms_) {
    const double missing = -t.d - t.c * s.values[t.slot];
    if (!(missing > 0.0)) continue;
    best = std::max(best, missing * t.rate);
    if (t.turn_proposition >= 0)
      best = std::max(best, missing * t.turn_rate - (test_bit(s.bits, t.turn_proposition) ? t.turn_cost : 0.0));
  }
  return best;
}

}  // namespace auvplan::planner
