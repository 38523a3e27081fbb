#include "planner/relaxation_heuristic.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <tuple>

namespace auvplan::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

using Key = std::tuple<std::vector<std::pair<int, double>>, double, bool>;

// The change of the effect's target as a value in a state (effect_change, below, gives it over bounds).
double change(const CompiledNumericEffect& e, const double* s) {
  const double v = e.value.evaluate(s);
  const double x = s[e.slot];
  switch (e.op) {
    case model::NumericOp::Increase: return v;
    case model::NumericOp::Decrease: return -v;
    case model::NumericOp::Assign: return v - x;
    case model::NumericOp::ScaleUp: return x * (v - 1.0);
    case model::NumericOp::ScaleDown: return x * (1.0 / v - 1.0);
  }
  return 0.0;
}
}  // namespace

Interval effect_change(const CompiledNumericEffect& e, const std::vector<Interval>& b) {
  const Interval v = e.value.evaluate(b.data());
  const Interval& x = b[e.slot];
  const Interval one = Interval::point(1.0);
  switch (e.op) {
    case model::NumericOp::Increase: return v;
    case model::NumericOp::Decrease: return -v;
    case model::NumericOp::Assign: return v - x;
    case model::NumericOp::ScaleUp: return x * (v - one);
    case model::NumericOp::ScaleDown: return x * (one / v - one);
  }
  return Interval::all();
}

