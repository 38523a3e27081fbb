#include "verify/certificate_goal_bound.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace auvplan::verify {

namespace {

using model::GroundExpression;

// An interval of extended rationals: nullopt ends are infinite.
struct Interval {
  std::optional<Rational> lo, hi;
  static Interval point(const Rational& v) { return {v, v}; }
  static Interval all() { return {}; }
};

Interval add(const Interval& a, const Interval& b) {
  Interval r;
  if (a.lo && b.lo) r.lo = *a.lo + *b.lo;
  if (a.hi && b.hi) r.hi = *a.hi + *b.hi;
  return r;
}

Interval negate(const Interval& a) {
  Interval r;
  if (a.hi) r.lo = -*a.hi;
  if (a.lo) r.hi = -*a.lo;
  return r;
}

Interval scale(const Interval& a, const Rational& k) {
  if (k.sign() == 0) return Interval::point(Rational(0));
  Interval r;
  if (a.lo) r.lo = *a.lo * k;
  if (a.hi) r.hi = *a.hi * k;
  return k.sign() > 0 ? r : Interval{r.hi, r.lo};
}

bool is_point(const Interval& a) {
  return a.lo && a.hi && *a.lo == *a.hi;
}

// The name of a ground numeric variable "(f a b)".
GroundName name_of(const std::string& text) {
  GroundName g;
  std::string word;
  bool first = true;
  for (char ch : text) {
    if (ch == '(') continue;
    if (ch == ' ' || ch == ')') {
      if (!word.empty()) (first ? g.name : g.arguments.emplace_back()) = word;
      if (!word.empty()) first = false;
      word.clear();
    } else {
      word += ch;
    }
  }
  return g;
}

class Analysis {
 public:
  Analysis(const model::GroundTask& task, const CertificateCosts& costs) : task_(task), costs_(costs) {
    lower_bounds();
  }

  // Lower bounds above 0 of the nonnegative functions (v >= lower_[v] in every reachable state): an inductive set,
  // from the initial values down: every assignment's value is at least the bound, every increase by a value >= 0, no
  // decrease or scaling. A function that fails, or a set still moving after a few rounds, falls back to 0 (the sign
  // analysis's own invariant).
  void lower_bounds() {
    for (std::size_t v = 0; v < task_.numeric_variables.size(); ++v) {
      const auto& init = task_.initial_values[v];
      if (!init || !costs_.nonnegative.contains(name_of(task_.numeric_variables[v]).name)) continue;
      const Rational r(*init);
      if (r.sign() > 0) lower_[static_cast<model::VariableId>(v)] = r;
    }
    auto each_effect = [&](auto&& f) {
      for (const auto& a : task_.actions) {
        for (const auto& n : a.effects.numeric) f(n);
        for (const auto& ce : a.conditional_effects)
          for (const auto& n : ce.effects.numeric) f(n);
      }
    };
    for (int round = 0; round < 8; ++round) {
      // Each effect judged under this round's bounds (lower_), the new ones collected in `next`.
      std::map<model::VariableId, Rational> next = lower_;
      each_effect([&](const model::NumericEffect& n) {
        const auto it = next.find(n.target);
        if (it == next.end()) return;
        const Interval value = range(n.value);
        std::optional<Rational> keeps;  // the least value the effect can leave
        if (n.op == model::NumericOp::Assign) {
          keeps = value.lo;
        } else if (n.op == model::NumericOp::Increase && value.lo && value.lo->sign() >= 0) {
          keeps = it->second;
        }
        if (!keeps || keeps->sign() <= 0) {
          next.erase(it);
        } else if (*keeps < it->second) {
          it->second = *keeps;
        }
      });
      if (next == lower_) return;
      lower_ = std::move(next);
    }
    lower_.clear();
  }

