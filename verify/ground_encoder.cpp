#include "verify/ground_encoder.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "model/error.hpp"

namespace auvplan::verify::detail {

namespace {
template <typename T>
void add_unique(std::vector<T>& v, T x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

z3::expr number(z3::context& ctx, const model::Number& n) {
  const std::string den = n.denominator();
  return ctx.real_val((den == "1" ? n.numerator() : n.numerator() + "/" + den).c_str());
}
}  // namespace

GroundEncoder::GroundEncoder(z3::context& ctx, const model::GroundTask& task, bool stutter, std::string prefix)
    : ctx_(ctx), task_(task), stutter_(stutter), prefix_(std::move(prefix)) {
  index_effects();
}

void GroundEncoder::index_effects() {
  adders_.assign(task_.propositions.size(), {});
  deleters_.assign(task_.propositions.size(), {});
  writers_.assign(task_.numeric_variables.size(), {});
  goal_adders_.assign(task_.propositions.size(), {});
  auto note = [&](int a, const model::GroundEffects& e) {
    for (int p : e.add) add_unique(adders_.at(static_cast<std::size_t>(p)), a);
    for (int p : e.del) add_unique(deleters_.at(static_cast<std::size_t>(p)), a);
    for (const auto& n : e.numeric) add_unique(writers_.at(static_cast<std::size_t>(n.target)), a);
  };
  for (std::size_t a = 0; a < task_.actions.size(); ++a) {
    note(static_cast<int>(a), task_.actions[a].effects);
    if (task_.actions[a].auxiliary)
      for (int p : task_.actions[a].effects.add) add_unique(goal_adders_.at(static_cast<std::size_t>(p)), static_cast<int>(a));
    for (const auto& c : task_.actions[a].conditional_effects) note(static_cast<int>(a), c.effects);
  }
}

void GroundEncoder::ensure_step(int t) {
  while (static_cast<int>(props_.size()) <= t) {
    const auto step = std::to_string(props_.size());
    std::vector<z3::expr> ps, vs;
    for (const auto& p : task_.propositions) ps.push_back(ctx_.bool_const((prefix_ + p + "@" + step).c_str()));
    for (const auto& v : task_.numeric_variables) vs.push_back(ctx_.real_const((prefix_ + v + "@" + step).c_str()));
    props_.push_back(std::move(ps));
    vars_.push_back(std::move(vs));
  }
}

z3::expr GroundEncoder::proposition(int id, int t) {
  ensure_step(t);
  return props_[static_cast<std::size_t>(t)].at(static_cast<std::size_t>(id));
}

z3::expr GroundEncoder::variable(int id, int t) {
  ensure_step(t);
  return vars_[static_cast<std::size_t>(t)].at(static_cast<std::size_t>(id));
}

z3::expr GroundEncoder::chooses(int a, int t) {
  while (static_cast<int>(choices_.size()) <= t) {
    const auto step = "@" + std::to_string(choices_.size());
    std::vector<z3::expr> row;
    // A disjunctive precondition grounds to one action per alternative, all of the same name: the second and
    // later get "#k" so that each has its own choice variable.
    std::map<std::string, int> seen;
    for (const auto& ga : task_.actions) {
      std::string name = ga.to_string();
      const int k = seen[name]++;
      if (k > 0) name += "#" + std::to_string(k);
      row.push_back(ctx_.bool_const((prefix_ + name + step).c_str()));
    }
    row.push_back(ctx_.bool_const((prefix_ + "(end-of-plan)" + step).c_str()));
    choices_.push_back(std::move(row));
  }
  return choices_[static_cast<std::size_t>(t)].at(static_cast<std::size_t>(a));
}

z3::expr GroundEncoder::initial() {
  z3::expr_vector parts(ctx_);
  std::vector<bool> truth(task_.propositions.size(), false);
  for (int p : task_.initial_true) truth.at(static_cast<std::size_t>(p)) = true;
  for (std::size_t p = 0; p < truth.size(); ++p)
    parts.push_back(truth[p] ? proposition(static_cast<int>(p), 0) : !proposition(static_cast<int>(p), 0));
  for (std::size_t v = 0; v < task_.numeric_variables.size(); ++v)
    if (v < task_.initial_values.size() && task_.initial_values[v])
      parts.push_back(variable(static_cast<int>(v), 0) == number(ctx_, *task_.initial_values[v]));
  return z3::mk_and(parts);
}

z3::expr GroundEncoder::expression(const model::GroundExpression& e, int t) {
  using K = model::GroundExpression::Kind;
  switch (e.kind) {
    case K::Constant: return number(ctx_, e.constant);
    case K::Variable: return variable(e.variable, t);
    case K::Arithmetic: {
      if (e.operands.empty()) throw model::InputError("ground arithmetic without operands");
      z3::expr r = expression(e.operands.front(), t);
      switch (e.op) {
        case model::ArithmeticOp::Negate: return -r;
        case model::ArithmeticOp::Add:
          for (std::size_t i = 1; i < e.operands.size(); ++i) r = r + expression(e.operands[i], t);
          return r;
        case model::ArithmeticOp::Multiply:
          for (std::size_t i = 1; i < e.operands.size(); ++i) r = r * expression(e.operands[i], t);
          return r;
        case model::ArithmeticOp::Subtract:
          return e.operands.size() == 1 ? -r : r - expression(e.operands.at(1), t);
        case model::ArithmeticOp::Divide: return r / expression(e.operands.at(1), t);
      }
    }
  }
  throw model::InputError("malformed ground expression");
}

z3::expr GroundEncoder::conjunction(const model::GroundConjunction& c, int t) {
  z3::expr_vector parts(ctx_);
  for (int p : c.positive) parts.push_back(proposition(p, t));
  for (int p : c.negative) parts.push_back(!proposition(p, t));
  for (const auto& n : c.numeric) {
    const z3::expr l = expression(n.lhs, t), r = expression(n.rhs, t);
    switch (n.comparison) {
      case model::Comparison::Less: parts.push_back(l < r); break;
      case model::Comparison::LessEqual: parts.push_back(l <= r); break;
      case model::Comparison::Equal: parts.push_back(l == r); break;
      case model::Comparison::GreaterEqual: parts.push_back(l >= r); break;
      case model::Comparison::Greater: parts.push_back(l > r); break;
    }
  }
  return z3::mk_and(parts);
}

namespace {
void divisors(const model::GroundExpression& e, std::vector<const model::GroundExpression*>& out) {
  if (e.kind != model::GroundExpression::Kind::Arithmetic) return;
  if (e.op == model::ArithmeticOp::Divide && e.operands.size() == 2) out.push_back(&e.operands[1]);
  for (const auto& o : e.operands) divisors(o, out);
}
void divisors(const model::GroundConjunction& c, std::vector<const model::GroundExpression*>& out) {
  for (const auto& n : c.numeric) {
    divisors(n.lhs, out);
    divisors(n.rhs, out);
  }
}
}  // namespace

z3::expr GroundEncoder::applicable(int a, int t) {
  // The precondition, and (as the validator) no division by zero in it or in an effect's value.
  const model::GroundAction& ga = task_.actions.at(static_cast<std::size_t>(a));
  std::vector<const model::GroundExpression*> ds;
  divisors(ga.precondition, ds);
  for (const auto& e : ga.effects.numeric) divisors(e.value, ds);
  z3::expr_vector parts(ctx_);
  parts.push_back(conjunction(ga.precondition, t));
  for (const auto* d : ds) {
    const z3::expr x = expression(*d, t);
    if (!x.is_numeral()) parts.push_back(x != 0);
    else if (x.simplify().is_numeral() && Z3_get_numeral_string(ctx_, x.simplify()) == std::string("0"))
      parts.push_back(ctx_.bool_val(false));
  }
  for (const auto& c : ga.conditional_effects)
    for (const auto& e : c.effects.numeric) {
      std::vector<const model::GroundExpression*> cds;
      divisors(e.value, cds);
      for (const auto* d : cds) parts.push_back(z3::implies(conjunction(c.condition, t), expression(*d, t) != 0));
    }
  return parts.size() == 1 ? parts[0] : z3::mk_and(parts);
}

z3::expr GroundEncoder::none_applicable(int t) {
  z3::expr_vector parts(ctx_);
  for (std::size_t a = 0; a < task_.actions.size(); ++a)
    if (!auxiliary(static_cast<int>(a))) parts.push_back(!applicable(static_cast<int>(a), t));
  return z3::mk_and(parts);
}

z3::expr GroundEncoder::goal(int t) {
  model::GroundConjunction rest = task_.goal;
  z3::expr_vector parts(ctx_);
  std::erase_if(rest.positive, [&](int p) {
    const auto& adders = goal_adders_.at(static_cast<std::size_t>(p));
    if (adders.empty()) return false;
    z3::expr_vector alternatives(ctx_);
    for (int a : adders) alternatives.push_back(applicable(a, t));
    parts.push_back(z3::mk_or(alternatives));
    return true;
  });
  parts.push_back(conjunction(rest, t));
  return parts.size() == 1 ? parts[0] : z3::mk_and(parts);
}

z3::expr GroundEncoder::metric(int t) {
  if (!task_.metric) {
    // No metric: the plan length (steps before the end-of-plan marker).
    z3::expr_vector steps(ctx_);
    for (int s = 0; s < t; ++s) steps.push_back(z3::ite(chooses(stutter_index(), s), ctx_.real_val(0), ctx_.real_val(1)));
    return steps.empty() ? ctx_.real_val(0) : z3::sum(steps);
  }
  const z3::expr m = expression(task_.metric->expression, t);
  return task_.metric->minimize ? m : -m;
}

z3::expr GroundEncoder::touches(int a, int p, bool add, int t) {
  // Does action a add (delete) proposition p, under its effect conditions read at t?
  const model::GroundAction& ga = task_.actions[static_cast<std::size_t>(a)];
  z3::expr_vector when(ctx_);
  const auto& direct = add ? ga.effects.add : ga.effects.del;
  if (std::find(direct.begin(), direct.end(), p) != direct.end()) return ctx_.bool_val(true);
  for (const auto& c : ga.conditional_effects) {
    const auto& list = add ? c.effects.add : c.effects.del;
    if (std::find(list.begin(), list.end(), p) != list.end()) when.push_back(conjunction(c.condition, t));
  }
  return z3::mk_or(when);
}

z3::expr GroundEncoder::written(int a, int v, int t) {
  // The value of variable v after action a, read at t.
  const model::GroundAction& ga = task_.actions[static_cast<std::size_t>(a)];
  z3::expr value = variable(v, t);
  auto apply_one = [&](const model::NumericEffect& e, const z3::expr& current) {
    const z3::expr x = expression(e.value, t);
    switch (e.op) {
      case model::NumericOp::Assign: return x;
      case model::NumericOp::Increase: return current + x;
      case model::NumericOp::Decrease: return current - x;
      case model::NumericOp::ScaleUp: return current * x;
      case model::NumericOp::ScaleDown: return current / x;
    }
    return current;
  };
  for (const auto& e : ga.effects.numeric)
    if (e.target == v) value = apply_one(e, value);
  for (const auto& c : ga.conditional_effects)
    for (const auto& e : c.effects.numeric)
      if (e.target == v) value = z3::ite(conjunction(c.condition, t), apply_one(e, value), value);
  return value;
}

z3::expr GroundEncoder::apply(int a, int t) {
  z3::expr_vector parts(ctx_);
  for (std::size_t p = 0; p < task_.propositions.size(); ++p) {
    const int id = static_cast<int>(p);
    const bool adds = std::find(adders_[p].begin(), adders_[p].end(), a) != adders_[p].end();
    const bool dels = std::find(deleters_[p].begin(), deleters_[p].end(), a) != deleters_[p].end();
    z3::expr next = proposition(id, t);
    if (dels) next = !touches(a, id, false, t) && next;
    if (adds) next = touches(a, id, true, t) || next;
    parts.push_back(proposition(id, t + 1) == next);
  }
  for (std::size_t v = 0; v < task_.numeric_variables.size(); ++v) {
    const int id = static_cast<int>(v);
    const bool writes = std::find(writers_[v].begin(), writers_[v].end(), a) != writers_[v].end();
    parts.push_back(variable(id, t + 1) == (writes ? written(a, id, t) : variable(id, t)));
  }
  return z3::mk_and(parts);
}

z3::expr GroundEncoder::transition(int t) {
  const int n = static_cast<int>(task_.actions.size());
  z3::expr_vector parts(ctx_);
  // Exactly one action (or, with stutter, the end-of-plan marker, which then repeats).
  z3::expr_vector options(ctx_);
  for (int a = 0; a < n; ++a) {
    if (auxiliary(a)) parts.push_back(!chooses(a, t));  // no plan step (goal() reads the disjunctions)
    else options.push_back(chooses(a, t));
  }
  if (stutter_) options.push_back(chooses(n, t));
  else parts.push_back(!chooses(n, t));
  parts.push_back(z3::mk_or(options));
  if (options.size() > 1) parts.push_back(z3::atmost(options, 1));
  if (stutter_ && t > 0) parts.push_back(z3::implies(chooses(n, t - 1), chooses(n, t)));
  for (int a = 0; a < n; ++a)
    if (!auxiliary(a)) parts.push_back(z3::implies(chooses(a, t), applicable(a, t)));
  update(t, parts);
  return z3::mk_and(parts);
}

z3::expr GroundEncoder::update(int t) {
  z3::expr_vector parts(ctx_);
  update(t, parts);
  return z3::mk_and(parts);
}

void GroundEncoder::update(int t, z3::expr_vector& parts) {
  auto act_is = [&](int a) { return chooses(a, t); };
  for (std::size_t p = 0; p < task_.propositions.size(); ++p) {
    const int id = static_cast<int>(p);
    z3::expr_vector added(ctx_), deleted(ctx_);
    for (int a : adders_[p]) added.push_back(act_is(a) && touches(a, id, true, t));
    for (int a : deleters_[p]) deleted.push_back(act_is(a) && touches(a, id, false, t));
    parts.push_back(proposition(id, t + 1) == (z3::mk_or(added) || (!z3::mk_or(deleted) && proposition(id, t))));
  }
  // Numeric variables: one implication per writing action (cheaper for the solver than a nested ite over all
  // writers), and the frame when none of them is chosen.
  for (std::size_t v = 0; v < task_.numeric_variables.size(); ++v) {
    const int id = static_cast<int>(v);
    const z3::expr next = variable(id, t + 1);
    z3::expr_vector writers(ctx_);
    for (int a : writers_[v]) {
      parts.push_back(z3::implies(act_is(a), next == written(a, id, t)));
      writers.push_back(act_is(a));
    }
    parts.push_back(writers.empty() ? next == variable(id, t)
                                    : z3::implies(!z3::mk_or(writers), next == variable(id, t)));
  }
}

std::vector<int> GroundEncoder::plan(const z3::model& m, int length) {
  std::vector<int> out;
  for (int t = 0; t < length; ++t) {
    int chosen = -1;
    for (int a = 0; a <= stutter_index() && chosen < 0; ++a)
      if (m.eval(chooses(a, t), true).is_true()) chosen = a;
    if (chosen < 0 || chosen == stutter_index()) break;
    if (!auxiliary(chosen)) out.push_back(chosen);
  }
  return out;
}

}  // namespace auvplan::verify::detail
