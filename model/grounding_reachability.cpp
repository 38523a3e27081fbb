// Grounder, part 3: relaxed reachability. Atoms: delete relaxation from the initial state. Numeric variables:
// one interval each, grown by the effects of reachable actions; an increase, decrease, scaling or assignment of
// a non-constant that pushes a bound pushes it to infinity (the effect may repeat), an assignment of a constant
// joins it exactly. A condition is possible when its intervals allow it (with a small tolerance, so that decimal
// constants rounded to double never prune a reachable action). Reading an undefined variable makes a condition
// false and an effect void, as in the real semantics.
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/exact_arithmetic.hpp"
#include "model/grounding_internal.hpp"

namespace auvplan::model::grounding_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lo = 0, hi = 0;
  bool defined = false;
};

double times(double a, double b) {
  return (a == 0 || b == 0) ? 0.0 : a * b;
}

Interval multiply(const Interval& a, const Interval& b) {
  const double p[] = {times(a.lo, b.lo), times(a.lo, b.hi), times(a.hi, b.lo), times(a.hi, b.hi)};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4), true};
}

Interval divide(const Interval& a, const Interval& b) {
  if (b.lo <= 0 && b.hi >= 0) return {-kInf, kInf, true};  // the divisor may be zero: anything
  return multiply(a, Interval{1.0 / b.hi, 1.0 / b.lo, true});
}

Interval sane(Interval v) {
  if (std::isnan(v.lo)) v.lo = -kInf;
  if (std::isnan(v.hi)) v.hi = kInf;
  return v;
}

Interval eval(const GroundExpression& e, const Reachability& r) {
  switch (e.kind) {
    case GroundExpression::Kind::Constant:
      return {e.constant.value(), e.constant.value(), true};
    case GroundExpression::Kind::Variable: {
      const auto v = static_cast<std::size_t>(e.variable);
      return {r.lower[v], r.upper[v], r.defined[v]};
    }
    case GroundExpression::Kind::Arithmetic:
      break;
  }
  std::vector<Interval> xs;
  xs.reserve(e.operands.size());
  for (const auto& operand : e.operands) {
    xs.push_back(eval(operand, r));
    if (!xs.back().defined) return {};
  }
  Interval out = xs.front();
  switch (e.op) {
    case ArithmeticOp::Add:
      for (std::size_t i = 1; i < xs.size(); ++i) out = {out.lo + xs[i].lo, out.hi + xs[i].hi, true};
      break;
    case ArithmeticOp::Subtract:
      for (std::size_t i = 1; i < xs.size(); ++i) out = {out.lo - xs[i].hi, out.hi - xs[i].lo, true};
      break;
    case ArithmeticOp::Multiply:
      for (std::size_t i = 1; i < xs.size(); ++i) out = multiply(out, xs[i]);
      break;
    case ArithmeticOp::Divide:
      for (std::size_t i = 1; i < xs.size(); ++i) out = divide(out, xs[i]);
      break;
    case ArithmeticOp::Negate:
      out = {-out.hi, -out.lo, true};
      break;
  }
  return sane(out);
}

bool numeric_possible(const NumericCondition& c, const Reachability& r) {
  const Interval a = eval(c.lhs, r), b = eval(c.rhs, r);
  if (!a.defined || !b.defined) return false;
  double scale = 1.0;
  for (const double x : {a.lo, a.hi, b.lo, b.hi})
    if (std::isfinite(x)) scale = std::max(scale, std::fabs(x));
  const double tol = 1e-9 * scale;
  switch (c.comparison) {
    case Comparison::Less:
      return a.lo < b.hi + tol;
    case Comparison::LessEqual:
      return a.lo <= b.hi + tol;
    case Comparison::Equal:
      return a.lo <= b.hi + tol && b.lo <= a.hi + tol;
    case Comparison::GreaterEqual:
      return a.hi + tol >= b.lo;
    case Comparison::Greater:
      return a.hi + tol > b.lo;
  }
  return false;
}

class Explorer {
 public:
  explicit Explorer(Reachability& r) : r_(r) {}

