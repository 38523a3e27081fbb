#include "planner/operator_counting.hpp"

#include <glpk.h>

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "planner/application_bounds.hpp"
#include "planner/producer_contexts.hpp"
#include "planner/relaxation_heuristic.hpp"

namespace auvplan::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// NaN ends (undefined arithmetic) become the whole line.
Interval widen_nan(Interval i) {
  if (i.is_empty()) return i;
  if (std::isnan(i.lo)) i.lo = -kInf;
  if (std::isnan(i.hi)) i.hi = kInf;
  return i;
}

// The change of slot `slot` by one application of the action: the unconditional effects plus any subset of the
// conditional ones. Empty optional: the action does not touch the slot.
std::optional<Interval> slot_change(const CompiledAction& a, int slot, const std::vector<Interval>& b) {
  auto effects_change = [&](const CompiledEffects& e) -> std::optional<Interval> {
    std::optional<Interval> total;
    int assigns = 0, others = 0;
    for (const auto& n : e.numeric) {
      if (n.slot != slot) continue;
      (n.op == model::NumericOp::Assign ? assigns : others) += 1;
      const Interval c = widen_nan(effect_change(n, b));
      total = total ? *total + c : c;
    }
    if (assigns > 1 || (assigns == 1 && others > 0)) total = Interval::all();  // order-dependent: anything
    return total;
  };
  std::optional<Interval> total = effects_change(a.effects);
  for (const auto& ce : a.conditional) {
    const auto c = effects_change(ce.effects);
    if (!c) continue;
    const Interval maybe = c->hull(Interval::point(0.0));
    total = total ? *total + maybe : maybe;
  }
  return total;
}

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// [lo, hi] of the change of proposition p (0/1) by the action; nullopt if the action never touches p.
std::optional<std::pair<int, int>> proposition_change(const CompiledAction& a, int p) {
  const bool add = contains(a.effects.add, p), del = contains(a.effects.del, p);
  bool cond_add = false, cond_del = false;
  for (const auto& ce : a.conditional) {
    cond_add = cond_add || contains(ce.effects.add, p);
    cond_del = cond_del || contains(ce.effects.del, p);
  }
  if (!add && !del && !cond_add && !cond_del) return std::nullopt;
  std::vector<int> before;
  if (contains(a.precondition.positive, p)) {
    before = {1};
  } else if (contains(a.precondition.negative, p)) {
    before = {0};
  } else {
    before = {0, 1};
  }
  int lo = 2, hi = -2;
  for (int b : before) {
    std::vector<int> after;
    if (add) {
      after = {1};  // deletes come first, adds win
    } else {
      if (cond_add) after.push_back(1);
      if (del) {
        after.push_back(0);
      } else {
        after.push_back(b);
        if (cond_del) after.push_back(0);
      }
    }
    for (int x : after) {
      lo = std::min(lo, x - b);
      hi = std::max(hi, x - b);
    }
  }
  return std::pair{lo, hi};
}

}  // namespace

struct OperatorCountingHeuristic::Impl {
  // One LP row: sum coef * x (sense GE or LE) against a right-hand side that depends on the state.
  struct Row {
    // Flow: sum_s y(s, t) - x_t <= 0 for producer t; Supply: sum_s y(s, before) <= [p holds] (producer_contexts.hpp).
    enum class Kind { PropositionLower, PropositionUpper, NumericLower, NumericUpper, Goal, GoalRounded, Flow, Supply };
    Kind kind = Kind::Goal;
    int index = 0;       // proposition, slot, or goal form
    double bound = 0.0;  // target of the final value (Proposition*/Numeric*), or lambda (GoalRounded: the row is
                         // sum ceil(lambda k_a) x_a >= ceil(lambda gap); lambda 0 disables it)
    std::vector<std::pair<int, double>> coefficients;  // (column, coefficient)
  };
  struct GoalForm {
    std::vector<std::pair<int, double>> terms;  // (slot, w)
    double constant = 0.0;
  };

  const CompiledTask& task;
  RelaxationHeuristic hmax;
  bool enabled = true;
  std::vector<int> column_action;  // column (0-based) -> action
  // Column -> index into context_bounds (a consumer counted after one producer), -1: the action wherever it applies.
  std::vector<int> column_context;
  std::vector<std::vector<Interval>> context_bounds;
  std::vector<double> column_cost;  // static objective coefficient per column
  std::vector<GoalForm> goals;
  std::vector<Row> rows;
  glp_prob* lp = nullptr;
  glp_smcp parm{};
  std::function<double()> seconds_left;  // set_time_left
  // State-dependent tightening: a slot that no action decreases (increases) stays >= (<=) its value in s in every
  // state reachable from s, so costs and goal-row coefficients that read it are re-bounded per state.
  std::vector<Interval> bounds;      // tightened_bounds()
  std::vector<int> rising, falling;  // slots never decreased / never increased
  struct DynamicColumn {
    int column;
    int action;
    double static_cost;
  };
  std::vector<DynamicColumn> dynamic_columns;
  struct DynamicGoal {
    int goal;
    int row, rounded_row;                       // LP rows (0-based); rounded_row -1 if none
    std::vector<std::pair<int, int>> touching;  // (action, column)
  };
  std::vector<DynamicGoal> dynamic_goals;
  std::vector<Interval> state_bounds;
  std::vector<double> rhs, duals, reduced;
  std::vector<double> cost_now;  // current objective coefficients
  std::uint64_t lp_solves = 0, dual_prunes = 0;
  std::vector<int> index_buffer;
  std::vector<double> value_buffer;

