#include "planner/numeric_dominance.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>

namespace auvplan::planner {

namespace {

// How an expression's value moves when one slot grows (the others fixed): not at all, up, down, or unknown.
enum Sign : std::int8_t { kNone = 0, kUp = 1, kDown = -1, kUnknown = 2 };

Sign plus(Sign a, Sign b) {
  if (a == kNone) return b;
  if (b == kNone || a == b) return a;
  return kUnknown;
}
Sign flip(Sign a) {
  return a == kUp ? kDown : a == kDown ? kUp : a;
}
// The sign of a * f for a factor f in `range` that does not depend on the slot.
Sign times(Sign a, const Interval& range) {
  if (a == kNone) return kNone;
  if (range.is_empty()) return kUnknown;
  if (range.lo == 0.0 && range.hi == 0.0) return kNone;
  if (range.lo >= 0.0) return a;
  if (range.hi <= 0.0) return flip(a);
  return kUnknown;
}
bool strictly_signed(const Interval& r) {
  return !r.is_empty() && (r.lo > 0.0 || r.hi < 0.0);
}

// An expression's range over the reachable states and its sign in every slot it reads.
struct Term {
  Interval range;
  std::map<int, Sign> signs;
};

Term combine(const Term& a, const Term& b, Interval range, Sign (*rule)(Sign, Sign, const Term&, const Term&)) {
  Term out{range, {}};
  for (const auto& [slot, s] : a.signs) out.signs[slot] = rule(s, b.signs.count(slot) ? b.signs.at(slot) : kNone, a, b);
  for (const auto& [slot, s] : b.signs)
    if (!a.signs.count(slot)) out.signs[slot] = rule(kNone, s, a, b);
  return out;
}

Sign add_rule(Sign a, Sign b, const Term&, const Term&) {
  return plus(a, b);
}
Sign subtract_rule(Sign a, Sign b, const Term&, const Term&) {
  return plus(a, flip(b));
}
// d(ab) = a'b + ab'.
Sign multiply_rule(Sign a, Sign b, const Term& x, const Term& y) {
  return plus(times(a, y.range), times(b, x.range));
}
// d(a/b) = (a'b - ab') / b^2, for a divisor of one sign (otherwise the quotient may pass a pole or be undefined).
Sign divide_rule(Sign a, Sign b, const Term& x, const Term& y) {
  if (!strictly_signed(y.range)) return a == kNone && b == kNone ? kNone : kUnknown;
  return plus(times(a, y.range), times(flip(b), x.range));
}

Term analyse(const CompiledExpression& e, const std::vector<Interval>& bounds) {
  std::vector<Term> stack;
  for (const CompiledExpression::Instruction& in : e.program()) {
    using Op = CompiledExpression::Op;
    switch (in.op) {
      case Op::Constant:
        stack.push_back({Interval::point(in.value), {}});
        break;
      case Op::Load:
        stack.push_back({bounds[static_cast<std::size_t>(in.slot)], {{in.slot, kUp}}});
        break;
      case Op::Negate: {
        Term& t = stack.back();
        t.range = -t.range;
        for (auto& [slot, s] : t.signs) s = flip(s);
        break;
      }
      default: {
        const Term b = std::move(stack.back());
        stack.pop_back();
        const Term a = std::move(stack.back());
        stack.pop_back();
        if (in.op == Op::Add) stack.push_back(combine(a, b, a.range + b.range, add_rule));
        if (in.op == Op::Subtract) stack.push_back(combine(a, b, a.range - b.range, subtract_rule));
        if (in.op == Op::Multiply) stack.push_back(combine(a, b, a.range * b.range, multiply_rule));
        if (in.op == Op::Divide) stack.push_back(combine(a, b, a.range / b.range, divide_rule));
      }
    }
  }
  return stack.empty() ? Term{Interval::point(0.0), {}} : std::move(stack.back());
}

using Direction = NumericDominance::Direction;

// A condition's "slack" (lhs - rhs for >=, >; rhs - lhs for <=, <): it holds for larger slack. Equality has none.
struct Slack {
  bool equality = false;
  Term term;
};
Slack slack_of(const CompiledCondition& c, const std::vector<Interval>& bounds) {
  const Term l = analyse(c.lhs, bounds), r = analyse(c.rhs, bounds);
  switch (c.comparison) {
    case model::Comparison::Greater:
    case model::Comparison::GreaterEqual:
      return {false, combine(l, r, l.range - r.range, subtract_rule)};
    case model::Comparison::Less:
    case model::Comparison::LessEqual:
      return {false, combine(r, l, r.range - l.range, subtract_rule)};
    case model::Comparison::Equal:
      break;
  }
  return {true, combine(l, r, l.range - r.range, subtract_rule)};
}

// The sign in which a better value of a slot of direction d moves something that must not get worse.
Sign better(Direction d) {
  return d == Direction::Less ? kDown : kUp;
}

}  // namespace

NumericDominance::NumericDominance(const CompiledTask& task) : words_(task.words()) {
  const auto slots = static_cast<std::size_t>(task.slots());
  const std::vector<Interval>& bounds = task.bounds();
  directions_.assign(slots, Direction::Equal);
  if (slots == 0 || !task.monotone_cost() || task.cost_model().nonlinear) return;

  // Only slots some effect changes can differ between states.
  std::vector<bool> changed(slots, false);
  const auto mark_changed = [&](const CompiledEffects& e) {
    for (const CompiledNumericEffect& n : e.numeric) changed[static_cast<std::size_t>(n.slot)] = true;
  };
  for (const CompiledAction& a : task.actions()) {
    if (!a.reachable) continue;
    mark_changed(a.effects);
    for (const CompiledConditionalEffect& c : a.conditional) mark_changed(c.effects);
  }

  // Candidates from the conditions: the sign of every slack in the slot (a slot read by an equality, or by the
  // condition of a conditional effect, which would fire in one state and not the other, stays Equal).
  std::vector<Sign> condition_sign(slots, kNone);
  std::vector<bool> pinned(slots, false);
  const auto read_conjunction = [&](const CompiledConjunction& c, bool pin_all) {
    for (const CompiledCondition& cond : c.numeric) {
      const Slack s = slack_of(cond, bounds);
      for (const auto& [slot, sign] : s.term.signs) {
        const auto i = static_cast<std::size_t>(slot);
        if (s.equality || pin_all) pinned[i] = true;
        condition_sign[i] = plus(condition_sign[i], sign);
      }
    }
  };
  std::vector<Term> costs;
  std::vector<std::pair<Term, std::pair<model::NumericOp, int>>> updates;  // new value of a slot, per effect
  const auto read_effects = [&](const CompiledEffects& e) {
    for (const CompiledNumericEffect& n : e.numeric) {
      Term value = analyse(n.value, bounds);
      const Term self{bounds[static_cast<std::size_t>(n.slot)], {{n.slot, kUp}}};
      switch (n.op) {
        case model::NumericOp::Assign:
          break;
        case model::NumericOp::Increase:
          value = combine(self, value, self.range + value.range, add_rule);
          break;
        case model::NumericOp::Decrease:
          value = combine(self, value, self.range - value.range, subtract_rule);
          break;
        case model::NumericOp::ScaleUp:
          value = combine(self, value, self.range * value.range, multiply_rule);
          break;
        case model::NumericOp::ScaleDown:
          value = combine(self, value, self.range / value.range, divide_rule);
          break;
      }
      updates.push_back({std::move(value), {n.op, n.slot}});
    }
  };
  read_conjunction(task.goal(), false);
  for (const CompiledAction& a : task.actions()) {
    if (!a.reachable) continue;
    read_conjunction(a.precondition, false);
    read_effects(a.effects);
    costs.push_back(analyse(a.cost, bounds));
    for (const CompiledConditionalEffect& c : a.conditional) {
      read_conjunction(c.condition, true);
      read_effects(c.effects);
      costs.push_back(analyse(c.cost, bounds));
    }
  }
  std::vector<Sign> cost_sign(slots, kNone);
  for (const Term& c : costs)
    for (const auto& [slot, sign] : c.signs)
      cost_sign[static_cast<std::size_t>(slot)] = plus(cost_sign[static_cast<std::size_t>(slot)], sign);

  for (std::size_t i = 0; i < slots; ++i) {
    if (!changed[i] || pinned[i]) continue;
    Sign s = condition_sign[i];
    if (s == kNone) s = flip(cost_sign[i]);  // read by no condition: the direction in which it costs less
    if (s == kUp) directions_[i] = Direction::More;
    if (s == kDown) directions_[i] = Direction::Less;
  }
  // Costs must not grow in the better direction, effects must keep the order: demote to Equal until both hold.
  for (std::size_t i = 0; i < slots; ++i) {
    if (directions_[i] != Direction::Equal && cost_sign[i] != kNone && cost_sign[i] != flip(better(directions_[i])))
      directions_[i] = Direction::Equal;
  }
  for (bool again = true; again;) {
    again = false;
    for (const auto& [value, target] : updates) {
      const auto u = static_cast<std::size_t>(target.second);
      for (const auto& [slot, sign] : value.signs) {
        const auto v = static_cast<std::size_t>(slot);
        if (directions_[v] == Direction::Equal || sign == kNone) continue;
        // The new value of u must be at least as good in t as in s: a better v moves it in u's better direction.
        // Otherwise v gets no order (then t and s agree on it, and the effect gives u the same value in both).
        const bool keeps =
            directions_[u] != Direction::Equal && sign == (directions_[u] == directions_[v] ? kUp : kDown);
        if (keeps) continue;
        directions_[v] = Direction::Equal;
        again = true;
      }
    }
  }
  for (std::size_t i = 0; i < slots; ++i)
    (directions_[i] == Direction::Equal ? equal_slots_ : ordered_slots_).push_back(static_cast<int>(i));
  enabled_ = !ordered_slots_.empty();
}

std::string NumericDominance::describe(const CompiledTask& task) const {
  std::string out;
  for (int slot : ordered_slots_) {
    if (!out.empty()) out += ", ";
    out += task.ground().numeric_variables[static_cast<std::size_t>(task.variable_of(slot))];
    out += direction(slot) == Direction::Less ? " less" : " more";
  }
  return out;
}

std::uint64_t NumericDominance::key(const Word* bits, const double* values) const {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&](std::uint64_t x) { h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  for (int w = 0; w < words_; ++w) mix(bits[w]);
  for (int slot : equal_slots_) mix(std::bit_cast<std::uint64_t>(values[slot]));
  return h;
}

bool NumericDominance::dominates(const Word* t_bits, const double* t_values, const Word* s_bits,
                                 const double* s_values) const {
  if (std::memcmp(t_bits, s_bits, sizeof(Word) * static_cast<std::size_t>(words_)) != 0) return false;
  for (int slot : equal_slots_)
    if (std::bit_cast<std::uint64_t>(t_values[slot]) != std::bit_cast<std::uint64_t>(s_values[slot])) return false;
  for (int slot : ordered_slots_) {
    const double t = t_values[slot], s = s_values[slot];
    if (std::isnan(t) || std::isnan(s)) {
      if (std::isnan(t) != std::isnan(s)) return false;  // undefined in one of them only
      continue;
    }
    if (direction(slot) == Direction::Less ? t > s : t < s) return false;
  }
  return true;
}

}  // namespace auvplan::planner