  // The value's range in every reachable state (variables: [0, inf) when proved >= 0, else unbounded).
  Interval range(const GroundExpression& e) const {
    switch (e.kind) {
      case GroundExpression::Kind::Constant:
        return Interval::point(Rational(e.constant));
      case GroundExpression::Kind::Variable: {
        const std::string& f = name_of(task_.numeric_variables[static_cast<std::size_t>(e.variable)]).name;
        if (!costs_.nonnegative.contains(f)) return Interval::all();
        const auto lo = lower_.find(e.variable);
        return {lo == lower_.end() ? Rational(0) : lo->second, std::nullopt};
      }
      case GroundExpression::Kind::Arithmetic:
        break;
    }
    std::vector<Interval> x;
    for (const auto& o : e.operands) x.push_back(range(o));
    switch (e.op) {
      case model::ArithmeticOp::Add: {
        Interval r = Interval::point(Rational(0));
        for (const auto& i : x) r = add(r, i);
        return r;
      }
      case model::ArithmeticOp::Subtract:
        return add(x[0], negate(x[1]));
      case model::ArithmeticOp::Negate:
        return negate(x[0]);
      case model::ArithmeticOp::Multiply: {
        Interval r = Interval::point(Rational(1));
        for (const auto& i : x) {
          if (is_point(i)) {
            r = scale(r, *i.lo);
          } else if (is_point(r)) {
            r = scale(i, *r.lo);
          } else {
            return Interval::all();
          }
        }
        return r;
      }
      case model::ArithmeticOp::Divide:
        if (is_point(x[1]) && x[1].lo->sign() != 0) return scale(x[0], Rational(1) / *x[1].lo);
        return Interval::all();
    }
    return Interval::all();
  }

  // e as sum of coefficient * variable + constant, or nullopt when it is not linear.
  struct Linear {
    std::map<model::VariableId, Rational> coefficients;
    Rational constant;
  };
  std::optional<Linear> linear(const GroundExpression& e) const {
    Linear l;
    switch (e.kind) {
      case GroundExpression::Kind::Constant:
        l.constant = Rational(e.constant);
        return l;
      case GroundExpression::Kind::Variable:
        l.coefficients[e.variable] = Rational(1);
        return l;
      case GroundExpression::Kind::Arithmetic:
        break;
    }
    std::vector<Linear> x;
    for (const auto& o : e.operands) {
      auto li = linear(o);
      if (!li) return std::nullopt;
      x.push_back(std::move(*li));
    }
    auto scaled = [](Linear a, const Rational& k) {
      for (auto& [v, c] : a.coefficients) c = c * k;
      a.constant = a.constant * k;
      return a;
    };
    auto sum = [](Linear a, const Linear& b) {
      for (const auto& [v, c] : b.coefficients) a.coefficients[v] = a.coefficients[v] + c;
      a.constant = a.constant + b.constant;
      return a;
    };
    switch (e.op) {
      case model::ArithmeticOp::Add:
        for (const auto& i : x) l = sum(std::move(l), i);
        return l;
      case model::ArithmeticOp::Subtract:
        return sum(x[0], scaled(x[1], Rational(-1)));
      case model::ArithmeticOp::Negate:
        return scaled(x[0], Rational(-1));
      case model::ArithmeticOp::Multiply: {
        Linear r;
        r.constant = Rational(1);
        for (const auto& i : x) {
          if (i.coefficients.empty()) {
            r = scaled(r, i.constant);
          } else if (r.coefficients.empty()) {
            r = scaled(i, r.constant);
          } else {
            return std::nullopt;
          }
        }
        return r;
      }
      case model::ArithmeticOp::Divide:
        if (!x[1].coefficients.empty() || x[1].constant.sign() == 0) return std::nullopt;
        return scaled(x[0], Rational(1) / x[1].constant);
    }
    return std::nullopt;
  }

  // The change of variable v by one numeric effect, times c: its range (unbounded for assignments and scalings).
  Interval change(const model::NumericEffect& n, const Rational& c) const {
    if (n.op == model::NumericOp::Increase) return scale(range(n.value), c);
    if (n.op == model::NumericOp::Decrease) return scale(range(n.value), -c);
    return Interval::all();
  }

  // The most one step of `a` can add to c * v (nullopt: no bound); conditional effects may not happen (>= 0 then).
  std::optional<Rational> most_growth(const model::GroundAction& a, model::VariableId v, const Rational& c) const {
    Rational total(0);
    auto take = [&](const model::NumericEffect& n, bool conditional) -> bool {
      if (n.target != v) return true;
      const Interval d = change(n, c);
      if (!d.hi) return false;
      total = total + (conditional ? std::max(Rational(0), *d.hi) : *d.hi);
      return true;
    };
    for (const auto& n : a.effects.numeric)
      if (!take(n, false)) return std::nullopt;
    for (const auto& ce : a.conditional_effects)
      for (const auto& n : ce.effects.numeric)
        if (!take(n, true)) return std::nullopt;
    return total;
  }