RelaxationHeuristic::RelaxationHeuristic(const CompiledTask& task, Kind kind, double cost_offset,
                                         const Interrupt& interrupt)
    : task_(task), kind_(kind), cost_offset_(kind == Kind::Max ? 0.0 : cost_offset) {
  InterruptPoll poll(interrupt, "building the relaxation heuristic");
  facts_ = task.proposition_count();
  const auto& ground = task.ground();
  std::map<Key, int> linear_index;
  // Pseudo-facts of one ground numeric condition (two for an equality), deduplicated by linear form.
  auto numeric_nodes = [&](const model::NumericCondition& gn, const CompiledCondition& cn, std::vector<int>& nodes) {
    const auto lin = difference_form(gn);
    std::vector<std::pair<model::Comparison, double>> parts;  // test comparison, sign of L = sign * (lhs - rhs)
    switch (gn.comparison) {
      case model::Comparison::Less: parts = {{model::Comparison::Less, -1.0}}; break;
      case model::Comparison::LessEqual: parts = {{model::Comparison::LessEqual, -1.0}}; break;
      case model::Comparison::GreaterEqual: parts = {{model::Comparison::GreaterEqual, 1.0}}; break;
      case model::Comparison::Greater: parts = {{model::Comparison::Greater, 1.0}}; break;
      case model::Comparison::Equal:
        parts = {{model::Comparison::GreaterEqual, 1.0}, {model::Comparison::LessEqual, -1.0}};
        break;
    }
    for (const auto& [cmp, sign] : parts) {
      NumericFact f;
      f.test = {cmp, cn.lhs, cn.rhs, cn.tolerance};
      if (lin) {
        f.linear = true;
        f.constant = sign * lin->constant;
        for (const auto& [v, c] : lin->terms) f.terms.emplace_back(task.slot_of(v), sign * c);
        std::sort(f.terms.begin(), f.terms.end());
        const bool strict = cmp == model::Comparison::Less || cmp == model::Comparison::Greater;
        Key key{f.terms, f.constant, strict};
        auto it = linear_index.find(key);
        if (it != linear_index.end()) {
          nodes.push_back(it->second);
          continue;
        }
        linear_index.emplace(std::move(key), facts_ + static_cast<int>(numeric_.size()));
      }
      nodes.push_back(facts_ + static_cast<int>(numeric_.size()));
      numeric_.push_back(std::move(f));
    }
  };
  auto conjunction_nodes = [&](const model::GroundConjunction& g, const CompiledConjunction& c) {
    std::vector<int> nodes(c.positive.begin(), c.positive.end());
    for (std::size_t i = 0; i < c.numeric.size(); ++i) numeric_nodes(g.numeric[i], c.numeric[i], nodes);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
  };
  goal_ = conjunction_nodes(ground.goal, task.goal());
  const auto& bounds = task.bounds();
  for (std::size_t a = 0; a < task.actions().size(); ++a) {
    poll.tick();
    const auto& act = task.actions()[a];
    if (!act.reachable) continue;
    const auto& ga = ground.actions[a];
    const std::vector<int> pre = conjunction_nodes(ga.precondition, act.precondition);
    const double base_lb = act.cost.evaluate(bounds.data()).lo;
    for (std::size_t k = 0; k <= act.conditional.size(); ++k) {
      RelaxedAction r;
      r.action = static_cast<int>(a);
      r.group = static_cast<int>(k);
      r.pre = pre;
      double lb = base_lb;
      if (k > 0) {
        const auto extra = conjunction_nodes(ga.conditional_effects[k - 1].condition, act.conditional[k - 1].condition);
        r.pre.insert(r.pre.end(), extra.begin(), extra.end());
        std::sort(r.pre.begin(), r.pre.end());
        r.pre.erase(std::unique(r.pre.begin(), r.pre.end()), r.pre.end());
        const double c = act.conditional[k - 1].cost.evaluate(bounds.data()).lo;
        lb += std::max(0.0, c);
      }
      if (std::isnan(lb) || (task.cost_model().nonlinear && task.cost_model().touches_nonlinear_metric[a])) lb = 0.0;
      r.cost_lower_bound = std::max(0.0, lb);
      const CompiledEffects& eff = k == 0 ? act.effects : act.conditional[k - 1].effects;
      r.add = eff.add;
      if (!eff.add.empty() || !eff.numeric.empty() || k == 0) actions_.push_back(std::move(r));
    }
  }
  // Achievers of the numeric pseudo-facts.
  for (int ri = 0; ri < static_cast<int>(actions_.size()); ++ri) {
    poll.tick();
    auto& r = actions_[ri];
    const auto& act = task.actions()[r.action];
    const CompiledEffects& eff = r.group == 0 ? act.effects : act.conditional[r.group - 1].effects;
    if (eff.numeric.empty()) continue;
    poll.tick(numeric_.size());  // the loop below visits every numeric pseudo-fact
    for (int n = 0; n < static_cast<int>(numeric_.size()); ++n) {
      const auto& f = numeric_[n];
      Contribution c;
      if (f.linear) {
        Interval total = Interval::point(0.0);
        for (const auto& e : eff.numeric) {
          for (const auto& [slot, w] : f.terms) {
            if (slot != e.slot) continue;
            c.effects.emplace_back(&e, w);
            total = total + Interval::point(w) * effect_change(e, bounds);
          }
        }
        if (c.effects.empty()) continue;
        c.upper = total.is_empty() ? -kInf : (std::isnan(total.hi) ? kInf : total.hi);
        if (!(c.upper > 0.0)) continue;
      } else {
        const auto l = f.test.lhs.slots(), rr = f.test.rhs.slots();
        bool touches = false;
        for (const auto& e : eff.numeric)
          touches = touches || std::binary_search(l.begin(), l.end(), e.slot) ||
                    std::binary_search(rr.begin(), rr.end(), e.slot);
        if (!touches) continue;
      }
      r.numeric.emplace_back(facts_ + n, static_cast<int>(contributions_.size()));
      contributions_.push_back(std::move(c));
    }
  }
  for (auto& f : numeric_) f.ratio = kInf;
  for (const auto& r : actions_) {
    poll.tick();
    for (const auto& [node, ci] : r.numeric) {
      auto& f = numeric_[node - facts_];
      const double up = contributions_[ci].upper;
      f.ratio = std::min(f.ratio, std::isinf(up) ? 0.0 : r.cost_lower_bound / up);
    }
  }
  for (auto& f : numeric_)
    if (std::isinf(f.ratio) || !f.linear) f.ratio = 0.0;
  const std::size_t nodes = static_cast<std::size_t>(facts_) + numeric_.size();
  consumers_.assign(nodes, {});
  for (int ri = 0; ri < static_cast<int>(actions_.size()); ++ri) {
    poll.tick();
    for (int p : actions_[ri].pre) consumers_[p].push_back(ri);
  }
  is_goal_.assign(nodes, 0);
  for (int g : goal_) is_goal_[g] = 1;
  for (auto& c : contributions_) {
    poll.tick();
    c.constant = !c.effects.empty();
    c.value = 0.0;
    for (const auto& [e, w] : c.effects) {
      if ((e->op != model::NumericOp::Increase && e->op != model::NumericOp::Decrease) || !e->value.is_constant()) {
        c.constant = false;
        break;
      }
      const double v = e->value.constant_value();
      c.value += w * (e->op == model::NumericOp::Increase ? v : -v);
    }
  }
  for (auto& r : actions_) {
    poll.tick();
    const auto& act = task.actions()[r.action];
    r.constant_cost = act.cost.is_constant() && (r.group == 0 || act.conditional[r.group - 1].cost.is_constant());
    if (r.constant_cost) {
      r.constant_cost = false;  // state_cost reads it
      r.cost = state_cost(r, nullptr);
      r.constant_cost = true;
    }
  }
  cost_.resize(nodes);
  pos_.assign(nodes, -1);
  gap_.resize(numeric_.size());
  supporter_.resize(nodes);
  support_reps_.resize(nodes);
  seen_.resize(nodes);
  unsatisfied_.resize(actions_.size());
  accumulated_.resize(actions_.size());
  plan_reps_.resize(actions_.size());
}

