#include "planner/producer_contexts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

namespace auvplan::planner {

namespace {

bool has(const std::vector<int>& sorted, int x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

Interval meet(const Interval& a, const Interval& b) {
  if (a.is_empty() || b.is_empty()) return Interval::empty();
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

}  // namespace

ProducerContexts producer_contexts(const CompiledTask& task, const ApplicationBounds& applies,
                                   const Interrupt& interrupt, std::size_t max_per_consumer, std::size_t max_columns) {
  if (applies.empty() || applies.pairs.empty()) return {};
  InterruptPoll poll(interrupt, "splitting consumers by producer");
  const auto& actions = task.actions();
  const int n = static_cast<int>(actions.size()), props = task.proposition_count(), slots = task.slots();
  if (static_cast<std::size_t>(n) * props > 50'000'000) return {};
  // Per action: applicable at all, its adds, the deletes no add restores, conditional adds, slots its cost and
  // effect values read.
  std::vector<bool> live(n);
  std::vector<std::vector<int>> adds(n), dels(n), reads(n);
  std::vector<bool> conditionally_added(props, false);
  for (int a = 0; a < n; ++a) {
    const auto& act = actions[a];
    live[a] = act.reachable && !applies.per_action[a].empty();
    adds[a] = sorted(act.effects.add);
    for (int p : act.effects.del)
      if (!has(adds[a], p)) dels[a].push_back(p);
    for (const auto& ce : act.conditional)
      for (int p : ce.effects.add) {
        conditionally_added[p] = true;
        std::erase(dels[a], p);  // a conditional add may restore it
      }
    dels[a] = sorted(dels[a]);
    std::vector<int> r = act.cost.slots();
    for (const auto& e : act.effects.numeric)
      for (int s : e.value.slots()) r.push_back(s);
    for (const auto& ce : act.conditional) {
      for (int s : ce.cost.slots()) r.push_back(s);
      for (const auto& e : ce.effects.numeric)
        for (int s : e.value.slots()) r.push_back(s);
    }
    reads[a] = sorted(std::move(r));
  }
  auto compatible_with_all = [&](int q, const std::vector<int>& pre) {
    for (int r : pre)
      if (!applies.compatible(q, r)) return false;
    return true;
  };
  // Propositions whose consumers apply right after their producers: no third action can run while p holds.
  std::vector<bool> clean(props, false);
  std::vector<std::vector<int>> producers_of(props);
  for (int a = 0; a < n; ++a)
    if (live[a])
      for (int p : adds[a]) producers_of[p].push_back(a);
  for (int p = 0; p < props; ++p) {
    if (conditionally_added[p] || !applies.compatible(p, p)) continue;
    bool ok = true;
    for (int b = 0; b < n && ok; ++b) {
      poll.tick();
      if (!live[b] || has(adds[b], p) || has(dels[b], p)) continue;  // a producer, or p false after b
      const auto& pre = actions[b].precondition.positive;
      if (compatible_with_all(p, pre)) ok = false;  // b may run while p holds and keep it
    }
    clean[p] = ok;
  }
  std::vector<std::vector<Interval>> after(n);  // values_after(t, J_t), on first use
  auto after_of = [&](int t) -> const std::vector<Interval>& {
    if (after[t].empty()) after[t] = values_after(task, t, applies.per_action[t]);
    return after[t];
  };
  // Producers of p with the same schema, the same adds and about the same values after them (the least value of
  // each slot p's consumers read, in eighths of the slot's relaxed range) form one group: y(s, group) <= the sum of
  // the group's x_t is the sum of their flow rows, and s's state after any of them is within the hull of their
  // contexts, whose least values are the members' least.
  ProducerContexts result;
  std::vector<std::vector<int>> group_of(props);  // per p, parallel to producers_of[p]
  const std::vector<Interval>& b = task.bounds();
  auto bin = [&](int v, double lo) -> long {
    if (!std::isfinite(lo)) return lo > 0 ? 1L << 40 : -(1L << 40);
    const double scale = std::max(std::abs(b[v].lo), std::abs(b[v].hi));
    if (std::isfinite(scale) && scale > 0.0) return static_cast<long>(std::floor(8.0 * lo / scale));
    return static_cast<long>(std::floor(std::log2(1.0 + std::abs(lo)))) * (lo < 0 ? -1 : 1);
  };
  for (int p = 0; p < props; ++p) {
    if (!clean[p]) continue;
    std::vector<int> key_slots;
    for (int c = 0; c < n; ++c)
      if (live[c] && has(dels[c], p) &&
          std::find(actions[c].precondition.positive.begin(), actions[c].precondition.positive.end(), p) !=
              actions[c].precondition.positive.end())
        key_slots.insert(key_slots.end(), reads[c].begin(), reads[c].end());
    key_slots = sorted(std::move(key_slots));
    if (key_slots.empty()) continue;  // no consumer to split
    std::map<std::tuple<std::string, std::vector<int>, std::vector<long>>, int> index;
    for (int t : producers_of[p]) {
      poll.tick();
      std::vector<long> bins;
      for (int v : key_slots) bins.push_back(after_of(t)[v].is_empty() ? 0 : bin(v, after_of(t)[v].lo));
      auto [it, inserted] = index.emplace(std::tuple{task.ground().actions[t].schema, adds[t], std::move(bins)},
                                          static_cast<int>(result.groups.size()));
      if (inserted) result.groups.push_back({p, {}});
      result.groups[it->second].producers.push_back(t);
      group_of[p].push_back(it->second);
    }
  }
  std::size_t columns = 0;
  for (int s = 0; s < n && columns < max_columns; ++s) {
    if (!live[s] || reads[s].empty()) continue;
    const auto& pre = actions[s].precondition.positive;
    const std::vector<Interval>& js = applies.per_action[s];
    ConsumerSplit best;
    for (int p : pre) {
      poll.tick();
      if (!clean[p] || !has(dels[s], p) || group_of[p].empty()) continue;
      std::map<int, std::vector<Interval>> hull;  // group -> hull of its compatible producers' contexts
      for (std::size_t x = 0; x < producers_of[p].size(); ++x) {
        const int t = producers_of[p][x];
        poll.tick();
        // The state right after t must satisfy s's preconditions: each added by t, or kept through t from a state
        // where t applied.
        bool fits = true;
        for (int q : pre)
          fits = fits &&
                 (has(adds[t], q) || (!has(dels[t], q) && compatible_with_all(q, actions[t].precondition.positive)));
        if (!fits) continue;
        std::vector<Interval> j = after_of(t);
        for (int v = 0; v < slots; ++v) j[v] = meet(j[v], js[v]);
        bool defined = true;
        for (int v : reads[s]) defined = defined && !j[v].is_empty();
        if (!defined) continue;
        for (int v = 0; v < slots; ++v)
          if (j[v].is_empty()) j[v] = js[v];  // not read by s: any sound bound
        auto [it, inserted] = hull.emplace(group_of[p][x], j);
        if (!inserted)
          for (int v = 0; v < slots; ++v) it->second[v] = it->second[v].hull(j[v]);
      }
      bool narrower = false;
      for (const auto& [g, j] : hull)
        for (int v : reads[s]) narrower = narrower || !(j[v] == js[v]);
      if (!narrower || hull.size() > max_per_consumer) continue;
      if (best.action >= 0 && hull.size() >= best.groups.size()) continue;
      best = ConsumerSplit{s, p, {}, {}};
      for (auto& [g, j] : hull) {
        best.groups.push_back(g);
        best.bounds.push_back(std::move(j));
      }
    }
    if (best.action < 0) continue;
    columns += best.groups.size() + 1;
    result.splits.push_back(std::move(best));
  }
  return result;
}

}  // namespace auvplan::planner