  // Where each action applies (application_bounds.hpp): its cost and its changes of the numeric variables are
  // bounded over those values instead of the relaxed bounds of all reachable states. Empty: not used.
  ApplicationBounds applies;
  std::vector<double> cost_floor;  // per action: a lower bound of its cost wherever it applies, >= 0
  std::vector<Interval> scratch;   // bounds_at's result

  ProducerContexts splits;  // consumers counted per producer group

  Impl(const CompiledTask& t, const Interrupt& interrupt, bool use_application_bounds, bool use_producer_contexts)
      : task(t), hmax(t, RelaxationHeuristic::Kind::Max, 0.0, interrupt) {
    enabled = task.monotone_cost();
    if (enabled && use_application_bounds) applies = application_bounds(task, interrupt);
    if (enabled && use_producer_contexts) splits = producer_contexts(task, applies, interrupt);
    InterruptPoll poll(interrupt, "building the operator-counting LP");
    build(poll);
  }

  // `base` narrowed to the values where action a applies: sound wherever `base` is (both contain every state in
  // which a applies). Returns `base` itself when there is nothing to narrow.
  const std::vector<Interval>& bounds_at(int a, const std::vector<Interval>& base) {
    if (applies.empty() || applies.per_action[a].empty()) return base;
    scratch = applies.for_action(a, base);
    return scratch;
  }

  // `base` narrowed to the state column j counts its action in (its producer's context, or where it applies).
  const std::vector<Interval>& bounds_of(int j, const std::vector<Interval>& base) {
    const int ctx = column_context.empty() ? -1 : column_context[j];
    if (ctx < 0) return bounds_at(column_action[j], base);
    scratch = base;
    for (std::size_t v = 0; v < scratch.size(); ++v) {
      const Interval& c = context_bounds[ctx][v];
      const Interval m{std::max(scratch[v].lo, c.lo), std::min(scratch[v].hi, c.hi)};
      if (!m.is_empty() && !c.is_empty()) scratch[v] = m;
    }
    return scratch;
  }

  // A lower bound of action a's cost in every state where it applies, from the bounds b.
  double cost_bound(int a, const std::vector<Interval>& b) const {
    const auto& act = task.actions()[a];
    double lb = act.cost.evaluate(b.data()).lo;
    for (const auto& ce : act.conditional) {
      const double c = ce.cost.evaluate(b.data()).lo;
      if (!(c >= 0.0)) lb += std::isnan(c) ? -kInf : std::min(0.0, c);
    }
    return std::isnan(lb) ? -kInf : lb;
  }
  ~Impl() {
    if (lp) glp_delete_prob(lp);
  }

  // Bounds of every slot in every reachable state: the relaxed bounds, tightened by the preconditions of the actions
  // that change the slot (the value after such an action is within what its precondition allows plus its change).
  std::vector<Interval> tightened_bounds(InterruptPoll& poll) const {
    std::vector<Interval> b = task.bounds();
    const auto& ground = task.ground();
    for (int slot = 0; slot < task.slots(); ++slot) {
      if (b[slot].is_empty()) continue;
      const double init = task.initial_values()[slot];
      double hi = std::isnan(init) ? -kInf : init, lo = std::isnan(init) ? kInf : init;
      for (std::size_t ai = 0; ai < task.actions().size(); ++ai) {
        poll.tick();
        const auto& a = task.actions()[ai];
        if (!a.reachable) continue;
        const auto c = slot_change(a, slot, b);
        if (!c) continue;
        // The slot's range before the action, as its linear numeric preconditions restrict it (and where it applies).
        Interval before = b[slot];
        if (!applies.empty() && !applies.per_action[ai].empty()) {
          const Interval& at = applies.per_action[ai][slot];
          if (!at.is_empty() && std::max(before.lo, at.lo) <= std::min(before.hi, at.hi))
            before = {std::max(before.lo, at.lo), std::min(before.hi, at.hi)};
        }
        const auto& pre = ground.actions[ai].precondition.numeric;
        for (const auto& n : pre) {
          const auto lin = difference_form(n);
          if (!lin) continue;
          for (double sign : implied_signs(n.comparison)) {
            // sign * (constant + sum c x) >= 0, solved for the slot's variable: w * v >= -rest.
            double w = 0.0;
            Interval rest = Interval::point(sign * lin->constant);
            bool ok = true;
            for (const auto& [var, coef] : lin->terms) {
              const int s = task.slot_of(var);
              if (s < 0) {
                ok = false;
                break;
              }
              if (s == slot) {
                w = sign * coef;
              } else {
                rest = rest + Interval::point(sign * coef) * b[s];
              }
            }
            if (!ok || w == 0.0 || rest.is_empty()) continue;
            if (w > 0.0) {
              before.lo = std::max(before.lo, -rest.hi / w);  // v >= -rest / w
            } else {
              before.hi = std::min(before.hi, rest.hi / -w);  // v <= rest / -w
            }
          }
        }
        // The value after the action.
        Interval after;
        bool reads_self = false;
        for (const auto& n : a.effects.numeric)
          if (n.slot == slot) {
            const auto s = n.value.slots();
            reads_self = reads_self || n.op == model::NumericOp::ScaleUp || n.op == model::NumericOp::ScaleDown ||
                         std::binary_search(s.begin(), s.end(), slot);
            if (n.op == model::NumericOp::Assign) after = widen_nan(n.value.evaluate(b.data()));
          }
        const bool assigns = !after.is_empty();
        if (!a.conditional.empty() || reads_self || before.is_empty()) {
          after = b[slot];  // no better than the relaxed bounds
        } else if (!assigns) {
          after = before + *c;
        }
        hi = std::max(hi, after.hi);
        lo = std::min(lo, after.lo);
      }
      b[slot].hi = std::min(b[slot].hi, hi);
      b[slot].lo = std::max(b[slot].lo, lo);
      if (b[slot].is_empty()) b[slot] = task.bounds()[slot];  // numerical corner case: keep the sound original
    }
    return b;
  }