  // The least cost of one step of `a` (>= 0: the sign analysis proved every step cost >= 0).
  Rational least_cost(const model::GroundAction& a, const std::map<model::VariableId, Rational>& weights) const {
    if (costs_.unit) return Rational(1);
    Rational total(0);
    auto take = [&](const model::NumericEffect& n, bool conditional) -> bool {
      const auto w = weights.find(n.target);
      if (w == weights.end()) return true;
      const Interval d = change(n, costs_.minimize ? w->second : -w->second);
      if (!d.lo) return false;
      total = total + (conditional ? std::min(Rational(0), *d.lo) : *d.lo);
      return true;
    };
    for (const auto& n : a.effects.numeric)
      if (!take(n, false)) return Rational(0);
    for (const auto& ce : a.conditional_effects)
      for (const auto& n : ce.effects.numeric)
        if (!take(n, true)) return Rational(0);
    return std::max(Rational(0), total);
  }

 private:
  const model::GroundTask& task_;
  const CertificateCosts& costs_;
  std::map<model::VariableId, Rational> lower_;
};

// The turns of the steps that grow c * v (GoalCostBound, header): the atom q, the rate per unit and the least cost
// of a step adding q; nullopt when there is no such atom.
struct Turns {
  GroundName atom;
  Rational rate, cost;
};

std::optional<Turns> turns_of(const Analysis& an, const model::GroundTask& task,
                              const std::map<model::VariableId, Rational>& weights, model::VariableId v,
                              const Rational& c) {
  // The atoms every growing step requires and deletes, and none of them adds.
  std::optional<std::set<model::PropositionId>> shared;
  std::vector<const model::GroundAction*> growing;
  for (const auto& a : task.actions) {
    const auto growth = an.most_growth(a, v, c);
    if (!growth || growth->sign() <= 0) continue;
    growing.push_back(&a);
    std::set<model::PropositionId> q;
    for (const auto p : a.precondition.positive)
      if (std::find(a.effects.del.begin(), a.effects.del.end(), p) != a.effects.del.end()) q.insert(p);
    for (const auto p : a.effects.add) q.erase(p);
    for (const auto& ce : a.conditional_effects)
      for (const auto p : ce.effects.add) q.erase(p);
    if (shared) {
      std::erase_if(*shared, [&](model::PropositionId p) { return !q.contains(p); });
    } else {
      shared = std::move(q);
    }
  }
  if (!shared) return std::nullopt;
  std::optional<Turns> best;
  for (const model::PropositionId q : *shared) {
    std::optional<Rational> turn;  // the least cost of a step adding q
    for (const auto& a : task.actions) {
      bool adds = std::find(a.effects.add.begin(), a.effects.add.end(), q) != a.effects.add.end();
      for (const auto& ce : a.conditional_effects)
        adds = adds || std::find(ce.effects.add.begin(), ce.effects.add.end(), q) != ce.effects.add.end();
      if (!adds) continue;
      const Rational k = an.least_cost(a, weights);
      if (!turn || k < *turn) turn = k;
    }
    if (!turn || turn->sign() <= 0) continue;
    std::optional<Rational> rate;
    for (const model::GroundAction* a : growing) {
      const Rational r = (an.least_cost(*a, weights) + *turn) / *an.most_growth(*a, v, c);
      if (!rate || r < *rate) rate = r;
    }
    if (!rate || (best && *rate <= best->rate)) continue;
    best = Turns{name_of(task.propositions[static_cast<std::size_t>(q)]), *rate, *turn};
  }
  return best;
}

}  // namespace

