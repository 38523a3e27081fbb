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
    const auto lin = difference_form(n);
    if (!lin) continue;
    for (double sign : implied_signs(n.comparison)) {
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

// h^2 over the propositions alone (negative preconditions and conditional deletes ignored, conditional adds taken
// as adds: an over-approximation): pair[p * P + q] false proves that p and q are never true together.
std::vector<bool> reachable_pairs(const CompiledTask& task, const std::vector<ActionInfo>& info, InterruptPoll& poll) {
  const int props = task.proposition_count();
  std::vector<bool> pair(static_cast<std::size_t>(props) * props, false);
  auto at = [&](int p, int q) { return pair[static_cast<std::size_t>(p) * props + q]; };
  auto set = [&](int p, int q) {
    if (at(p, q)) return false;
    pair[static_cast<std::size_t>(p) * props + q] = pair[static_cast<std::size_t>(q) * props + p] = true;
    return true;
  };
  std::vector<int> init;
  for (int p = 0; p < props; ++p)
    if (test_bit(task.initial_bits().data(), p)) init.push_back(p);
  for (int p : init)
    for (int q : init) set(p, q);
  const auto& actions = task.actions();
  for (bool changed = true; changed;) {
    changed = false;
    for (int a = 0; a < static_cast<int>(actions.size()); ++a) {
      if (!actions[a].reachable) continue;
      const auto& pre = actions[a].precondition.positive;
      poll.tick(1 + info[a].adds.size() * props / 64);
      bool applicable = true;
      for (std::size_t x = 0; x < pre.size() && applicable; ++x)
        for (std::size_t y = x; y < pre.size() && applicable; ++y) applicable = at(pre[x], pre[y]);
      if (!applicable) continue;
      for (int q : info[a].adds)
        for (int r : info[a].adds) changed = set(q, r) || changed;
      for (int r = 0; r < props; ++r) {
        if (!at(r, r) || std::binary_search(info[a].adds.begin(), info[a].adds.end(), r) ||
            std::binary_search(info[a].certain_deletes.begin(), info[a].certain_deletes.end(), r))
          continue;
        bool with_pre = true;
        for (int p : pre) with_pre = with_pre && at(r, p);
        if (!with_pre) continue;
        for (int q : info[a].adds) changed = set(q, r) || changed;
      }
    }
  }
  return pair;
}

}  // namespace

std::vector<Interval> values_after(const CompiledTask& task, int a, const std::vector<Interval>& j) {
  std::vector<Interval> out = j;
  for (int v : describe(task, a).touched) out[v] = post_value(task.actions()[a], v, j, task.bounds());
  return out;
}