  bool possible(const GroundConjunction& c) const {
    for (const PropositionId p : c.positive)
      if (!r_.proposition_reached[static_cast<std::size_t>(p)]) return false;
    for (const auto& n : c.numeric)
      if (!numeric_possible(n, r_)) return false;
    return true;
  }

  // Applies the relaxed effects; true when something grew.
  bool apply(const GroundEffects& e) {
    bool changed = false;
    for (const PropositionId p : e.add) {
      const auto i = static_cast<std::size_t>(p);
      if (!r_.proposition_reached[i]) {
        r_.proposition_reached[i] = true;
        changed = true;
      }
    }
    for (const auto& n : e.numeric) changed = apply(n) || changed;
    return changed;
  }

 private:
  bool apply(const NumericEffect& n) {
    const auto x = static_cast<std::size_t>(n.target);
    const Interval v = eval(n.value, r_);
    if (!v.defined) return false;
    if (!r_.defined[x]) {
      if (n.op != NumericOp::Assign) return false;  // updating an undefined value is an error: no effect
      r_.defined[x] = true;
      r_.lower[x] = v.lo;
      r_.upper[x] = v.hi;
      return true;
    }
    const Interval current{r_.lower[x], r_.upper[x], true};
    Interval next;
    switch (n.op) {
      case NumericOp::Assign:
        next = v;
        break;
      case NumericOp::Increase:
        next = {current.lo + v.lo, current.hi + v.hi, true};
        break;
      case NumericOp::Decrease:
        next = {current.lo - v.hi, current.hi - v.lo, true};
        break;
      case NumericOp::ScaleUp:
        next = multiply(current, v);
        break;
      case NumericOp::ScaleDown:
        next = divide(current, v);
        break;
    }
    next = sane(next);
    const bool exact = n.op == NumericOp::Assign && is_constant(n.value);
    bool changed = false;
    if (next.lo < current.lo) {
      r_.lower[x] = exact ? next.lo : -kInf;
      changed = true;
    }
    if (next.hi > current.hi) {
      r_.upper[x] = exact ? next.hi : kInf;
      changed = true;
    }
    return changed;
  }

  Reachability& r_;
};

}  // namespace

bool Reachability::possible(const NumericCondition& condition) const {
  return numeric_possible(condition, *this);
}

Reachability explore(const Workspace& ws) {
  Reachability r;
  const std::size_t n_props = ws.propositions.size(), n_vars = ws.variables.size();
  r.proposition_reached.assign(n_props, false);
  for (const int p : ws.init.true_propositions) r.proposition_reached[static_cast<std::size_t>(p)] = true;
  r.lower.assign(n_vars, 0.0);
  r.upper.assign(n_vars, 0.0);
  r.defined.assign(n_vars, false);
  for (const auto& [v, value] : ws.init.variable_values) {
    const auto i = static_cast<std::size_t>(v);
    r.lower[i] = r.upper[i] = value.value();
    r.defined[i] = true;
  }
  r.action_reachable.assign(ws.actions.size(), false);
  r.effect_reachable.resize(ws.actions.size());
  for (std::size_t a = 0; a < ws.actions.size(); ++a)
    r.effect_reachable[a].assign(ws.actions[a].conditional_effects.size(), false);

  Explorer explorer(r);
  const auto& interrupt = ws.options.interrupt;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t a = 0; a < ws.actions.size(); ++a) {
      if ((a & 4095U) == 4095U && interrupt && interrupt())
        throw GroundingInterrupted("grounding interrupted in the reachability analysis");
      const GroundAction& action = ws.actions[a];
      if (!r.action_reachable[a]) {
        if (!explorer.possible(action.precondition)) continue;
        r.action_reachable[a] = true;
        changed = true;
      }
      changed = explorer.apply(action.effects) || changed;
      for (std::size_t k = 0; k < action.conditional_effects.size(); ++k) {
        const ConditionalEffect& ce = action.conditional_effects[k];
        if (!r.effect_reachable[a][k]) {
          if (!explorer.possible(ce.condition)) continue;
          r.effect_reachable[a][k] = true;
          changed = true;
        }
        changed = explorer.apply(ce.effects) || changed;
      }
    }
  }
  return r;
}

}  // namespace auvplan::model::grounding_detail
