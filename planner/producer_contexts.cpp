#include "planner/producer_contexts.hpp"

#include <algorithm>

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

std::vector<ConsumerSplit> producer_contexts(const CompiledTask& task, const ApplicationBounds& applies,
                                             const Interrupt& interrupt, std::size_t max_per_consumer,
                                             std::size_t max_columns) {
  std::vector<ConsumerSplit> splits;
  if (applies.empty() || applies.pairs.empty()) return splits;
  InterruptPoll poll(interrupt, "splitting consumers by producer");
  const auto& actions = task.actions();
  const int n = static_cast<int>(actions.size()), props = task.proposition_count(), slots = task.slots();
  if (static_cast<std::size_t>(n) * props > 50'000'000) return splits;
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
  std::size_t columns = 0;
  for (int s = 0; s < n && columns < max_columns; ++s) {
    if (!live[s] || reads[s].empty()) continue;
    const auto& pre = actions[s].precondition.positive;
    const std::vector<Interval>& js = applies.per_action[s];
    ConsumerSplit best;
    for (int p : pre) {
      poll.tick();
      if (!clean[p] || !has(dels[s], p)) continue;
      ConsumerSplit split{s, p, {}, {}};
      bool narrower = false;
      for (int t : producers_of[p]) {
        poll.tick();
        // The state right after t must satisfy s's preconditions: each added by t, or kept through t from a state
        // where t applied.
        bool fits = true;
        for (int q : pre)
          fits = fits &&
                 (has(adds[t], q) || (!has(dels[t], q) && compatible_with_all(q, actions[t].precondition.positive)));
        if (!fits) continue;
        std::vector<Interval> j = values_after(task, t, applies.per_action[t]);
        for (int v = 0; v < slots; ++v) j[v] = meet(j[v], js[v]);
        bool defined = true;
        for (int v : reads[s]) {
          defined = defined && !j[v].is_empty();
          if (defined && !(j[v] == js[v])) narrower = true;
        }
        if (!defined) continue;
        for (int v = 0; v < slots; ++v)
          if (j[v].is_empty()) j[v] = js[v];  // not read by s: any sound bound
        split.producers.push_back(t);
        split.bounds.push_back(std::move(j));
      }
      if (!narrower || split.producers.size() > max_per_consumer) continue;
      if (best.action < 0 || split.producers.size() < best.producers.size()) best = std::move(split);
    }
    if (best.action < 0) continue;
    columns += best.producers.size() + 1;
    splits.push_back(std::move(best));
  }
  return splits;
}

}  // namespace auvplan::planner
