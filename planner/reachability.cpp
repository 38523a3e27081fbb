#include "planner/reachability.hpp"

#include "planner/compiled_task.hpp"

namespace auvplan::planner {

namespace {

bool possibly(model::Comparison c, const Interval& l, const Interval& r) {
  if (l.is_empty() || r.is_empty()) return false;
  switch (c) {
    case model::Comparison::Less: return l.lo < r.hi;
    case model::Comparison::LessEqual: return l.lo <= r.hi;
    case model::Comparison::Equal: return l.lo <= r.hi && r.lo <= l.hi;
    case model::Comparison::GreaterEqual: return l.hi >= r.lo;
    case model::Comparison::Greater: return l.hi > r.lo;
  }
  return false;
}

// The bounds of the target after applying the effect any number of times, widened to infinity when repetition
// can move a bound; assignments only join (and are widened after many rounds by the caller).
Interval updated(const CompiledNumericEffect& e, const Interval& current, const Interval& value) {
  if (value.is_empty()) return current;
  auto widen = [&](Interval next) {
    if (current.is_empty()) return current;  // reading an undefined target
    Interval r = current.hull(next);
    if (r.lo < current.lo) r.lo = -Interval::kInf;
    if (r.hi > current.hi) r.hi = Interval::kInf;
    return r;
  };
  switch (e.op) {
    case model::NumericOp::Assign: return current.hull(value);
    case model::NumericOp::Increase: return widen(current + value);
    case model::NumericOp::Decrease: return widen(current - value);
    case model::NumericOp::ScaleUp: return widen(current * value);
    case model::NumericOp::ScaleDown: return widen(current / value);
  }
  return current;
}

}  // namespace

bool possibly_holds(const CompiledConjunction& c, const std::vector<bool>& facts, const std::vector<Interval>& bounds) {
  for (int p : c.positive)
    if (!facts[p]) return false;
  for (const auto& n : c.numeric)
    if (!possibly(n.comparison, n.lhs.evaluate(bounds.data()), n.rhs.evaluate(bounds.data()))) return false;
  return true;
}

RelaxedReachability relaxed_reachability(const CompiledTask& task, const Interrupt& interrupt) {
  InterruptPoll poll(interrupt, "relaxed reachability");
  RelaxedReachability r;
  r.facts.assign(task.proposition_count(), false);
  for (int p = 0; p < task.proposition_count(); ++p) r.facts[p] = test_bit(task.initial_bits().data(), p);
  r.bounds.resize(task.slots());
  for (int s = 0; s < task.slots(); ++s) {
    const double v = task.initial_values()[s];
    r.bounds[s] = std::isnan(v) ? Interval::empty() : Interval::point(v);
  }
  r.actions.assign(task.actions().size(), false);
  constexpr int kRoundsBeforeWidening = 16;
  bool changed = true;
  for (int round = 0; changed; ++round) {
    changed = false;
    std::vector<Interval> next = r.bounds;
    auto apply = [&](const CompiledEffects& e) {
      for (int p : e.add)
        if (!r.facts[p]) r.facts[p] = changed = true;
      for (const auto& n : e.numeric) {
        const Interval before = next[n.slot];
        Interval after = updated(n, before, n.value.evaluate(r.bounds.data()));
        if (round >= kRoundsBeforeWidening) {
          if (after.lo < before.lo) after.lo = -Interval::kInf;
          if (after.hi > before.hi) after.hi = Interval::kInf;
        }
        if (!(after == before)) {
          next[n.slot] = after;
          changed = true;
        }
      }
    };
    for (std::size_t a = 0; a < task.actions().size(); ++a) {
      poll.tick();
      const auto& act = task.actions()[a];
      if (!possibly_holds(act.precondition, r.facts, r.bounds)) continue;
      if (!r.actions[a]) r.actions[a] = changed = true;
      apply(act.effects);
      for (const auto& ce : act.conditional)
        if (possibly_holds(ce.condition, r.facts, r.bounds)) apply(ce.effects);
    }
    r.bounds = std::move(next);
  }
  r.goal = possibly_holds(task.goal(), r.facts, r.bounds);
  return r;
}

}  // namespace auvplan::planner