  bool is_monotone(int slot) const {
    return std::binary_search(rising.begin(), rising.end(), slot) ||
           std::binary_search(falling.begin(), falling.end(), slot);
  }

  // The largest change of the goal form by action a over the bounds b; false if a touches none of its slots.
  bool goal_change(int a, const GoalForm& g, const std::vector<Interval>& b, double& hi) const {
    Interval total = Interval::point(0.0);
    bool touches = false;
    for (const auto& [s, w] : g.terms)
      if (const auto c = slot_change(task.actions()[a], s, b)) {
        touches = true;
        total = widen_nan(total + Interval::point(w) * *c);
      }
    hi = total.is_empty() ? 0.0 : total.hi;
    return touches;
  }

  // Whether the change of the goal form by a depends on a monotone slot (its effect values read one, or the target
  // itself is one and the effect is not a plain increase / decrease).
  bool reads_monotone(int a, const GoalForm& g) const {
    const auto& act = task.actions()[a];
    auto scan = [&](const CompiledEffects& e) {
      for (const auto& n : e.numeric) {
        bool in_goal = false;
        for (const auto& [s, w] : g.terms) in_goal = in_goal || s == n.slot;
        if (!in_goal) continue;
        for (int s : n.value.slots())
          if (is_monotone(s)) return true;
        if (n.op != model::NumericOp::Increase && n.op != model::NumericOp::Decrease && is_monotone(n.slot))
          return true;
      }
      return false;
    };
    if (scan(act.effects)) return true;
    for (const auto& ce : act.conditional)
      if (scan(ce.effects)) return true;
    return false;
  }

  // Copies the buffers (1-based, GLPK's layout) into the row's coefficient list.
  void set_coefficients(int row) {
    auto& c = rows[row].coefficients;
    c.clear();
    for (std::size_t k = 1; k < index_buffer.size(); ++k) c.emplace_back(index_buffer[k] - 1, value_buffer[k]);
  }

  // Re-bounds the dynamic columns' costs and goal rows for the state.
  void tighten(const double* values) {
    if (dynamic_columns.empty() && dynamic_goals.empty()) return;
    state_bounds = bounds;
    for (int s : rising)
      if (!std::isnan(values[s])) state_bounds[s].lo = std::max(state_bounds[s].lo, values[s]);
    for (int s : falling)
      if (!std::isnan(values[s])) state_bounds[s].hi = std::min(state_bounds[s].hi, values[s]);
    for (int s = 0; s < task.slots(); ++s)
      if (state_bounds[s].is_empty()) state_bounds[s] = bounds[s];  // cannot happen for reachable states
    for (const auto& d : dynamic_columns) {
      const double lb = cost_bound(d.action, bounds_of(d.column, state_bounds));
      cost_now[d.column] = std::max(d.static_cost, lb);
      glp_set_obj_coef(lp, d.column + 1, cost_now[d.column]);
    }
    for (const auto& d : dynamic_goals) {
      index_buffer.assign(1, 0);
      value_buffer.assign(1, 0.0);
      double kmax = 0.0;
      std::vector<std::pair<int, double>> k;
      for (const auto& [a, j] : d.touching) {
        double hi = 0.0;
        goal_change(a, goals[d.goal], bounds_of(j, state_bounds), hi);
        if (!std::isfinite(hi)) hi = 0.0;  // cannot happen: finite over the looser global bounds
        k.emplace_back(j, hi);
        kmax = std::max(kmax, hi);
      }
      for (const auto& [j, c] : k) {
        if (c == 0.0) continue;
        index_buffer.push_back(j + 1);
        value_buffer.push_back(c);
      }
      glp_set_mat_row(lp, d.row + 1, static_cast<int>(index_buffer.size()) - 1, index_buffer.data(),
                      value_buffer.data());
      set_coefficients(d.row);
      if (d.rounded_row < 0) continue;
      index_buffer.assign(1, 0);
      value_buffer.assign(1, 0.0);
      for (const auto& [j, c] : k) {
        const double rounded = kmax > 0.0 ? std::ceil(c / kmax) : 0.0;
        if (rounded == 0.0) continue;
        index_buffer.push_back(j + 1);
        value_buffer.push_back(rounded);
      }
      glp_set_mat_row(lp, d.rounded_row + 1, static_cast<int>(index_buffer.size()) - 1, index_buffer.data(),
                      value_buffer.data());
      set_coefficients(d.rounded_row);
      rows[d.rounded_row].bound = kmax > 0.0 ? 1.0 / kmax : 0.0;
    }
  }

