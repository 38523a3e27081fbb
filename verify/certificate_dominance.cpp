#include "verify/certificate_dominance.hpp"

#include <vector>

#include "verify/certificate_costs.hpp"
#include "verify/state_hash.hpp"

namespace auvplan::verify {

namespace {

using model::ArithmeticOp;
using model::Comparison;
using model::Condition;
using model::Effect;
using model::Expression;
using model::NumericOp;
using Dir = DominanceDirection;

// e(s) <= e(t) (inc) and e(s) >= e(t) (dec) for every s dominating t; both: equal in s and t.
struct Mono {
  bool inc = false;
  bool dec = false;
  bool same() const { return inc && dec; }
};

Mono flip(Mono m) {
  return {m.dec, m.inc};
}

class Analysis {
 public:
  Analysis(const model::Domain& domain, const model::Problem& problem, const CertificateCosts& costs)
      : domain_(domain), problem_(problem), costs_(costs), signs_(problem, costs.updated) {}

  CertificateDominance run() {
    guess();
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& action : domain_.actions) {
        changed = check_condition(action.precondition) || changed;
        for (const auto& e : action.effects) changed = check_effect(e) || changed;
        changed = check_assign_conflicts(action) || changed;
      }
      changed = check_condition(problem_.goal) || changed;
    }
    return d_;
  }

 private:
  Mono mono(const Expression& e) const {
    switch (e.kind) {
      case Expression::Kind::Constant:
        return {true, true};
      case Expression::Kind::Fluent: {
        const std::string& f = e.fluent.function;
        if (!costs_.updated.contains(f)) return {true, true};  // static: the same everywhere
        const auto it = d_.directions.find(f);
        if (it == d_.directions.end()) return {};  // a cost function (read nowhere, by the cost analysis)
        if (it->second == Dir::Less) return {true, false};
        if (it->second == Dir::More) return {false, true};
        return {true, true};
      }
      case Expression::Kind::Arithmetic:
        break;
    }
    switch (e.op) {
      case ArithmeticOp::Add: {
        Mono r{true, true};
        for (const auto& o : e.operands) {
          const Mono m = mono(o);
          r = {r.inc && m.inc, r.dec && m.dec};
        }
        return r;
      }
      case ArithmeticOp::Subtract: {
        const Mono a = mono(e.operands[0]), b = mono(e.operands[1]);
        return {a.inc && b.dec, a.dec && b.inc};
      }
      case ArithmeticOp::Negate:
        return flip(mono(e.operands[0]));
      case ArithmeticOp::Multiply: {
        Mono r = mono(e.operands[0]);
        Sign rs = signs_.of(e.operands[0], costs_.nonnegative);
        for (std::size_t i = 1; i < e.operands.size(); ++i) {
          const Mono m = mono(e.operands[i]);
          const Sign ms = signs_.of(e.operands[i], costs_.nonnegative);
          r = product(r, rs, m, ms);
          rs = {(rs.nonneg && ms.nonneg) || (rs.nonpos && ms.nonpos),
                (rs.nonneg && ms.nonpos) || (rs.nonpos && ms.nonneg)};
        }
        return r;
      }
      case ArithmeticOp::Divide: {
        const Mono a = mono(e.operands[0]), b = mono(e.operands[1]);
        if (!b.same()) return a.same() && b.same() ? Mono{true, true} : Mono{};  // a divisor that may differ
        const Sign bs = signs_.of(e.operands[1], costs_.nonnegative);
        if (a.same()) return {true, true};
        if (bs.nonneg) return a;  // a zero divisor fails the step in both states
        if (bs.nonpos) return flip(a);
        return {};
      }
    }
    return {};
  }

  static Mono product(Mono a, Sign as, Mono b, Sign bs) {
    if (a.same() && b.same()) return {true, true};
    if (a.same()) return as.nonneg ? b : as.nonpos ? flip(b) : Mono{};
    if (b.same()) return bs.nonneg ? a : bs.nonpos ? flip(a) : Mono{};
    if (as.nonneg && bs.nonneg) return {a.inc && b.inc, a.dec && b.dec};
    return {};
  }

  // "Holds in t => holds in s" for a condition read with `positive` polarity.
  bool good(const Condition& c, bool positive) const {
    switch (c.kind) {
      case Condition::Kind::True:
      case Condition::Kind::Atom:
      case Condition::Kind::TermEqual:
        return true;
      case Condition::Kind::Compare: {
        const Mono l = mono(c.lhs), r = mono(c.rhs);
        Comparison op = c.comparison;
        if (!positive) op = negated(op);
        switch (op) {
          case Comparison::Less:
          case Comparison::LessEqual:
            return l.inc && r.dec;
          case Comparison::Greater:
          case Comparison::GreaterEqual:
            return l.dec && r.inc;
          case Comparison::Equal:
            break;
        }
        return l.same() && r.same();
      }
      case Condition::Kind::And:
      case Condition::Kind::Or:
      case Condition::Kind::Exists:
      case Condition::Kind::Forall:
        for (const auto& child : c.children)
          if (!good(child, positive)) return false;
        return true;
      case Condition::Kind::Not:
        return good(c.children.at(0), !positive);
      case Condition::Kind::Imply:
        return good(c.children.at(0), !positive) && good(c.children.at(1), positive);
    }
    return false;
  }

