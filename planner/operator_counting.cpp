#include "planner/operator_counting.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "planner/relaxation_heuristic.hpp"

namespace auvplan::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The change of an effect's target over the bounds b.
Interval change(const CompiledNumericEffect& e, const std::vector<Interval>& b) {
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
      const Interval c = widen_nan(change(n, b));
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

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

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
    enum class Kind { PropositionLower, PropositionUpper, NumericLower, NumericUpper, Goal, GoalRounded };
    Kind kind = Kind::Goal;
    int index = 0;         // proposition, slot, or goal form
    double bound = 0.0;    // target of the final value (Proposition*/Numeric*), or 1 / k_max (GoalRounded)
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
  std::vector<GoalForm> goals;
  std::vector<Row> rows;
  glp_prob* lp = nullptr;
  glp_smcp parm{};

  explicit Impl(const CompiledTask& t) : task(t), hmax(t, RelaxationHeuristic::Kind::Max) {
    enabled = task.monotone_cost();
    build();
  }
  ~Impl() {
    if (lp) glp_delete_prob(lp);
  }

  // Bounds of every slot in every reachable state: the relaxed bounds, tightened by the preconditions of the actions
  // that change the slot (the value after such an action is within what its precondition allows plus its change).
  std::vector<Interval> tightened_bounds() const {
    std::vector<Interval> b = task.bounds();
    const auto& ground = task.ground();
    for (int slot = 0; slot < task.slots(); ++slot) {
      if (b[slot].is_empty()) continue;
      const double init = task.initial_values()[slot];
      double hi = std::isnan(init) ? -kInf : init, lo = std::isnan(init) ? kInf : init;
      for (std::size_t ai = 0; ai < task.actions().size(); ++ai) {
        const auto& a = task.actions()[ai];
        if (!a.reachable) continue;
        const auto c = slot_change(a, slot, b);
        if (!c) continue;
        // The slot's range before the action, as its linear numeric preconditions restrict it.
        Interval before = b[slot];
        const auto& pre = ground.actions[ai].precondition.numeric;
        for (const auto& n : pre) {
          model::GroundExpression diff;
          diff.kind = model::GroundExpression::Kind::Arithmetic;
          diff.op = model::ArithmeticOp::Subtract;
          diff.operands = {n.lhs, n.rhs};
          const auto lin = linear_form(diff);
          if (!lin) continue;
          for (double sign : {1.0, -1.0}) {
            // sign * (lhs - rhs) >= 0 is implied by the comparison?
            const bool implied = n.comparison == model::Comparison::Equal ||
                                 (sign > 0 ? (n.comparison == model::Comparison::GreaterEqual ||
                                              n.comparison == model::Comparison::Greater)
                                           : (n.comparison == model::Comparison::LessEqual ||
                                              n.comparison == model::Comparison::Less));
            if (!implied) continue;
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

  void build() {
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
    const std::vector<Interval> b = tightened_bounds();
    std::vector<std::vector<std::pair<int, Interval>>> slot_changes(task.slots());
    for (int a = 0; a < static_cast<int>(actions.size()); ++a) {
      if (!actions[a].reachable) continue;
      std::vector<int> touched;
      for (const auto& n : actions[a].effects.numeric) touched.push_back(n.slot);
      for (const auto& ce : actions[a].conditional)
        for (const auto& n : ce.effects.numeric) touched.push_back(n.slot);
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for (int s : touched)
        if (const auto c = slot_change(actions[a], s, b)) slot_changes[s].emplace_back(a, *c);
    }
    for (int s = 0; s < task.slots(); ++s) {
      const auto& ch = slot_changes[s];
      if (ch.empty() || b[s].is_empty()) continue;
      const bool some_negative = std::any_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.hi < 0.0; });
      const bool hi_finite = std::all_of(ch.begin(), ch.end(), [](const auto& c) { return std::isfinite(c.second.hi); });
      if (std::isfinite(b[s].lo) && some_negative && hi_finite) {
        Row r{Row::Kind::NumericLower, s, b[s].lo, {}};
        for (const auto& [a, c] : ch)
          if (c.hi != 0.0) r.coefficients.emplace_back(column(a), c.hi);
        rows.push_back(std::move(r));
      }
      const bool some_positive = std::any_of(ch.begin(), ch.end(), [](const auto& c) { return c.second.lo > 0.0; });
      const bool lo_finite = std::all_of(ch.begin(), ch.end(), [](const auto& c) { return std::isfinite(c.second.lo); });
      if (std::isfinite(b[s].hi) && some_positive && lo_finite) {
        Row r{Row::Kind::NumericUpper, s, b[s].hi, {}};
        for (const auto& [a, c] : ch)
          if (c.lo != 0.0) r.coefficients.emplace_back(column(a), c.lo);
        rows.push_back(std::move(r));
      }
    }
    // Linear numeric goals.
    for (const auto& n : ground.goal.numeric) {
      model::GroundExpression diff;
      diff.kind = model::GroundExpression::Kind::Arithmetic;
      diff.op = model::ArithmeticOp::Subtract;
      diff.operands = {n.lhs, n.rhs};
      const auto lin = linear_form(diff);
      if (!lin) continue;
      std::vector<double> signs;
      switch (n.comparison) {
        case model::Comparison::Greater:
        case model::Comparison::GreaterEqual: signs = {1.0}; break;
        case model::Comparison::Less:
        case model::Comparison::LessEqual: signs = {-1.0}; break;
        case model::Comparison::Equal: signs = {1.0, -1.0}; break;
      }
      for (double sign : signs) {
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
        bool finite = true;
        for (int a = 0; a < static_cast<int>(actions.size()) && finite; ++a) {
          if (!actions[a].reachable) continue;
          Interval total = Interval::point(0.0);
          bool touches = false;
          for (const auto& [s, w] : g.terms)
            if (const auto c = slot_change(actions[a], s, b)) {
              touches = true;
              total = widen_nan(total + Interval::point(w) * *c);
            }
          if (!touches) continue;
          if (!std::isfinite(total.hi)) finite = false;
          if (total.hi != 0.0) k.emplace_back(a, total.hi);
        }
        if (!finite) continue;
        const int gi = static_cast<int>(goals.size());
        goals.push_back(g);
        Row r{Row::Kind::Goal, gi, 0.0, {}};
        double kmax = 0.0;
        for (const auto& [a, c] : k) {
          r.coefficients.emplace_back(column(a), c);
          kmax = std::max(kmax, c);
        }
        rows.push_back(r);
        if (kmax > 0.0) {
          Row cg{Row::Kind::GoalRounded, gi, 1.0 / kmax, {}};
          for (const auto& [a, c] : k) {
            const double rounded = std::ceil(c / kmax);  // rounding coefficients up keeps the row valid
            if (rounded != 0.0) cg.coefficients.emplace_back(column(a), rounded);
          }
          rows.push_back(std::move(cg));
        }
      }
    }
    if (rows.empty() || column_action.empty()) {
      enabled = false;
      return;
    }
    glp_term_out(GLP_OFF);
    lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MIN);
    glp_add_rows(lp, static_cast<int>(rows.size()));
    glp_add_cols(lp, static_cast<int>(column_action.size()));
    for (int j = 0; j < static_cast<int>(column_action.size()); ++j) {
      glp_set_col_bnds(lp, j + 1, GLP_LO, 0.0, 0.0);
      const double lb = actions[column_action[j]].cost_lower_bound;
      glp_set_obj_coef(lp, j + 1, std::isfinite(lb) ? std::max(0.0, lb) : 0.0);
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
  double solve(StateView s) {
    if (!enabled) return 0.0;
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      const Row& r = rows[i];
      double rhs = 0.0;
      int type = GLP_LO;
      switch (r.kind) {
        case Row::Kind::PropositionLower: rhs = r.bound - (test_bit(s.bits, r.index) ? 1.0 : 0.0); break;
        case Row::Kind::PropositionUpper:
          rhs = r.bound - (test_bit(s.bits, r.index) ? 1.0 : 0.0);
          type = GLP_UP;
          break;
        case Row::Kind::NumericLower: rhs = r.bound - s.values[r.index]; break;
        case Row::Kind::NumericUpper:
          rhs = r.bound - s.values[r.index];
          type = GLP_UP;
          break;
        case Row::Kind::Goal: rhs = -goal_value_in(goals[r.index], s.values); break;
        case Row::Kind::GoalRounded: rhs = std::ceil(-goal_value_in(goals[r.index], s.values) * r.bound - 1e-9); break;
      }
      if (std::isnan(rhs)) {
        glp_set_row_bnds(lp, i + 1, GLP_FR, 0.0, 0.0);
      } else if (type == GLP_LO) {
        glp_set_row_bnds(lp, i + 1, GLP_LO, rhs, 0.0);
      } else {
        glp_set_row_bnds(lp, i + 1, GLP_UP, 0.0, rhs);
      }
    }
    int rc = glp_simplex(lp, &parm);
    if (rc != 0) {
      glp_adv_basis(lp, 0);
      rc = glp_simplex(lp, &parm);
      if (rc != 0) return 0.0;
    }
    int status = glp_get_status(lp);
    if (status == GLP_NOFEAS) {
      // Confirm from a fresh basis with the primal simplex before declaring a dead end.
      glp_smcp primal = parm;
      primal.meth = GLP_PRIMAL;
      glp_std_basis(lp);
      if (glp_simplex(lp, &primal) != 0) return 0.0;
      status = glp_get_status(lp);
      if (status == GLP_NOFEAS) return kInf;
    }
    if (status != GLP_OPT) return 0.0;
    const double v = glp_get_obj_val(lp);
    return std::max(0.0, v - 1e-7 * std::max(1.0, std::abs(v)));  // LP tolerances: never round above the optimum
  }
};

OperatorCountingHeuristic::OperatorCountingHeuristic(const CompiledTask& task)
    : impl_(std::make_unique<Impl>(task)) {}

OperatorCountingHeuristic::~OperatorCountingHeuristic() = default;

double OperatorCountingHeuristic::evaluate(StateView s) {
  const double h = impl_->hmax.evaluate(s);
  if (std::isinf(h)) return h;
  return std::max(h, impl_->solve(s));
}

double OperatorCountingHeuristic::lp_bound(StateView s) { return impl_->solve(s); }

int OperatorCountingHeuristic::rows() const { return static_cast<int>(impl_->rows.size()); }
int OperatorCountingHeuristic::columns() const { return static_cast<int>(impl_->column_action.size()); }

}  // namespace auvplan::planner