  double static_cost(int a) const { return cost_floor[a]; }

  // The static cost of every action: its cost lower bound over the relaxed bounds, or over where it applies.
  void bound_costs(const std::vector<Interval>& b, InterruptPoll& poll) {
    const auto& actions = task.actions();
    cost_floor.assign(actions.size(), 0.0);
    for (int a = 0; a < static_cast<int>(actions.size()); ++a) {
      poll.tick();
      const double relaxed = actions[a].cost_lower_bound;
      double lb = std::isfinite(relaxed) ? std::max(0.0, relaxed) : 0.0;
      const bool nonlinear = task.cost_model().nonlinear && task.cost_model().touches_nonlinear_metric[a];
      if (std::isfinite(relaxed) && !nonlinear && !applies.empty() && !applies.per_action[a].empty()) {
        const double at = cost_bound(a, applies.for_action(a, b));
        if (std::isfinite(at)) lb = std::max(lb, at);
      }
      cost_floor[a] = lb;
    }
  }

  // Columns with the same coefficients in every row and static costs: only the cheapest matters to the LP optimum.
  template <class DynamicCost>
  void merge_dominated_columns(const DynamicCost& dynamic_cost, InterruptPoll& poll) {
    const int n = static_cast<int>(column_action.size());
    std::vector<std::vector<std::pair<int, double>>> signature(n);
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      poll.tick(rows[i].coefficients.size() + 1);
      for (const auto& [j, c] : rows[i].coefficients) signature[j].emplace_back(i, c);
    }
    std::vector<bool> fixed(n, false);  // coefficients or cost vary per state
    for (const auto& d : dynamic_goals)
      for (const auto& [a, j] : d.touching) fixed[j] = true;
    for (int j = 0; j < n; ++j) fixed[j] = fixed[j] || dynamic_cost(column_action[j]);
    // A consumer's columns differ in their flow rows; merging the producers' columns is sound (identical rows).
    std::map<std::vector<std::pair<int, double>>, int> best;  // signature -> kept column
    std::vector<int> keep_for(n, -1);
    for (int j = 0; j < n; ++j) {
      poll.tick();
      if (fixed[j]) continue;
      auto [it, inserted] = best.emplace(signature[j], j);
      if (!inserted && column_cost[j] < column_cost[it->second]) it->second = j;
    }
    std::vector<int> renumber(n, -1), kept, kept_context;
    std::vector<double> kept_cost;
    for (int j = 0; j < n; ++j) {
      if (!fixed[j] && best.at(signature[j]) != j) continue;
      renumber[j] = static_cast<int>(kept.size());
      kept.push_back(column_action[j]);
      kept_context.push_back(column_context[j]);
      kept_cost.push_back(column_cost[j]);
    }
    column_context = std::move(kept_context);
    column_cost = std::move(kept_cost);
    for (auto& r : rows) {
      poll.tick(r.coefficients.size() + 1);
      std::vector<std::pair<int, double>> c;
      for (const auto& [j, v] : r.coefficients)
        if (renumber[j] >= 0) c.emplace_back(renumber[j], v);
      r.coefficients = std::move(c);
    }
    for (auto& d : dynamic_goals)
      for (auto& [a, j] : d.touching) j = renumber[j];
    column_action = std::move(kept);
  }

  // Counts each split consumer per producer (producer_contexts.hpp): its column becomes y(s, before), and each
  // producer t gets a column y(s, t) with the row coefficients of s bounded over t's context, under the flow rows
  // sum_s y(s, t) <= x_t (all of t's columns) and the supply row sum_s y(s, before) <= [p holds].
  template <class Column>
  void split_consumers(const std::vector<Interval>& b, Column& column, InterruptPoll& poll) {
    column_context.assign(column_action.size(), -1);
    if (splits.empty()) return;
    for (const auto& sp : splits.splits) {
      column(sp.action);
      for (int g : sp.groups)
        for (int t : splits.groups[g].producers) column(t);
    }
    column_context.resize(column_action.size(), -1);
    // The rows of each column before the split.
    std::vector<std::vector<std::pair<int, double>>> entries(column_action.size());
    for (int i = 0; i < static_cast<int>(rows.size()); ++i)
      for (const auto& [j, c] : rows[i].coefficients) entries[j].emplace_back(i, c);
    std::map<int, int> flow_row;    // producer group -> row
    std::map<int, int> supply_row;  // p -> row
    auto row_for = [&](auto& index, const auto& key, Row::Kind kind, int p) {
      auto [it, inserted] = index.emplace(key, static_cast<int>(rows.size()));
      if (inserted) rows.push_back(Row{kind, p, 0.0, {}});
      return it->second;
    };
    const auto& actions = task.actions();
    for (const auto& sp : splits.splits) {
      const int s = sp.action, base = column(s);
      rows[row_for(supply_row, sp.proposition, Row::Kind::Supply, sp.proposition)].coefficients.emplace_back(base, 1.0);
      for (std::size_t k = 0; k < sp.groups.size(); ++k) {
        poll.tick(entries[base].size() + 1);
        const int ctx = static_cast<int>(context_bounds.size());
        context_bounds.push_back(sp.bounds[k]);
        const int j = static_cast<int>(column_action.size());
        column_action.push_back(s);
        column_context.push_back(ctx);
        const std::vector<Interval> at = bounds_of(j, b);
        for (const auto& [i, c] : entries[base]) {
          const Row& r = rows[i];
          double v = c;
          if (r.kind == Row::Kind::NumericLower || r.kind == Row::Kind::NumericUpper) {
            if (const auto ch = slot_change(actions[s], r.index, at)) {
              const double e = r.kind == Row::Kind::NumericLower ? ch->hi : ch->lo;
              if (std::isfinite(e)) v = e;
            }
          } else if (r.kind == Row::Kind::Goal || r.kind == Row::Kind::GoalRounded) {
            double hi = 0.0;
            goal_change(s, goals[r.index], at, hi);
            if (std::isfinite(hi)) v = r.kind == Row::Kind::Goal ? hi : std::min(c, std::ceil(hi * r.bound));
          }
          if (v != 0.0) rows[i].coefficients.emplace_back(j, v);
        }
        for (auto& d : dynamic_goals)
          for (std::size_t x = 0, m = d.touching.size(); x < m; ++x)
            if (d.touching[x].second == base) d.touching.emplace_back(s, j);
        const int f = row_for(flow_row, sp.groups[k], Row::Kind::Flow, sp.proposition);
        rows[f].coefficients.emplace_back(j, 1.0);
      }
    }
    // Each flow row takes all the columns of its group's producers with -1.
    std::vector<std::vector<int>> columns_of(actions.size());
    for (int j = 0; j < static_cast<int>(column_action.size()); ++j) columns_of[column_action[j]].push_back(j);
    for (const auto& [g, i] : flow_row)
      for (int t : splits.groups[g].producers)
        for (int j : columns_of[t]) rows[i].coefficients.emplace_back(j, -1.0);
  }

  // Polls before the GLPK problem is created (so that nothing is left to free when it throws), not after.
  void build(InterruptPoll& poll) {
    if (!enabled) return;
    const auto& actions = task.actions();
    const auto& ground = task.ground();
    std::vector<int> column_of(actions.size(), -1);
    auto column = [&](int a) {
      if (column_of[a] < 0) {
        column_of[a] = static_cast<int>(column_action.size());
        column_action.push_back(a);
      }
      return column_of[a];
    };
    // Propositions that some action changes.
    std::vector<int> goal_value(task.proposition_count(), -1);  // -1 free, 1 must be true, 0 must be false
    for (int p : task.goal().positive) goal_value[p] = 1;
    for (int p : task.goal().negative) goal_value[p] = 0;
    std::vector<std::vector<std::pair<int, std::pair<int, int>>>> prop_changes(task.proposition_count());
    for (int a = 0; a < static_cast<int>(actions.size()); ++a) {
      poll.tick();
      if (!actions[a].reachable) continue;
      std::vector<int> touched = actions[a].effects.add;
      touched.insert(touched.end(), actions[a].effects.del.begin(), actions[a].effects.del.end());
      for (const auto& ce : actions[a].conditional) {
        touched.insert(touched.end(), ce.effects.add.begin(), ce.effects.add.end());
        touched.insert(touched.end(), ce.effects.del.begin(), ce.effects.del.end());
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for (int p : touched)
        if (const auto c = proposition_change(actions[a], p)) prop_changes[p].emplace_back(a, *c);
    }
    for (int p = 0; p < task.proposition_count(); ++p) {
      poll.tick(prop_changes[p].size() + 1);
      const auto& ch = prop_changes[p];
      // Final value >= target: s(p) + sum hi x >= target (0, or 1 for a goal).
      const int target_lo = goal_value[p] == 1 ? 1 : 0;
      const bool lower_useful =
          target_lo == 1 || std::any_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.second < 0; });
      if (lower_useful) {
        Row r{Row::Kind::PropositionLower, p, static_cast<double>(target_lo), {}};
        for (const auto& [a, c] : ch)
          if (c.second != 0) r.coefficients.emplace_back(column(a), c.second);
        rows.push_back(std::move(r));
      }
      // Final value <= target: s(p) + sum lo x <= target (1, or 0 for a negative goal).
      const int target_hi = goal_value[p] == 0 ? 0 : 1;
      const bool upper_useful =
          target_hi == 0 || std::any_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.first > 0; });
      if (upper_useful) {
        Row r{Row::Kind::PropositionUpper, p, static_cast<double>(target_hi), {}};
        for (const auto& [a, c] : ch)
          if (c.first != 0) r.coefficients.emplace_back(column(a), c.first);
        rows.push_back(std::move(r));
      }
    }
    // Numeric variables.
    const std::vector<Interval> b = tightened_bounds(poll);
    bound_costs(b, poll);
    std::vector<std::vector<std::pair<int, Interval>>> slot_changes(task.slots());
    for (int a = 0; a < static_cast<int>(actions.size()); ++a) {
      poll.tick();
      if (!actions[a].reachable) continue;
      std::vector<int> touched;
      for (const auto& n : actions[a].effects.numeric) touched.push_back(n.slot);
      for (const auto& ce : actions[a].conditional)
        for (const auto& n : ce.effects.numeric) touched.push_back(n.slot);
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for (int s : touched)
        if (const auto c = slot_change(actions[a], s, bounds_at(a, b))) slot_changes[s].emplace_back(a, *c);
    }
    bounds = b;
    for (int s = 0; s < task.slots(); ++s) {
      if (b[s].is_empty()) continue;
      const auto& ch = slot_changes[s];
      if (ch.empty()) continue;
      if (std::all_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.lo >= 0.0; })) rising.push_back(s);
      if (std::all_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.hi <= 0.0; })) falling.push_back(s);
    }
    for (int s = 0; s < task.slots(); ++s) {
      poll.tick(slot_changes[s].size() + 1);
      const auto& ch = slot_changes[s];
      if (ch.empty() || b[s].is_empty()) continue;
      const bool some_negative = std::any_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.hi < 0.0; });
      const bool hi_finite =
          std::all_of(ch.begin(), ch.end(), [](const auto& c) { return std::isfinite(c.second.hi); });
      if (std::isfinite(b[s].lo) && some_negative && hi_finite) {
        Row r{Row::Kind::NumericLower, s, b[s].lo, {}};
        for (const auto& [a, c] : ch)
          if (c.hi != 0.0) r.coefficients.emplace_back(column(a), c.hi);
        rows.push_back(std::move(r));
      }
      const bool some_positive = std::any_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.lo > 0.0; });
      const bool lo_finite =
          std::all_of(ch.begin(), ch.end(), [](const auto& c) { return std::isfinite(c.second.lo); });
      if (std::isfinite(b[s].hi) && some_positive && lo_finite) {
        Row r{Row::Kind::NumericUpper, s, b[s].hi, {}};
        for (const auto& [a, c] : ch)
          if (c.lo != 0.0) r.coefficients.emplace_back(column(a), c.lo);
        rows.push_back(std::move(r));
      }
    }
    // Linear numeric goals.
    for (const auto& n : ground.goal.numeric) {
      const auto lin = difference_form(n);
      if (!lin) continue;
      for (double sign : implied_signs(n.comparison)) {
        GoalForm g;
        g.constant = sign * lin->constant;
        bool ok = true;
        for (const auto& [var, coef] : lin->terms) {
          const int s = task.slot_of(var);
          if (s < 0) ok = false;
          g.terms.emplace_back(s, sign * coef);
        }
        if (!ok) continue;
        // Max change of L by each action.
        std::vector<std::pair<int, double>> k;
        std::vector<int> touching;
        bool finite = true, dynamic = false;
        for (int a = 0; a < static_cast<int>(actions.size()) && finite; ++a) {
          poll.tick();
          if (!actions[a].reachable) continue;
          double hi = 0.0;
          if (!goal_change(a, g, bounds_at(a, b), hi)) continue;
          touching.push_back(a);
          if (!std::isfinite(hi)) finite = false;
          if (hi != 0.0) k.emplace_back(a, hi);
          dynamic = dynamic || reads_monotone(a, g);
        }
        if (!finite) continue;
        const int gi = static_cast<int>(goals.size());
        goals.push_back(g);
        if (dynamic) {
          DynamicGoal dg{gi, static_cast<int>(rows.size()), -1, {}};
          for (int a : touching) dg.touching.emplace_back(a, column(a));
          if (!k.empty()) dg.rounded_row = static_cast<int>(rows.size()) + 1;
          dynamic_goals.push_back(std::move(dg));
        }
        Row r{Row::Kind::Goal, gi, 0.0, {}};
        double kmax = 0.0;
        for (const auto& [a, c] : k) {
          r.coefficients.emplace_back(column(a), c);
          kmax = std::max(kmax, c);
        }
        rows.push_back(r);
        if (!k.empty()) {  // with kmax <= 0 the row is a plain copy (lambda 0 is set per state when dynamic)
          Row cg{Row::Kind::GoalRounded, gi, kmax > 0.0 ? 1.0 / kmax : 0.0, {}};
          if (kmax > 0.0)
            for (const auto& [a, c] : k) {
              const double rounded = std::ceil(c / kmax);  // rounding coefficients up keeps the row valid
              if (rounded != 0.0) cg.coefficients.emplace_back(column(a), rounded);
            }
          rows.push_back(std::move(cg));
        }
        if (!dynamic) {
          // More roundings of a static goal row, one per magnitude of its coefficients (lambda = 1 / |k|): e.g. with
          // -31.08 s + 100 g >= 0, lambda = 1 / 31.08 gives -s + 4 g >= 0.
          std::vector<double> magnitudes;
          for (const auto& [a, c] : k)
            if (std::abs(c) != kmax) magnitudes.push_back(std::abs(c));
          std::sort(magnitudes.begin(), magnitudes.end());
          magnitudes.erase(std::unique(magnitudes.begin(), magnitudes.end()), magnitudes.end());
          if (magnitudes.size() > 4) magnitudes.resize(4);
          for (double m : magnitudes) {
            Row cg{Row::Kind::GoalRounded, gi, 1.0 / m, {}};
            for (const auto& [a, c] : k) {
              const double rounded = std::ceil(c / m);
              if (rounded != 0.0) cg.coefficients.emplace_back(column(a), rounded);
            }
            rows.push_back(std::move(cg));
          }
        }
      }
    }
    auto dynamic_cost = [&](int a) {
      bool reads = false;
      auto check = [&](const CompiledExpression& e) {
        for (int s : e.slots()) reads = reads || is_monotone(s);
      };
      check(actions[a].cost);
      for (const auto& ce : actions[a].conditional) check(ce.cost);
      const bool nonlinear = task.cost_model().nonlinear && task.cost_model().touches_nonlinear_metric[a];
      return reads && !nonlinear;
    };
    split_consumers(b, column, poll);
    column_cost.resize(column_action.size());
    for (int j = 0; j < static_cast<int>(column_action.size()); ++j) {
      const int a = column_action[j];
      column_cost[j] = static_cost(a);
      if (column_context[j] >= 0) {
        const double at = cost_bound(a, bounds_of(j, b));
        if (std::isfinite(at)) column_cost[j] = std::max(column_cost[j], at);
      }
    }
    merge_dominated_columns(dynamic_cost, poll);
    if (rows.empty() || column_action.empty()) {
      enabled = false;
      return;
    }
    for (int j = 0; j < static_cast<int>(column_action.size()); ++j) {
      poll.tick();
      const int a = column_action[j];
      if (dynamic_cost(a)) dynamic_columns.push_back({j, a, column_cost[j]});
    }
    poll.check();
    glp_term_out(GLP_OFF);
    lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MIN);
    glp_add_rows(lp, static_cast<int>(rows.size()));
    glp_add_cols(lp, static_cast<int>(column_action.size()));
    for (int j = 0; j < static_cast<int>(column_action.size()); ++j) {
      glp_set_col_bnds(lp, j + 1, GLP_LO, 0.0, 0.0);
      cost_now.push_back(column_cost[j]);
      glp_set_obj_coef(lp, j + 1, cost_now.back());
    }
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      glp_set_row_bnds(lp, i + 1, GLP_FR, 0.0, 0.0);
      for (const auto& [j, c] : rows[i].coefficients) {
        ia.push_back(i + 1);
        ja.push_back(j + 1);
        ar.push_back(c);
      }
    }
    glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.meth = GLP_DUALP;
    parm.presolve = GLP_OFF;
    glp_adv_basis(lp, 0);
  }

  double goal_value_in(const GoalForm& g, const double* values) const {
    double l = g.constant;
    for (const auto& [s, w] : g.terms) l += w * values[s];
    return l;
  }

  // The LP optimum for the state; +inf when infeasible; 0 when disabled or on a solver failure.
  // Row bounds for the state: rhs[i] with the row's sense, -inf for a row disabled in this state.
  void compute_rhs(StateView s) {
    rhs.resize(rows.size());
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      const Row& r = rows[i];
      double v = 0.0;
      switch (r.kind) {
        case Row::Kind::PropositionLower:
        case Row::Kind::PropositionUpper:
          v = r.bound - (test_bit(s.bits, r.index) ? 1.0 : 0.0);
          break;
        case Row::Kind::NumericLower:
        case Row::Kind::NumericUpper:
          v = r.bound - s.values[r.index];
          break;
        case Row::Kind::Goal:
          v = -goal_value_in(goals[r.index], s.values);
          break;
        case Row::Kind::GoalRounded:
          v = r.bound > 0.0 ? std::ceil(-goal_value_in(goals[r.index], s.values) * r.bound - 1e-9) : -kInf;
          break;
        case Row::Kind::Flow:
          v = 0.0;
          break;
        case Row::Kind::Supply:
          v = test_bit(s.bits, r.index) ? 1.0 : 0.0;
          break;
      }
      rhs[i] = std::isnan(v) ? -kInf : v;
    }
  }
  static bool upper_row(const Row& r) {
    return r.kind == Row::Kind::PropositionUpper || r.kind == Row::Kind::NumericUpper || r.kind == Row::Kind::Flow ||
           r.kind == Row::Kind::Supply;
  }

  // Weak duality: the duals y of an earlier LP (same rows, possibly other bounds and costs) give the lower bound
  // y . rhs whenever they stay dual feasible (c_j - y . A_j >= 0 for every column, y of the right sign per row).
  double dual_bound() {
    if (duals.empty()) return -kInf;
    reduced.assign(cost_now.begin(), cost_now.end());
    double lb = 0.0;
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      const double y = duals[i];
      if (y == 0.0) continue;
      if (rhs[i] == -kInf || (upper_row(rows[i]) ? y > 0.0 : y < 0.0)) return -kInf;
      lb += y * rhs[i];
      for (const auto& [j, a] : rows[i].coefficients) reduced[j] -= y * a;
    }
    for (int j = 0; j < static_cast<int>(reduced.size()); ++j)
      if (reduced[j] < -1e-9 * (1.0 + cost_now[j])) return -kInf;
    return lb - 1e-7 * std::max(1.0, std::abs(lb));
  }

  void store_duals() {
    duals.resize(rows.size());
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      double y = glp_get_row_dual(lp, i + 1);
      if (std::abs(y) < 1e-12) y = 0.0;
      duals[i] = y;
    }
  }

  // A lower bound of the LP optimum for the state, exact unless it reaches `bound`; +inf when the LP is infeasible;
  // 0 when disabled or on a solver failure.
  double solve(StateView s, double bound) {
    if (!enabled) return 0.0;
    tighten(s.values);
    compute_rhs(s);
    if (std::isfinite(bound)) {
      const double lb = dual_bound();
      if (lb >= bound) {
        ++dual_prunes;
        return lb;
      }
    }
    ++lp_solves;
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      if (rhs[i] == -kInf) {
        glp_set_row_bnds(lp, i + 1, GLP_FR, 0.0, 0.0);
      } else if (upper_row(rows[i])) {
        glp_set_row_bnds(lp, i + 1, GLP_UP, 0.0, rhs[i]);
      } else {
        glp_set_row_bnds(lp, i + 1, GLP_LO, rhs[i], 0.0);
      }
    }
    // The dual simplex's objective only grows and bounds the optimum from below: stop once it reaches `bound`.
    parm.obj_ul = std::isfinite(bound) ? bound + 1e-7 * std::max(1.0, std::abs(bound)) : DBL_MAX;
    parm.tm_lim = INT_MAX;
    if (seconds_left) {
      const double ms = std::ceil(1000.0 * seconds_left());
      parm.tm_lim = ms >= static_cast<double>(INT_MAX) ? INT_MAX : std::max(1, static_cast<int>(ms));
    }
    int rc = glp_simplex(lp, &parm);
    if (rc == GLP_ETMLIM) return 0.0;  // out of time: no bound from the LP
    if (rc != 0 && rc != GLP_EOBJUL) {
      glp_adv_basis(lp, 0);
      rc = glp_simplex(lp, &parm);
    }
    if (rc == GLP_EOBJUL) {
      store_duals();
      const double v = glp_get_obj_val(lp);
      return std::max(0.0, v - 1e-7 * std::max(1.0, std::abs(v)));
    }
    if (rc != 0) return 0.0;
    int status = glp_get_status(lp);
    if (status == GLP_NOFEAS) {
      // Confirm from a fresh basis with the primal simplex before declaring a dead end.
      glp_smcp primal = parm;
      primal.meth = GLP_PRIMAL;
      primal.obj_ul = DBL_MAX;
      glp_std_basis(lp);
      if (glp_simplex(lp, &primal) != 0) return 0.0;
      status = glp_get_status(lp);
      if (status == GLP_NOFEAS) return kInf;
    }
    if (status != GLP_OPT) return 0.0;
    store_duals();
    const double v = glp_get_obj_val(lp);
    return std::max(0.0, v - 1e-7 * std::max(1.0, std::abs(v)));  // LP tolerances: never round above the optimum
  }
};