  // True in s exactly when in t: only atoms and equal values.
  bool same_truth(const Condition& c) const {
    if (c.kind == Condition::Kind::Compare) return mono(c.lhs).same() && mono(c.rhs).same();
    for (const auto& child : c.children)
      if (!same_truth(child)) return false;
    return true;
  }

  static Comparison negated(Comparison op) {
    switch (op) {
      case Comparison::Less:
        return Comparison::GreaterEqual;
      case Comparison::LessEqual:
        return Comparison::Greater;
      case Comparison::Greater:
        return Comparison::LessEqual;
      case Comparison::GreaterEqual:
        return Comparison::Less;
      case Comparison::Equal:
        break;
    }
    return op;  // = and its negation: both need equal sides
  }

  // Demotes every ordered function in `names` to Equal; true if any changed.
  bool demote(const std::set<std::string>& names) {
    bool changed = false;
    for (const auto& f : names) {
      const auto it = d_.directions.find(f);
      if (it != d_.directions.end() && it->second != Dir::Equal) {
        it->second = Dir::Equal;
        changed = true;
      }
    }
    return changed;
  }

  bool check_condition(const Condition& c) {
    if (good(c, true)) return false;
    std::set<std::string> read;
    functions_in(c, read);
    return demote(read);
  }

  bool check_effect(const Effect& e) {
    bool changed = false;
    if (e.kind == Effect::Kind::When && !same_truth(e.condition)) {
      std::set<std::string> read;
      functions_in(e.condition, read);
      changed = demote(read);
    }
    for (const auto& child : e.children) changed = check_effect(child) || changed;
    if (e.kind != Effect::Kind::Numeric) return changed;
    const std::string& f = e.target.function;
    const Mono v = mono(e.value);
    bool ok = true;
    if (costs_.cost_functions.contains(f)) {
      // The cost from s must be no greater: the contribution's sign as in the cost analysis (increase, minimize).
      const int direction = (e.op == NumericOp::Increase ? 1 : -1) * (costs_.minimize ? 1 : -1) * coefficient(f);
      ok = direction == 0 || (direction > 0 ? v.inc : v.dec);
    } else {
      const Dir dir = d_.directions.at(f);
      switch (e.op) {
        case NumericOp::Assign:
        case NumericOp::Increase:
          ok = dir == Dir::Less ? v.inc : dir == Dir::More ? v.dec : v.same();
          break;
        case NumericOp::Decrease:
          ok = dir == Dir::Less ? v.dec : dir == Dir::More ? v.inc : v.same();
          break;
        case NumericOp::ScaleUp:
        case NumericOp::ScaleDown:
          ok = v.same() && (dir == Dir::Equal || signs_.of(e.value, costs_.nonnegative).nonneg);
          break;
      }
    }
    if (ok) return changed;
    std::set<std::string> read;
    functions_in(e.value, read);
    read.insert(f);
    return demote(read) || changed;
  }

  // Two assigns of one function fail the step when their values differ: that must not depend on ordered values.
  bool check_assign_conflicts(const model::Action& action) {
    std::map<std::string, std::vector<const Effect*>> by_target;
    auto collect = [&](const Effect& e, auto& self) -> void {
      if (e.kind == Effect::Kind::Numeric) by_target[e.target.function].push_back(&e);
      for (const auto& child : e.children) self(child, self);
    };
    for (const auto& e : action.effects) collect(e, collect);
    bool changed = false;
    for (const auto& [f, effects] : by_target) {
      if (effects.size() < 2) continue;
      std::set<std::string> read;
      for (const Effect* e : effects)
        if (!mono(e->value).same()) functions_in(e->value, read);
      changed = demote(read) || changed;
    }
    return changed;
  }

  // The sign of a cost function's coefficient in the metric: the cost analysis accepted only linear metrics with
  // constant coefficients; +1 unless the metric negates it (checked by evaluating the form's structure).
  int coefficient(const std::string& f) const { return coefficient_in(problem_.metric->expression, f); }
  static int coefficient_in(const Expression& e, const std::string& f) {
    switch (e.kind) {
      case Expression::Kind::Constant:
        return 0;
      case Expression::Kind::Fluent:
        return e.fluent.function == f ? 1 : 0;
      case Expression::Kind::Arithmetic:
        break;
    }
    int r = 0;
    for (std::size_t i = 0; i < e.operands.size(); ++i) {
      int c = coefficient_in(e.operands[i], f);
      if (c == 0) continue;
      if ((e.op == ArithmeticOp::Subtract && i == 1) || e.op == ArithmeticOp::Negate) c = -c;
      if (e.op == ArithmeticOp::Multiply || e.op == ArithmeticOp::Divide) {
        for (std::size_t j = 0; j < e.operands.size(); ++j) {
          if (j == i || e.operands[j].kind != Expression::Kind::Constant) continue;
          c *= Rational(e.operands[j].constant).sign();
        }
      }
      r = c;
    }
    return r;
  }

