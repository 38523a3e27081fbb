#include "planner/compiled_task.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "model/error.hpp"
#include "planner/reachability.hpp"

namespace auvplan::planner {

bool CompiledCondition::holds(const double* values) const {
  const double l = lhs.evaluate(values), r = rhs.evaluate(values);
  if (tolerance > 0.0 && std::isfinite(l) && std::isfinite(r) &&
      std::abs(l - r) <= tolerance * std::max({1.0, std::abs(l), std::abs(r)})) {
    return comparison == model::Comparison::LessEqual || comparison == model::Comparison::Equal ||
           comparison == model::Comparison::GreaterEqual;  // equal within the tolerance
  }
  switch (comparison) {  // NaN (undefined) compares false everywhere
    case model::Comparison::Less: return l < r;
    case model::Comparison::LessEqual: return l <= r;
    case model::Comparison::Equal: return l == r;
    case model::Comparison::GreaterEqual: return l >= r;
    case model::Comparison::Greater: return l > r;
  }
  return false;
}

bool CompiledConjunction::holds(const Word* bits, const double* values) const {
  for (int p : positive)
    if (!test_bit(bits, p)) return false;
  for (int p : negative)
    if (test_bit(bits, p)) return false;
  for (const auto& n : numeric)
    if (!n.holds(values)) return false;
  return true;
}

CompiledTask::CompiledTask(const model::GroundTask& task, const CompileOptions& options)
    : ground_(&task), cost_model_(analyse_metric(task, options.interrupt)), tolerance_(options.comparison_tolerance) {
  try {
    build(task, options);
  } catch (Interrupted& stopped) {
    stopped.keep(std::move(actions_));
    stopped.keep(std::move(cost_model_));
    throw;
  }
}

void CompiledTask::build(const model::GroundTask& task, const CompileOptions& options) {
  InterruptPoll poll(options.interrupt, "compiling the task");
  propositions_ = static_cast<int>(task.propositions.size());
  words_ = std::max(1, (propositions_ + 63) / 64);
  const int nvars = static_cast<int>(task.numeric_variables.size());
  if (task.initial_values.size() != task.numeric_variables.size())
    throw model::InputError("ground task: initial values do not match the numeric variables");
  slot_of_.assign(nvars, -1);
  for (int v = 0; v < nvars; ++v) {
    if (cost_model_.projected[v]) continue;
    slot_of_[v] = slots_++;
    variable_of_.push_back(v);
  }
  initial_bits_.assign(words_, 0);
  for (int p : task.initial_true) {
    if (p < 0 || p >= propositions_) throw model::InputError("ground task: initial proposition out of range");
    set_bit(initial_bits_.data(), p);
  }
  initial_values_.resize(slots_);
  for (int s = 0; s < slots_; ++s) {
    const auto& v = task.initial_values[variable_of_[s]];
    initial_values_[s] = v ? planner_value(*v) : std::numeric_limits<double>::quiet_NaN();
  }
  actions_.reserve(task.actions.size());
  for (std::size_t a = 0; a < task.actions.size(); ++a) {
    poll.tick();
    const auto& ga = task.actions[a];
    CompiledAction ca;
    ca.precondition = compile(ga.precondition);
    ca.effects = compile(ga.effects);
    ca.cost = CompiledExpression::compile(cost_model_.action_cost[a], slot_of_);
    for (std::size_t k = 0; k < ga.conditional_effects.size(); ++k) {
      CompiledConditionalEffect ce;
      ce.condition = compile(ga.conditional_effects[k].condition);
      ce.effects = compile(ga.conditional_effects[k].effects);
      ce.cost = CompiledExpression::compile(cost_model_.conditional_cost[a][k], slot_of_);
      ca.conditional.push_back(std::move(ce));
    }
    actions_.push_back(std::move(ca));
  }
  goal_ = compile(task.goal);
  // M(s0) over all model variables (projected ones included), for reporting metric values.
  std::vector<int> identity(nvars);
  std::vector<double> all_initial(nvars);
  for (int v = 0; v < nvars; ++v) {
    identity[v] = v;
    all_initial[v] = task.initial_values[v] ? planner_value(*task.initial_values[v]) : std::numeric_limits<double>::quiet_NaN();
  }
  initial_metric_ = CompiledExpression::compile(cost_model_.min_form, identity).evaluate(all_initial.data());
  if (cost_model_.nonlinear) nonlinear_metric_ = CompiledExpression::compile(cost_model_.min_form, slot_of_);
  analyse(options.interrupt);
  build_successor_index(options.interrupt);
}

CompiledConjunction CompiledTask::compile(const model::GroundConjunction& c) const {
  CompiledConjunction r;
  for (int p : c.positive) {
    if (p < 0 || p >= propositions_) throw model::InputError("ground task: proposition out of range");
    r.positive.push_back(p);
  }
  for (int p : c.negative) {
    if (p < 0 || p >= propositions_) throw model::InputError("ground task: proposition out of range");
    r.negative.push_back(p);
  }
  for (const auto& n : c.numeric)
    r.numeric.push_back({n.comparison, CompiledExpression::compile(n.lhs, slot_of_),
                         CompiledExpression::compile(n.rhs, slot_of_), tolerance_});
  return r;
}

CompiledEffects CompiledTask::compile(const model::GroundEffects& e) const {
  CompiledEffects r;
  for (int p : e.add) {
    if (p < 0 || p >= propositions_) throw model::InputError("ground task: proposition out of range");
    r.add.push_back(p);
  }
  for (int p : e.del) {
    if (p < 0 || p >= propositions_) throw model::InputError("ground task: proposition out of range");
    r.del.push_back(p);
  }
  for (const auto& n : e.numeric) {
    if (n.target < 0 || static_cast<std::size_t>(n.target) >= slot_of_.size())
      throw model::InputError("ground task: numeric effect target out of range");
    if (slot_of_[n.target] < 0) continue;  // a projected cost variable: accounted for in the action cost
    r.numeric.push_back({n.op, slot_of_[n.target], CompiledExpression::compile(n.value, slot_of_)});
  }
  return r;
}

void CompiledTask::analyse(const Interrupt& interrupt) {
  const RelaxedReachability r = relaxed_reachability(*this, interrupt);
  InterruptPoll poll(interrupt, "bounding the action costs");
  bounds_ = r.bounds;
  goal_relaxed_reachable_ = r.goal;
  monotone_ = true;
  for (std::size_t a = 0; a < actions_.size(); ++a) {
    poll.tick();
    auto& act = actions_[a];
    act.reachable = r.actions[a];
    double lb = act.cost.evaluate(bounds_.data()).lo;
    if (cost_model_.nonlinear && cost_model_.touches_nonlinear_metric[a]) lb = -Interval::kInf;
    if (std::isnan(lb)) lb = -Interval::kInf;
    bool mono = lb >= 0.0;
    for (const auto& ce : act.conditional) {
      const double c = ce.cost.evaluate(bounds_.data()).lo;
      if (!(c >= 0.0)) {
        mono = false;
        lb += std::isnan(c) ? -Interval::kInf : std::min(0.0, c);
      }
    }
    act.cost_lower_bound = lb;
    if (act.reachable && !mono) monotone_ = false;
  }
}

void CompiledTask::build_successor_index(const Interrupt& interrupt) {
  InterruptPoll poll(interrupt, "indexing the successors");
  std::vector<int> frequency(propositions_, 0);
  for (const auto& a : actions_)
    for (int p : a.precondition.positive) ++frequency[p];
  actions_by_fact_.assign(propositions_, {});
  for (int a = 0; a < static_cast<int>(actions_.size()); ++a) {
    poll.tick();
    if (!actions_[a].reachable) continue;
    const auto& pos = actions_[a].precondition.positive;
    if (pos.empty()) {
      actions_without_positive_.push_back(a);
      continue;
    }
    const int key = *std::min_element(pos.begin(), pos.end(), [&](int x, int y) { return frequency[x] < frequency[y]; });
    actions_by_fact_[key].push_back(a);
  }
}

void CompiledTask::applicable_actions(const Word* bits, const double* values, std::vector<int>& out) const {
  out.clear();
  for (int a : actions_without_positive_)
    if (applicable(a, bits, values)) out.push_back(a);
  for (int w = 0; w < words_; ++w) {
    Word word = bits[w];
    while (word) {
      const int p = w * 64 + std::countr_zero(word);
      word &= word - 1;
      for (int a : actions_by_fact_[p])
        if (applicable(a, bits, values)) out.push_back(a);
    }
  }
}

bool CompiledTask::apply(int action, const Word* bits, const double* values, Word* out_bits, double* out_values,
                         double& cost, ApplyScratch& scratch) const {
  const auto& act = actions_[action];
  scratch.fired.clear();
  for (int k = 0; k < static_cast<int>(act.conditional.size()); ++k)
    if (act.conditional[k].condition.holds(bits, values)) scratch.fired.push_back(k);
  std::copy(bits, bits + words_, out_bits);
  std::copy(values, values + slots_, out_values);
  for (int p : act.effects.del) clear_bit(out_bits, p);
  for (int k : scratch.fired)
    for (int p : act.conditional[k].effects.del) clear_bit(out_bits, p);
  for (int p : act.effects.add) set_bit(out_bits, p);
  for (int k : scratch.fired)
    for (int p : act.conditional[k].effects.add) set_bit(out_bits, p);
  scratch.updates.clear();
  auto numeric = [&](const CompiledEffects& e) {
    for (const auto& n : e.numeric) {
      const double v = n.value.evaluate(values);
      const double old = values[n.slot];
      double r = 0.0;
      switch (n.op) {
        case model::NumericOp::Assign: r = v; break;
        case model::NumericOp::Increase: r = old + v; break;
        case model::NumericOp::Decrease: r = old - v; break;
        case model::NumericOp::ScaleUp: r = old * v; break;
        case model::NumericOp::ScaleDown: r = old / v; break;
      }
      if (!std::isfinite(r)) return false;
      scratch.updates.emplace_back(n.slot, r == 0.0 ? 0.0 : r);  // no -0.0: equal states hash equal
    }
    return true;
  };
  if (!numeric(act.effects)) return false;
  for (int k : scratch.fired)
    if (!numeric(act.conditional[k].effects)) return false;
  for (const auto& [slot, v] : scratch.updates) out_values[slot] = v;
  cost = act.cost.evaluate(values);
  for (int k : scratch.fired) cost += act.conditional[k].cost.evaluate(values);
  if (cost_model_.nonlinear && cost_model_.touches_nonlinear_metric[action])
    cost += nonlinear_metric_.evaluate(out_values) - nonlinear_metric_.evaluate(values);
  return std::isfinite(cost);
}

double CompiledTask::metric_value(double g) const {
  if (!cost_model_.has_metric) return g;
  const double m = initial_metric_ + g;
  return cost_model_.minimize ? m : -m;
}

}  // namespace auvplan::planner