OperatorCountingHeuristic::OperatorCountingHeuristic(const CompiledTask& task, const Interrupt& interrupt,
                                                     bool application_bounds, bool producer_contexts)
    : impl_(std::make_unique<Impl>(task, interrupt, application_bounds, producer_contexts)) {}

OperatorCountingHeuristic::~OperatorCountingHeuristic() = default;

void OperatorCountingHeuristic::set_time_left(std::function<double()> seconds_left) {
  impl_->seconds_left = std::move(seconds_left);
}

double OperatorCountingHeuristic::evaluate(StateView s) {
  return evaluate(s, kInf);
}

double OperatorCountingHeuristic::evaluate(StateView s, double bound) {
  const double h = impl_->hmax.evaluate(s);
  if (std::isinf(h) || h >= bound) return h;
  return std::max(h, impl_->solve(s, bound));
}

double OperatorCountingHeuristic::lp_bound(StateView s, double bound) {
  return impl_->solve(s, bound);
}

int OperatorCountingHeuristic::rows() const {
  return static_cast<int>(impl_->rows.size());
}
int OperatorCountingHeuristic::columns() const {
  return static_cast<int>(impl_->column_action.size());
}

// glp_free_env returns 1 and does nothing when the thread never used GLPK.
void release_thread_lp_environment() {
  glp_free_env();
}

}  // namespace auvplan::planner