bool ApplicationBounds::compatible(int p, int q) const {
  return pairs.empty() || pairs[static_cast<std::size_t>(p) * propositions + q];
}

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
  std::size_t pair_work = 0;
  for (int a = 0; a < actions; ++a) {
    poll.tick();
    if (!task.actions()[a].reachable) continue;
    info[a] = describe(task, a);
    pair_work += (1 + info[a].adds.size()) * props * (1 + task.actions()[a].precondition.positive.size());
  }
  result.propositions = props;
  if (static_cast<std::size_t>(props) * props <= 16 * max_cells && pair_work <= 64 * max_cells)
    result.pairs = reachable_pairs(task, info, poll);
  auto compatible_with = [&](int r, const std::vector<int>& pre) {
    for (int p : pre)
      if (!result.compatible(r, p)) return false;
    return true;
  };
  // Context propositions: positive preconditions of at least a quarter of the actions (a mode, such as "the
  // vehicle may transit now"); their pair sets k[c][q] keep the values where both c and q hold.
  std::vector<int> count(props, 0), context_of(props, -1), contexts;
  int reachable = 0;
  for (int a = 0; a < actions; ++a)
    if (task.actions()[a].reachable) {
      ++reachable;
      for (int p : task.actions()[a].precondition.positive) ++count[p];
    }
  for (int p = 0; p < props && contexts.size() < 16; ++p)
    if (4 * count[p] >= reachable && count[p] > 0 && !result.pairs.empty()) {
      context_of[p] = static_cast<int>(contexts.size());
      contexts.push_back(p);
    }
  if (contexts.size() * props * slots > max_cells)
    contexts.clear(), std::fill(context_of.begin(), context_of.end(), -1);
  // i[p][v]: the defined values of v where p holds (empty: none yet); reached[p]: p true in some state yet.
  std::vector<std::vector<Interval>> i(props, std::vector<Interval>(slots));
  std::vector<bool> reached(props, false);
  // k[c][q][v] and k_reached[c][q]: the same for states where contexts[c] and q both hold.
  std::vector<std::vector<std::vector<Interval>>> k(
      contexts.size(), std::vector<std::vector<Interval>>(props, std::vector<Interval>(slots)));
  std::vector<std::vector<bool>> k_reached(contexts.size(), std::vector<bool>(props, false));
  const auto& init_values = task.initial_values();
  auto initial_into = [&](std::vector<Interval>& into) {
    for (int v = 0; v < slots; ++v)
      if (!std::isnan(init_values[v])) into[v] = Interval::point(init_values[v]);
  };
  for (int p = 0; p < props; ++p) {
    if (!test_bit(task.initial_bits().data(), p)) continue;
    reached[p] = true;
    initial_into(i[p]);
    for (std::size_t c = 0; c < contexts.size(); ++c)
      if (test_bit(task.initial_bits().data(), contexts[c])) {
        k_reached[c][p] = true;
        initial_into(k[c][p]);
      }
  }
  auto narrow = [&](std::vector<Interval>& j, const std::vector<Interval>& by) {
    for (int v = 0; v < slots; ++v) j[v] = meet(j[v], by[v]);
  };
  // J_a from the current sets; false when a cannot apply yet (a precondition never reached, a read slot undefined).
  auto pre_state = [&](int a, std::vector<Interval>& j) {
    const CompiledAction& act = task.actions()[a];
    const auto& pre = act.precondition.positive;
    j = b;
    for (int p : pre) {
      if (!reached[p]) return false;
      narrow(j, i[p]);
      if (const int c = context_of[p]; c >= 0)
        for (int q : pre) {
          if (!k_reached[c][q]) return false;
          narrow(j, k[c][q]);
        }
    }
    for (std::size_t x = 0; x < pre.size(); ++x)
      for (std::size_t y = x + 1; y < pre.size(); ++y)
        if (!result.compatible(pre[x], pre[y])) return false;
    for (const auto& r : info[a].rows) restrict(j, r);
    for (int v : info[a].reads)
      if (j[v].is_empty()) return false;
    return true;
  };
  auto post_image = [&](int a, const std::vector<Interval>& j, std::vector<Interval>& out) {
    out = j;
    for (int v : info[a].touched) out[v] = post_value(task.actions()[a], v, j, b);
  };
  std::vector<Interval> j, post(slots), j2, post2;
  bool converged = false;
  for (int round = 0; round < kMaxRounds && !converged; ++round) {
    converged = true;
    const bool widen = round >= kRoundsBeforeWidening;
    auto grow_all = [&](std::vector<Interval>& into, const std::vector<Interval>& value) {
      for (int v = 0; v < slots; ++v)
        if (grow(into[v], value[v], b[v], widen)) converged = false;
    };
    auto grow_touched = [&](std::vector<Interval>& into, const std::vector<Interval>& value, int a) {
      for (int v : info[a].touched)
        if (grow(into[v], value[v], b[v], widen)) converged = false;
    };
    for (int a = 0; a < actions; ++a) {
      poll.tick(1 + static_cast<std::size_t>(props) * (info[a].touched.size() + contexts.size()) / 16);
      const CompiledAction& act = task.actions()[a];
      if (!act.reachable || !pre_state(a, j)) continue;
      const auto& pre = act.precondition.positive;
      post_image(a, j, post);
      const auto& adds = info[a].adds;
      const auto& dels = info[a].certain_deletes;
      auto added = [&](int q) { return std::binary_search(adds.begin(), adds.end(), q); };
      auto kept = [&](int q) {
        return reached[q] && !added(q) && !std::binary_search(dels.begin(), dels.end(), q) && compatible_with(q, pre);
      };
      for (int q : adds) {
        if (!reached[q]) {
          reached[q] = true;
          converged = false;
        }
        grow_all(i[q], post);
      }
      // Propositions a leaves true: their sets take the new values of the slots a changes.
      if (!info[a].touched.empty())
        for (int q = 0; q < props; ++q)
          if (kept(q)) grow_touched(i[q], post, a);
      for (std::size_t c = 0; c < contexts.size(); ++c) {
        const int cp = contexts[c];
        auto reach = [&](int q) {
          if (!k_reached[c][q]) {
            k_reached[c][q] = true;
            converged = false;
          }
        };
        if (added(cp)) {
          for (int q : adds) {
            reach(q);
            grow_all(k[c][q], post);
          }
          // q true before and after a: the values of states where q and a's preconditions hold.
          for (int q = 0; q < props; ++q) {
            if (!kept(q)) continue;
            j2 = j;
            narrow(j2, i[q]);
            post_image(a, j2, post2);
            reach(q);
            grow_all(k[c][q], post2);
          }
        } else if (kept(cp)) {
          // The context held before a: the values of states where it and a's preconditions hold.
          bool ok = k_reached[c][cp];
          j2 = j;
          for (int p : pre) {
            ok = ok && k_reached[c][p];
            if (ok) narrow(j2, k[c][p]);
          }
          if (!ok) continue;
          post_image(a, j2, post2);
          for (int q : adds) {
            reach(q);
            grow_all(k[c][q], post2);
          }
          if (info[a].touched.empty()) continue;
          for (int q = 0; q < props; ++q) {
            if (!kept(q) || !k_reached[c][q]) continue;
            std::vector<Interval> j3 = j2;
            narrow(j3, k[c][q]);
            std::vector<Interval> post3;
            post_image(a, j3, post3);
            grow_touched(k[c][q], post3, a);
          }
        }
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