std::string_view RelaxationHeuristic::name() const {
  switch (kind_) {
    case Kind::Max: return "hmax";
    case Kind::Add: return cost_offset_ > 0.0 ? "hadd1" : "hadd";
    case Kind::RelaxedPlan: return cost_offset_ > 0.0 ? "hmrp1" : "hmrp";
  }
  return "?";
}

double RelaxationHeuristic::state_cost(const RelaxedAction& r, const double* values) const {
  if (kind_ == Kind::Max) return r.cost_lower_bound;
  if (r.constant_cost) return r.cost;
  const auto& act = task_.actions()[r.action];
  auto eval = [values](const CompiledExpression& e) { return e.is_constant() ? e.constant_value() : e.evaluate(values); };
  double c = eval(act.cost);
  if (r.group > 0) c += eval(act.conditional[r.group - 1].cost);
  if (task_.cost_model().nonlinear && task_.cost_model().touches_nonlinear_metric[r.action]) c = 0.0;
  return (std::isnan(c) ? r.cost_lower_bound : std::max(c, r.cost_lower_bound)) + cost_offset_;
}

double RelaxationHeuristic::gap(int node, const double* values) const {
  const auto& f = numeric_[node - facts_];
  if (!f.linear) return 0.0;
  double l = f.constant;
  for (const auto& [slot, w] : f.terms) l += w * values[slot];
  return std::isnan(l) ? 0.0 : std::max(0.0, -l);
}

double RelaxationHeuristic::contribution(const Contribution& c, const double* values) const {
  if (c.constant) return c.value;
  if (c.effects.empty()) return kInf;
  double total = 0.0;
  for (const auto& [e, w] : c.effects) total += w * change(*e, values);
  return total;
}

void RelaxationHeuristic::sift_up(int i) {
  const int node = heap_[i];
  while (i > 0) {
    const int parent = (i - 1) / 2;
    if (!heap_less(node, heap_[parent])) break;
    heap_[i] = heap_[parent];
    pos_[heap_[i]] = i;
    i = parent;
  }
  heap_[i] = node;
  pos_[node] = i;
}

void RelaxationHeuristic::sift_down(int i) {
  const int n = static_cast<int>(heap_.size());
  const int node = heap_[i];
  for (;;) {
    int child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && heap_less(heap_[child + 1], heap_[child])) ++child;
    if (!heap_less(heap_[child], node)) break;
    heap_[i] = heap_[child];
    pos_[heap_[i]] = i;
    i = child;
  }
  heap_[i] = node;
  pos_[node] = i;
}

