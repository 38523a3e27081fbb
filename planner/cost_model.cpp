#include "planner/cost_model.hpp"

#include <cstdio>
#include <set>

#include "planner/compiled_expression.hpp"

namespace auvplan::planner {

using model::ArithmeticOp;
using model::GroundExpression;
using model::NumericOp;

namespace {

GroundExpression constant(double v) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Constant;
  // Number has no double constructor; costs built here are only evaluated in double, so go through the
  // round-trip text of the double.
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  e.constant = model::Number::parse(text);
  return e;
}

GroundExpression number(const model::Number& n) {
  GroundExpression e;
  e.constant = n;
  return e;
}

GroundExpression variable(int v) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Variable;
  e.variable = v;
  return e;
}

GroundExpression arith(ArithmeticOp op, std::vector<GroundExpression> operands) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Arithmetic;
  e.op = op;
  e.operands = std::move(operands);
  return e;
}

void collect_reads(const GroundExpression& e, std::set<int>& out) {
  if (e.kind == GroundExpression::Kind::Variable) out.insert(e.variable);
  for (const auto& o : e.operands) collect_reads(o, out);
}

void collect_reads(const model::GroundConjunction& c, std::set<int>& out) {
  for (const auto& n : c.numeric) {
    collect_reads(n.lhs, out);
    collect_reads(n.rhs, out);
  }
}

void collect_reads(const model::GroundEffects& e, std::set<int>& out) {
  for (const auto& n : e.numeric) collect_reads(n.value, out);
}

// coef * (change of variable v caused by effect n), as an expression of the state before the action.
GroundExpression change(const model::NumericEffect& n, double coef) {
  GroundExpression v = variable(n.target);
  GroundExpression d;
  switch (n.op) {
    case NumericOp::Increase: d = n.value; break;
    case NumericOp::Decrease: d = arith(ArithmeticOp::Negate, {n.value}); break;
    case NumericOp::Assign: d = arith(ArithmeticOp::Subtract, {n.value, v}); break;
    case NumericOp::ScaleUp: d = arith(ArithmeticOp::Subtract, {arith(ArithmeticOp::Multiply, {v, n.value}), v}); break;
    case NumericOp::ScaleDown: d = arith(ArithmeticOp::Subtract, {arith(ArithmeticOp::Divide, {v, n.value}), v}); break;
  }
  if (coef == 1.0) return d;
  return arith(ArithmeticOp::Multiply, {constant(coef), d});
}

GroundExpression sum(std::vector<GroundExpression> terms) {
  if (terms.empty()) return constant(0.0);
  if (terms.size() == 1) return std::move(terms[0]);
  return arith(ArithmeticOp::Add, std::move(terms));
}

GroundExpression effects_cost(const model::GroundEffects& e, const std::optional<LinearForm>& lin) {
  std::vector<GroundExpression> terms;
  for (const auto& n : e.numeric) {
    const double c = lin->coefficient(n.target);
    if (c != 0.0) terms.push_back(change(n, c));
  }
  return sum(std::move(terms));
}

}  // namespace

namespace {
void analyse(const model::GroundTask& task, InterruptPoll& poll, CostModel& m);
}  // namespace

CostModel analyse_metric(const model::GroundTask& task, const Interrupt& interrupt) {
  InterruptPoll poll(interrupt, "analysing the metric");
  CostModel m;
  try {
    analyse(task, poll, m);
  } catch (Interrupted& stopped) {
    stopped.keep(std::move(m));  // not freed on the way out (interrupt.hpp)
    throw;
  }
  return m;
}

namespace {
// Fills m (analyse_metric's, so that an interrupted analysis hands it over).
void analyse(const model::GroundTask& task, InterruptPoll& poll, CostModel& m) {
  const std::size_t nvars = task.numeric_variables.size();
  const std::size_t nact = task.actions.size();
  m.projected.assign(nvars, false);
  m.touches_nonlinear_metric.assign(nact, false);
  m.conditional_cost.resize(nact);
  if (!task.metric) {
    m.min_form = constant(0.0);
    // Plan length: the grounder's auxiliary goal actions are no plan steps and cost nothing.
    for (std::size_t a = 0; a < nact; ++a) {
      poll.tick();
      m.action_cost.push_back(number(model::Number::from_integer(task.actions[a].auxiliary ? 0 : 1)));
      m.conditional_cost[a].assign(task.actions[a].conditional_effects.size(), constant(0.0));
    }
    return;
  }
  m.has_metric = true;
  m.minimize = task.metric->minimize;
  m.min_form = m.minimize ? task.metric->expression : arith(ArithmeticOp::Negate, {task.metric->expression});
  const auto lin = linear_form(m.min_form);
  if (!lin) {
    m.nonlinear = true;
    std::set<int> metric_vars;
    collect_reads(m.min_form, metric_vars);
    for (std::size_t a = 0; a < nact; ++a) {
      poll.tick();
      const auto& act = task.actions[a];
      auto touches = [&](const model::GroundEffects& e) {
        for (const auto& n : e.numeric)
          if (metric_vars.count(n.target)) return true;
        return false;
      };
      bool t = touches(act.effects);
      for (const auto& ce : act.conditional_effects) t = t || touches(ce.effects);
      m.touches_nonlinear_metric[a] = t;
      m.action_cost.push_back(constant(0.0));
      m.conditional_cost[a].assign(act.conditional_effects.size(), constant(0.0));
    }
    return;
  }
  // Cost variables: in M, defined initially, read nowhere, changed only by increase / decrease.
  std::set<int> read;
  collect_reads(task.goal, read);
  for (const auto& act : task.actions) {
    poll.tick();
    collect_reads(act.precondition, read);
    collect_reads(act.effects, read);
    for (const auto& ce : act.conditional_effects) {
      collect_reads(ce.condition, read);
      collect_reads(ce.effects, read);
    }
  }
  for (const auto& [v, c] : lin->terms) {
    if (v < 0 || static_cast<std::size_t>(v) >= nvars) continue;
    if (read.count(v) || !task.initial_values[v]) continue;
    m.projected[v] = true;
  }
  auto only_increase = [&](const model::GroundEffects& e) {
    for (const auto& n : e.numeric)
      if (m.projected[n.target] && n.op != NumericOp::Increase && n.op != NumericOp::Decrease)
        m.projected[n.target] = false;
  };
  for (const auto& act : task.actions) {
    poll.tick();
    only_increase(act.effects);
    for (const auto& ce : act.conditional_effects) only_increase(ce.effects);
  }
  for (std::size_t a = 0; a < nact; ++a) {
    poll.tick();
    const auto& act = task.actions[a];
    m.action_cost.push_back(effects_cost(act.effects, lin));
    for (const auto& ce : act.conditional_effects) m.conditional_cost[a].push_back(effects_cost(ce.effects, lin));
  }
}
}  // namespace

}  // namespace auvplan::planner
