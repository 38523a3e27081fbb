#include "planner/application_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "planner/relaxation_heuristic.hpp"

namespace auvplan::planner {

namespace {

constexpr double kInf = Interval::kInf;
constexpr int kRoundsBeforeWidening = 6;
constexpr int kMaxRounds = 64;

Interval meet(const Interval& a, const Interval& b) {
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

Interval without_nan(Interval i) {
  if (std::isnan(i.lo)) i.lo = -kInf;
  if (std::isnan(i.hi)) i.hi = kInf;
  return i;
}

// A bound derived from a comparison, loosened by a margin: comparisons with a tolerance (CompileOptions) hold a
// little beyond their exact sides.
double looser(double bound, double direction) {
  return bound + direction * 1e-6 * std::max(1.0, std::abs(bound));
}

// The linear numeric preconditions of one action, as sign * (constant + sum w x) >= 0 over slots.
struct LinearRow {
  double constant = 0.0;
  std::vector<std::pair<int, double>> terms;
};

std::vector<LinearRow> linear_rows(const CompiledTask& task, const model::GroundConjunction& pre) {
  std::vector<LinearRow> rows;
  for (const auto& n : pre.numeric) {
    model::GroundExpression diff;
    diff.kind = model::GroundExpression::Kind::Arithmetic;
    diff.op = model::ArithmeticOp::Subtract;
    diff.operands = {n.lhs, n.rhs};
    const auto lin = linear_form(diff);
    if (!lin) continue;
    std::vector<double> signs;
    switch (n.comparison) {
      case model::Comparison::Greater:
      case model::Comparison::GreaterEqual:
        signs = {1.0};
        break;
      case model::Comparison::Less:
      case model::Comparison::LessEqual:
        signs = {-1.0};
        break;
      case model::Comparison::Equal:
        signs = {1.0, -1.0};
        break;
    }
    for (double sign : signs) {
      LinearRow r{sign * lin->constant, {}};
      bool ok = true;
      for (const auto& [var, coef] : lin->terms) {
        const int s = task.slot_of(var);
        if (s < 0) ok = false;
        r.terms.emplace_back(s, sign * coef);
      }
      if (ok && !r.terms.empty()) rows.push_back(std::move(r));
    }
  }
  return rows;
}

// Narrows j by constant + sum w x >= 0 (each slot against the others' bounds in j).
void restrict(std::vector<Interval>& j, const LinearRow& r) {
  for (const auto& [slot, w] : r.terms) {
    Interval rest = Interval::point(r.constant);
    for (const auto& [other, c] : r.terms)
      if (other != slot) rest = without_nan(rest + Interval::point(c) * j[other]);
    if (rest.is_empty() || !std::isfinite(rest.hi) || j[slot].is_empty()) continue;
    if (w > 0.0) {
      j[slot].lo = std::max(j[slot].lo, looser(-rest.hi / w, -1.0));  // x >= -rest / w
    } else {
      j[slot].hi = std::min(j[slot].hi, looser(rest.hi / -w, 1.0));  // x <= rest / -w
    }
  }
}

struct ActionInfo {
  std::vector<LinearRow> rows;
  std::vector<int> reads;            // slots whose undefined value makes the action inapplicable
  std::vector<int> touched;          // slots the action may change
  std::vector<int> adds;             // unconditional and conditional adds
  std::vector<int> certain_deletes;  // unconditional deletes that no add restores, sorted
};

ActionInfo describe(const CompiledTask& task, int a) {
  const CompiledAction& act = task.actions()[a];
  ActionInfo info;
  info.rows = linear_rows(task, task.ground().actions[a].precondition);
  auto read = [&](const CompiledExpression& e) {
    for (int s : e.slots()) info.reads.push_back(s);
  };
  for (const auto& c : act.precondition.numeric) {
    read(c.lhs);
    read(c.rhs);
  }
  read(act.cost);
  for (const auto& n : act.effects.numeric) {
    read(n.value);
    if (n.op != model::NumericOp::Assign) info.reads.push_back(n.slot);
    info.touched.push_back(n.slot);
  }
  info.adds = act.effects.add;
  for (const auto& ce : act.conditional) {
    for (const auto& n : ce.effects.numeric) info.touched.push_back(n.slot);
    info.adds.insert(info.adds.end(), ce.effects.add.begin(), ce.effects.add.end());
  }
  for (auto* v : {&info.reads, &info.touched, &info.adds}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  for (int p : act.effects.del)
    if (!std::binary_search(info.adds.begin(), info.adds.end(), p)) info.certain_deletes.push_back(p);
  std::sort(info.certain_deletes.begin(), info.certain_deletes.end());
  return info;
}

// The value of slot v after the action from a state in j (intersected with the relaxed bounds b).
Interval post_value(const CompiledAction& act, int v, const std::vector<Interval>& j, const std::vector<Interval>& b) {
  for (const auto& ce : act.conditional)
    for (const auto& n : ce.effects.numeric)
      if (n.slot == v) return b[v];  // fired or not: no better than the relaxed bounds
  int assigns = 0, others = 0;
  Interval assigned, change = Interval::point(0.0);
  for (const auto& n : act.effects.numeric) {
    if (n.slot != v) continue;
    if (n.op == model::NumericOp::Assign) {
      ++assigns;
      assigned = without_nan(n.value.evaluate(j.data()));
    } else {
      ++others;
      change = without_nan(change + effect_change(n, j));
    }
  }
  Interval after = j[v];
  if (assigns == 1 && others == 0) {
    after = assigned;
  } else if (assigns > 0) {
    after = b[v];  // order-dependent: anything the relaxation allows
  } else if (others > 0) {
    after = without_nan(j[v] + change);
  }
  const Interval m = meet(after, b[v]);
  return m.is_empty() && !after.is_empty() ? b[v] : m;
}

// Grows `into` to contain `value`; after `widen` rounds an endpoint that moves jumps to the relaxed bound.
bool grow(Interval& into, const Interval& value, const Interval& relaxed, bool widen) {
  if (value.is_empty()) return false;
  const Interval h = into.hull(value);
  if (h == into) return false;
  if (widen && !into.is_empty()) {
    into = {h.lo < into.lo ? relaxed.lo : into.lo, h.hi > into.hi ? relaxed.hi : into.hi};
    into = into.hull(value);
  } else {
    into = h;
  }
  return true;
}

}  // namespace

std::vector<Interval> ApplicationBounds::for_action(int a, const std::vector<Interval>& bounds) const {
  if (per_action.empty() || per_action[a].empty()) return bounds;
  std::vector<Interval> out = bounds;
  for (std::size_t v = 0; v < out.size(); ++v) {
    const Interval m = meet(out[v], per_action[a][v]);
    if (!m.is_empty()) out[v] = m;
  }
  return out;
}

ApplicationBounds application_bounds(const CompiledTask& task, const Interrupt& interrupt, std::size_t max_cells) {
  ApplicationBounds result;
  const int props = task.proposition_count(), slots = task.slots();
  const int actions = static_cast<int>(task.actions().size());
  if (slots == 0 || static_cast<std::size_t>(props) * slots > max_cells ||
      static_cast<std::size_t>(actions) * slots > max_cells)
    return result;
  InterruptPoll poll(interrupt, "bounding the values where actions apply");
  const std::vector<Interval>& b = task.bounds();
  std::vector<ActionInfo> info(actions);
  for (int a = 0; a < actions; ++a) {
    poll.tick();
    if (task.actions()[a].reachable) info[a] = describe(task, a);
  }
  // i[p][v]: the defined values of v where p holds (empty: none yet); reached[p]: p true in some state yet.
  std::vector<std::vector<Interval>> i(props, std::vector<Interval>(slots));
  std::vector<bool> reached(props, false);
  for (int p = 0; p < props; ++p) {
    if (!test_bit(task.initial_bits().data(), p)) continue;
    reached[p] = true;
    for (int v = 0; v < slots; ++v)
      if (!std::isnan(task.initial_values()[v])) i[p][v] = Interval::point(task.initial_values()[v]);
  }
  // J_a from the current sets; false when a cannot apply yet (a precondition never reached, a read slot undefined).
  auto pre_state = [&](int a, std::vector<Interval>& j) {
    const CompiledAction& act = task.actions()[a];
    j = b;
    for (int p : act.precondition.positive) {
      if (!reached[p]) return false;
      for (int v = 0; v < slots; ++v) j[v] = meet(j[v], i[p][v]);
    }
    for (const auto& r : info[a].rows) restrict(j, r);
    for (int v : info[a].reads)
      if (j[v].is_empty()) return false;
    return true;
  };
  std::vector<Interval> j, post(slots);
  bool converged = false;
  for (int round = 0; round < kMaxRounds && !converged; ++round) {
    converged = true;
    const bool widen = round >= kRoundsBeforeWidening;
    for (int a = 0; a < actions; ++a) {
      poll.tick(1 + static_cast<std::size_t>(props) * info[a].touched.size() / 16);
      const CompiledAction& act = task.actions()[a];
      if (!act.reachable || !pre_state(a, j)) continue;
      for (int v = 0; v < slots; ++v) post[v] = j[v];
      for (int v : info[a].touched) post[v] = post_value(act, v, j, b);
      for (int q : info[a].adds) {
        if (!reached[q]) {
          reached[q] = true;
          converged = false;
        }
        for (int v = 0; v < slots; ++v)
          if (grow(i[q][v], post[v], b[v], widen)) converged = false;
      }
      if (info[a].touched.empty()) continue;
      // Propositions a leaves true: their sets take the new values of the slots a changes.
      const auto& adds = info[a].adds;
      const auto& dels = info[a].certain_deletes;
      for (int q = 0; q < props; ++q) {
        if (!reached[q] || std::binary_search(adds.begin(), adds.end(), q) ||
            std::binary_search(dels.begin(), dels.end(), q))
          continue;
        for (int v : info[a].touched)
          if (grow(i[q][v], post[v], b[v], widen)) converged = false;
      }
    }
  }
  if (!converged) return result;
  result.per_action.resize(actions);
  for (int a = 0; a < actions; ++a) {
    poll.tick();
    if (task.actions()[a].reachable && pre_state(a, j)) result.per_action[a] = j;
  }
  return result;
}

}  // namespace auvplan::planner