double RelaxationHeuristic::evaluate(StateView s) {
  plan_marked_ = false;
  const double* values = s.values;
  const int nodes = static_cast<int>(cost_.size());
  for (int n : heap_) pos_[n] = -1;  // left over by the previous evaluation
  heap_.clear();
  auto push = [&](int node, double c, int supporter, double reps) {
    if (c < cost_[node]) {
      cost_[node] = c;
      supporter_[node] = supporter;
      support_reps_[node] = reps;
      if (pos_[node] < 0) {
        heap_.push_back(node);
        pos_[node] = static_cast<int>(heap_.size()) - 1;
      }
      sift_up(pos_[node]);
    }
  };
  for (int n = 0; n < nodes; ++n) {
    cost_[n] = kInf;
    supporter_[n] = -1;
  }
  // The nodes true in s cost 0: queued in increasing order, which is a valid heap.
  for (int w = 0; w < task_.words(); ++w) {
    Word word = s.bits[w];
    while (word) {
      const int p = w * 64 + std::countr_zero(word);
      word &= word - 1;
      if (p >= facts_) break;
      cost_[p] = 0.0;
      pos_[p] = static_cast<int>(heap_.size());
      heap_.push_back(p);
    }
  }
  for (int n = facts_; n < nodes; ++n) {
    if (numeric_[n - facts_].test.holds(values)) {
      cost_[n] = 0.0;
      pos_[n] = static_cast<int>(heap_.size());
      heap_.push_back(n);
    } else {
      gap_[n - facts_] = gap(n, values);
    }
  }
  auto fire = [&](int ri) {
    const auto& r = actions_[ri];
    const double base = accumulated_[ri];
    const double c = state_cost(r, values);
    for (int p : r.add) push(p, base + c, ri, 1.0);
    for (const auto& [node, ci] : r.numeric) {
      if (cost_[node] == 0.0) continue;
      const double d = gap_[node - facts_];
      if (kind_ == Kind::Max) {
        push(node, std::max(base + c, d * numeric_[node - facts_].ratio), ri, 1.0);
      } else {
        const double k = contribution(contributions_[ci], values);
        const double reps = (k > 0.0 && std::isfinite(k)) ? std::max(1.0, std::ceil(d / k - 1e-9)) : 1.0;
        push(node, base + reps * c, ri, reps);
      }
    }
  };
  for (int ri = 0; ri < static_cast<int>(actions_.size()); ++ri) {
    unsatisfied_[ri] = static_cast<int>(actions_[ri].pre.size());
    accumulated_[ri] = 0.0;
  }
  for (int ri = 0; ri < static_cast<int>(actions_.size()); ++ri)
    if (unsatisfied_[ri] == 0) fire(ri);
  int goal_left = static_cast<int>(goal_.size());
  while (goal_left > 0 && !heap_.empty()) {
    const int node = heap_.front();
    const double c = cost_[node];
    pos_[node] = -1;
    heap_.front() = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) sift_down(0);
    if (is_goal_[node]) --goal_left;
    for (int ri : consumers_[node]) {
      accumulated_[ri] = kind_ == Kind::Max ? std::max(accumulated_[ri], c) : accumulated_[ri] + c;
      if (--unsatisfied_[ri] == 0) fire(ri);
    }
  }
  double h = 0.0;
  for (int g : goal_) {
    if (std::isinf(cost_[g])) return kInf;
    h = kind_ == Kind::Max ? std::max(h, cost_[g]) : h + cost_[g];
  }
  if (kind_ == Kind::RelaxedPlan) {
    mark_relaxed_plan();
    h = 0.0;
    for (int ri : plan_) h += plan_reps_[ri] * state_cost(actions_[ri], values);
  }
  return h;
}

void RelaxationHeuristic::mark_relaxed_plan() {
  if (plan_marked_) return;
  plan_marked_ = true;
  for (int n : seen_list_) seen_[n] = false;
  seen_list_.clear();
  for (int ri : plan_) plan_reps_[ri] = 0.0;
  plan_.clear();
  stack_.assign(goal_.begin(), goal_.end());
  for (int g : goal_) {
    seen_[g] = true;
    seen_list_.push_back(g);
  }
  while (!stack_.empty()) {
    const int node = stack_.back();
    stack_.pop_back();
    const int ri = supporter_[node];
    if (ri < 0) continue;
    if (plan_reps_[ri] == 0.0) {
      plan_.push_back(ri);
      for (int p : actions_[ri].pre)
        if (!seen_[p]) {
          seen_[p] = true;
          seen_list_.push_back(p);
          stack_.push_back(p);
        }
    }
    plan_reps_[ri] = std::max(plan_reps_[ri], support_reps_[node]);
  }
  std::sort(plan_.begin(), plan_.end());  // hmrp sums in action order
}

bool RelaxationHeuristic::relaxed_plan_actions(std::vector<int>& out) {
  if (kind_ == Kind::Max) return false;
  mark_relaxed_plan();
  for (int ri : plan_) out.push_back(actions_[ri].action);
  return true;
}

}  // namespace auvplan::planner