  // The first directions: by how conditions and costs read each function (a guess; run() verifies it).
  void guess() {
    std::map<std::string, int> votes;  // bit 1: wants low, bit 2: wants high
    auto vote = [&](const Expression& e, int sign, auto& self) -> void {
      if (e.kind == Expression::Kind::Fluent) votes[e.fluent.function] |= sign > 0 ? 1 : 2;
      for (std::size_t i = 0; i < e.operands.size(); ++i) {
        const bool flips = (e.op == ArithmeticOp::Subtract && i == 1) || e.op == ArithmeticOp::Negate;
        self(e.operands[i], flips ? -sign : sign, self);
      }
    };
    auto condition = [&](const Condition& c, bool positive, auto& self) -> void {
      if (c.kind == Condition::Kind::Compare) {
        const Comparison op = positive ? c.comparison : negated(c.comparison);
        const bool less = op == Comparison::Less || op == Comparison::LessEqual;
        const bool greater = op == Comparison::Greater || op == Comparison::GreaterEqual;
        if (less || greater) {
          vote(c.lhs, less ? 1 : -1, vote);
          vote(c.rhs, less ? -1 : 1, vote);
        }
      }
      for (std::size_t i = 0; i < c.children.size(); ++i) {
        const bool flips = c.kind == Condition::Kind::Not || (c.kind == Condition::Kind::Imply && i == 0);
        self(c.children[i], flips ? !positive : positive, self);
      }
    };
    auto effect = [&](const Effect& e, auto& self) -> void {
      if (e.kind == Effect::Kind::Numeric && costs_.cost_functions.contains(e.target.function)) vote(e.value, 1, vote);
      for (const auto& child : e.children) self(child, self);
    };
    for (const auto& action : domain_.actions) {
      condition(action.precondition, true, condition);
      for (const auto& e : action.effects) effect(e, effect);
    }
    condition(problem_.goal, true, condition);
    for (const auto& f : costs_.updated) {
      if (costs_.cost_functions.contains(f)) continue;
      const int v = votes[f];
      d_.directions[f] = v == 2 ? Dir::More : v == 3 ? Dir::Equal : Dir::Less;
    }
  }

  const model::Domain& domain_;
  const model::Problem& problem_;
  const CertificateCosts& costs_;
  const SignAnalysis signs_;
  CertificateDominance d_;
};

}  // namespace

bool CertificateDominance::ordered() const {
  for (const auto& [f, dir] : directions)
    if (dir != Dir::Equal) return true;
  return false;
}

std::string CertificateDominance::describe() const {
  std::string s;
  for (const auto& [f, dir] : directions) {
    if (dir == Dir::Equal) continue;
    s += (s.empty() ? "" : ", ") + f + (dir == Dir::Less ? " less" : " more");
  }
  return s.empty() ? "none" : s;
}

CertificateDominance analyse_certificate_dominance(const model::Domain& domain, const model::Problem& problem,
                                                   const CertificateCosts& costs) {
  return Analysis(domain, problem, costs).run();
}

namespace {

// Whether the fluent's exact value belongs to the group (Equal directions; cost functions are left out entirely).
bool value_in_group(const CertificateDominance& d, const std::string& function) {
  const auto it = d.directions.find(function);
  return it == d.directions.end() || it->second == Dir::Equal;
}

}  // namespace

std::uint64_t dominance_group_hash(const CertificateDominance& d, const CertificateCosts& costs, const State& s) {
  std::uint64_t h = state_atoms_hash(s);
  for (const auto& [fluent, value] : s.fluents) {
    if (costs.cost_functions.contains(fluent.name)) continue;
    h = hash_combine(h, ground_name_hash(fluent));
    h = hash_combine(h, !value ? 1 : value_in_group(d, fluent.name) ? rational_hash(*value) : 2);
  }
  return h;
}

bool same_dominance_group(const CertificateDominance& d, const CertificateCosts& costs, const State& s,
                          const State& t) {
  if (s.atoms != t.atoms) return false;
  return same_fluents(s, t, costs.cost_functions,
                      [&](const GroundName& f, const std::optional<Rational>& a, const std::optional<Rational>& b) {
                        if (a.has_value() != b.has_value()) return false;
                        return !a || !value_in_group(d, f.name) || *a == *b;
                      });
}

bool dominates(const CertificateDominance& d, const CertificateCosts& costs, const State& s, const State& t) {
  for (const auto& [fluent, value] : s.fluents) {
    if (!value || costs.cost_functions.contains(fluent.name)) continue;
    const auto it = d.directions.find(fluent.name);
    if (it == d.directions.end() || it->second == Dir::Equal) continue;  // equal by the group key
    const auto other = t.fluents.find(fluent);
    if (other == t.fluents.end() || !other->second) return false;
    if (it->second == Dir::Less ? *value > *other->second : *value < *other->second) return false;
  }
  return true;
}

}  // namespace auvplan::verify