GoalCostBound::GoalCostBound(const model::GroundTask& task, const CertificateCosts& costs) {
  if (!costs.supported) return;
  for (const auto& a : task.actions)
    if (a.auxiliary) return;  // a disjunctive goal: task.goal is the grounder's goal atom, not the problem's
  const Analysis an(task, costs);
  std::map<model::VariableId, Rational> weights;  // the metric's linear form (min form applied in least_cost)
  if (!costs.unit) {
    if (!task.metric) return;
    const auto m = an.linear(task.metric->expression);
    if (!m) return;
    weights = m->coefficients;
  }
  for (const auto& cond : task.goal.numeric) {
    const auto lhs = an.linear(cond.lhs), rhs = an.linear(cond.rhs);
    if (!lhs || !rhs) continue;
    Analysis::Linear diff = *lhs;  // lhs - rhs
    for (const auto& [v, c] : rhs->coefficients) diff.coefficients[v] = diff.coefficients[v] - c;
    diff.constant = diff.constant - rhs->constant;
    std::erase_if(diff.coefficients, [](const auto& e) { return e.second.sign() == 0; });
    if (diff.coefficients.size() != 1) continue;
    std::vector<int> directions;  // +1: lhs - rhs >= 0 needed; -1: rhs - lhs >= 0
    switch (cond.comparison) {
      case model::Comparison::GreaterEqual:
      case model::Comparison::Greater:
        directions = {1};
        break;
      case model::Comparison::LessEqual:
      case model::Comparison::Less:
        directions = {-1};
        break;
      case model::Comparison::Equal:
        directions = {1, -1};
        break;
    }
    const auto [v, coefficient] = *diff.coefficients.begin();
    for (const int dir : directions) {
      const Rational c = coefficient * Rational(dir), d = diff.constant * Rational(dir);
      std::optional<Rational> rate;  // the least cost per unit of growth of c * v
      bool bounded = true;
      for (const auto& a : task.actions) {
        const auto growth = an.most_growth(a, v, c);
        if (!growth) {
          bounded = false;
          break;
        }
        if (growth->sign() <= 0) continue;
        const Rational r = an.least_cost(a, weights) / *growth;
        if (!rate || r < *rate) rate = r;
      }
      if (!bounded || !rate || rate->sign() <= 0) continue;
      const GroundName f = name_of(task.numeric_variables[static_cast<std::size_t>(v)]);
      const auto it = std::find(functions_.begin(), functions_.end(), f);
      const std::size_t index = static_cast<std::size_t>(it - functions_.begin());
      if (it == functions_.end()) functions_.push_back(f);
      Term term{index, c, d, *rate, -1, Rational(0), Rational(0)};
      if (auto turns = turns_of(an, task, weights, v, c)) {
        const auto at = std::find(atoms_.begin(), atoms_.end(), turns->atom);
        term.atom = static_cast<int>(at - atoms_.begin());
        if (at == atoms_.end()) atoms_.push_back(turns->atom);
        term.turn_rate = turns->rate;
        term.turn_cost = turns->cost;
      }
      terms_.push_back(std::move(term));
    }
  }
}

Rational GoalCostBound::operator()(const std::vector<std::optional<Rational>>& values,
                                   const std::vector<bool>& holds) const {
  Rational best(0);
  for (const Term& t : terms_) {
    const auto& v = values[t.function];
    if (!v) continue;
    const Rational missing = -t.d - t.c * *v;  // how much c * v must still grow
    if (missing.sign() <= 0) continue;
    const Rational h = missing * t.rate;
    if (h > best) best = h;
    if (t.atom < 0) continue;
    Rational turns = missing * t.turn_rate;
    if (holds[static_cast<std::size_t>(t.atom)]) turns -= t.turn_cost;
    if (turns > best) best = turns;
  }
  return best;
}

std::string GoalCostBound::describe() const {
  if (terms_.empty()) return "none";
  std::string s;
  for (const Term& t : terms_) {
    if (!s.empty()) s += ", ";
    s += t.rate.to_string() + " per unit of " + t.c.to_string() + " * " + functions_[t.function].to_string() +
         " short of " + (-t.d).to_string();
    if (t.atom >= 0)
      s += "; taking turns with " + atoms_[static_cast<std::size_t>(t.atom)].to_string() + ": " +
           t.turn_rate.to_string() + " per unit, less " + t.turn_cost.to_string() + " while it holds";
  }
  return s;
}

}  // namespace auvplan::verify
