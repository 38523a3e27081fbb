#include "verify/certificate_costs.hpp"

#include <map>

namespace auvplan::verify {

namespace {

using model::ArithmeticOp;
using model::Condition;
using model::Effect;
using model::Expression;
using model::NumericOp;

// Every numeric effect (inside when / forall too), with what its conditions and values read.
template <typename Visit>
void for_each_numeric(const Effect& e, std::set<std::string>& read, Visit visit) {
  if (e.kind == Effect::Kind::Numeric) {
    functions_in(e.value, read);
    visit(e);
  }
  if (e.kind == Effect::Kind::When) functions_in(e.condition, read);
  for (const auto& child : e.children) for_each_numeric(child, read, visit);
}

// The sign of cost function f's coefficient in the linear metric e (+1 / -1), 0 when absent; nullopt when e is not
// linear in the cost functions with constant coefficients, or reads another changing function.
std::optional<int> coefficient_sign(const Expression& e, const std::string& f, const std::set<std::string>& cost,
                                    const std::set<std::string>& updated) {
  switch (e.kind) {
    case Expression::Kind::Constant:
      return 0;
    case Expression::Kind::Fluent:
      if (e.fluent.function == f) return 1;
      if (cost.contains(e.fluent.function)) return 0;
      if (updated.contains(e.fluent.function)) return std::nullopt;  // a residual over state variables
      return std::nullopt;  // a static function in the metric: not supported (its sign would matter)
    case Expression::Kind::Arithmetic:
      break;
  }
  auto combine = [](std::optional<int> a, std::optional<int> b) -> std::optional<int> {
    if (!a || !b) return std::nullopt;
    if (*a == 0) return b;
    if (*b == 0 || *a == *b) return a;
    return std::nullopt;  // f with both signs: not decided here
  };
  switch (e.op) {
    case ArithmeticOp::Add: {
      std::optional<int> r = 0;
      for (const auto& o : e.operands) r = combine(r, coefficient_sign(o, f, cost, updated));
      return r;
    }
    case ArithmeticOp::Subtract: {
      const auto b = coefficient_sign(e.operands[1], f, cost, updated);
      return combine(coefficient_sign(e.operands[0], f, cost, updated), b ? std::optional<int>(-*b) : std::nullopt);
    }
    case ArithmeticOp::Negate: {
      const auto a = coefficient_sign(e.operands[0], f, cost, updated);
      return a ? std::optional<int>(-*a) : std::nullopt;
    }
    case ArithmeticOp::Multiply: {
      // Linear: constant numbers times one linear operand.
      int factor = 1;
      std::optional<int> inner = 0;
      bool seen_linear = false;
      for (const auto& o : e.operands) {
        if (o.kind == Expression::Kind::Constant) {
          factor *= Rational(o.constant).sign();
          continue;
        }
        if (seen_linear) return std::nullopt;
        seen_linear = true;
        inner = coefficient_sign(o, f, cost, updated);
      }
      if (!inner) return std::nullopt;
      return *inner * factor;
    }
    case ArithmeticOp::Divide: {
      if (e.operands[1].kind != Expression::Kind::Constant) return std::nullopt;
      const int d = Rational(e.operands[1].constant).sign();
      const auto a = coefficient_sign(e.operands[0], f, cost, updated);
      if (!a || d == 0) return std::nullopt;
      return *a * d;
    }
  }
  return std::nullopt;
}

}  // namespace

SignAnalysis::SignAnalysis(const model::Problem& problem, const std::set<std::string>& updated) : updated_(updated) {
  for (const auto& fv : problem.initial_values) {
    auto& s = initial_[fv.fluent.function];
    const int sign = Rational(fv.value).sign();
    if (!s.seen) {
      s = {true, sign >= 0, sign <= 0};
    } else {
      s.nonneg = s.nonneg && sign >= 0;
      s.nonpos = s.nonpos && sign <= 0;
    }
  }
}

bool SignAnalysis::initially_nonneg(const std::string& f) const {
  const auto it = initial_.find(f);
  return it == initial_.end() || it->second.nonneg;
}

Sign SignAnalysis::of(const Expression& e, const std::set<std::string>& nonneg) const {
  switch (e.kind) {
    case Expression::Kind::Constant: {
      const int s = Rational(e.constant).sign();
      return {s >= 0, s <= 0};
    }
    case Expression::Kind::Fluent: {
      const std::string& f = e.fluent.function;
      if (updated_.contains(f)) return {nonneg.contains(f), false};
      const auto it = initial_.find(f);
      if (it == initial_.end()) return {true, true};  // never defined: every read fails
      return {it->second.nonneg, it->second.nonpos};
    }
    case Expression::Kind::Arithmetic:
      break;
  }
  std::vector<Sign> s;
  for (const auto& o : e.operands) s.push_back(of(o, nonneg));
  switch (e.op) {
    case ArithmeticOp::Add: {
      Sign r{true, true};
      for (const auto& x : s) r = {r.nonneg && x.nonneg, r.nonpos && x.nonpos};
      return r;
    }
    case ArithmeticOp::Subtract:
      return {s[0].nonneg && s[1].nonpos, s[0].nonpos && s[1].nonneg};
    case ArithmeticOp::Negate:
      return {s[0].nonpos, s[0].nonneg};
    case ArithmeticOp::Multiply:
    case ArithmeticOp::Divide: {
      Sign r{true, false};  // the empty product is 1
      for (const auto& x : s) {
        const bool zero = x.nonneg && x.nonpos;
        if (zero) return {true, true};
        r = {(r.nonneg && x.nonneg) || (r.nonpos && x.nonpos), (r.nonneg && x.nonpos) || (r.nonpos && x.nonneg)};
      }
      return r;
    }
  }
  return {};
}

CertificateCosts analyse_certificate_costs(const model::Domain& domain, const model::Problem& problem) {
  CertificateCosts c;
  std::set<std::string> read, updated, non_additive;
  std::vector<const Effect*> numeric;
  for (const auto& action : domain.actions) {
    functions_in(action.precondition, read);
    for (const auto& e : action.effects) {
      for_each_numeric(e, read, [&](const Effect& n) {
        updated.insert(n.target.function);
        if (n.op != NumericOp::Increase && n.op != NumericOp::Decrease) non_additive.insert(n.target.function);
        numeric.push_back(&n);
      });
    }
  }
  functions_in(problem.goal, read);
  if (!problem.metric) {
    c.unit = true;
  } else {
    c.minimize = problem.metric->minimize;
    std::set<std::string> in_metric;
    functions_in(problem.metric->expression, in_metric);
    if (in_metric.contains("total-time") && domain.find_function("total-time") == nullptr) {
      c.reason = "the metric reads total-time, which the domain does not declare (the plan length)";
      return c;
    }
    for (const auto& f : in_metric)
      if (updated.contains(f) && !read.contains(f) && !non_additive.contains(f)) c.cost_functions.insert(f);
    for (const auto& f : in_metric) {
      if (!c.cost_functions.contains(f)) {
        c.reason = "the metric reads (" + f + "), which is not a cost function (only increased or decreased, read " +
                   "nowhere else)";
        return c;
      }
    }
  }
  // The sign analysis: the greatest inductive set of nonnegative changing functions.
  c.updated = updated;
  const SignAnalysis signs(problem, c.updated);
  for (const auto& f : updated)
    if (signs.initially_nonneg(f)) c.nonnegative.insert(f);
  auto keeps_nonneg = [&](const Effect& n) {
    const Sign s = signs.of(n.value, c.nonnegative);
    switch (n.op) {
      case NumericOp::Increase:
      case NumericOp::Assign:
      case NumericOp::ScaleUp:
      case NumericOp::ScaleDown:
        return s.nonneg;
      case NumericOp::Decrease:
        return s.nonpos;
    }
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (const Effect* n : numeric) {
      if (c.nonnegative.contains(n->target.function) && !keeps_nonneg(*n)) {
        c.nonnegative.erase(n->target.function);
        changed = true;
      }
    }
  }
  // Every cost effect's contribution to the metric (in minimisation form) is >= 0.
  for (const Effect* n : numeric) {
    if (!c.cost_functions.contains(n->target.function)) continue;
    const auto coef = coefficient_sign(problem.metric->expression, n->target.function, c.cost_functions, updated);
    if (!coef) {
      c.reason = "the metric is not a linear form with constant coefficients over its cost functions";
      return c;
    }
    const int direction = *coef * (n->op == NumericOp::Increase ? 1 : -1) * (c.minimize ? 1 : -1);
    const Sign s = signs.of(n->value, c.nonnegative);
    if (direction != 0 && !(direction > 0 ? s.nonneg : s.nonpos)) {
      c.reason = "cannot prove that the cost effect on (" + n->target.function +
                 ") is >= 0 in every reachable state (needed for the g bound)";
      return c;
    }
  }
  c.supported = true;
  return c;
}

Rational min_form_metric(const CertificateCosts& costs, const Evaluator& ev, const model::Problem& problem,
                         const State& state) {
  if (costs.unit || !problem.metric) return Rational(0);
  const Rational m = ev.value(problem.metric->expression, {}, state);
  return costs.minimize ? m : -m;
}

void functions_in(const model::Expression& e, std::set<std::string>& out) {
  if (e.kind == model::Expression::Kind::Fluent) out.insert(e.fluent.function);
  for (const auto& o : e.operands) functions_in(o, out);
}

void functions_in(const model::Condition& c, std::set<std::string>& out) {
  if (c.kind == model::Condition::Kind::Compare) {
    functions_in(c.lhs, out);
    functions_in(c.rhs, out);
  }
  for (const auto& child : c.children) functions_in(child, out);
}

}  // namespace auvplan::verify
