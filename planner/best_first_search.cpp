#include "planner/best_first_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "planner/chunked_vector.hpp"
#include "planner/state_registry.hpp"

namespace auvplan::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kCheckGenerated = 4096;  // successors between memory checks, at most (and one expansion's)

struct Node {
  double g = 0.0;
  double h = 0.0;
  StateId parent = 0;
  int action = -1;
  bool closed = false;
  bool expanded = false;  // expanded at its current g (a proof log's set C); dominance closes without expanding
};

struct Entry {
  double f, h, g;
  StateId id;
  bool operator>(const Entry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return id < o.id;  // newer states first among equals (depth-first flavour)
  }
};

// "x is cheaper than bound", with a tolerance: the same plan cost reached by another order of additions must not
// count as better.
bool cheaper(double x, double bound) {
  if (std::isinf(bound)) return x < bound;
  return x < bound - 1e-9 * std::max(1.0, std::abs(bound));
}

// The expanded states and their ancestors, parents first (a node's parent may have a larger id after a reopening).
void fill_proof_log(const ChunkedVector<Node>& nodes, const StateRegistry& registry, StateId root, int slots,
                    ProofLog& log, bool complete = true) {
  // Children per parent in one array (counting sort by parent): a vector each costs an allocation per state.
  std::vector<std::size_t> first_child(nodes.size() + 1, 0);
  for (StateId id = 0; id < nodes.size(); ++id)
    if (id != root && nodes[id].action >= 0) ++first_child[nodes[id].parent + 1];
  for (std::size_t k = 1; k < first_child.size(); ++k) first_child[k] += first_child[k - 1];
  std::vector<StateId> children(first_child.back());
  {
    std::vector<std::size_t> next(first_child.begin(), first_child.end() - 1);
    for (StateId id = 0; id < nodes.size(); ++id)
      if (id != root && nodes[id].action >= 0) children[next[nodes[id].parent]++] = id;
  }
  std::vector<bool> needed(nodes.size(), false);
  needed[root] = true;
  std::size_t listed = 1;
  for (StateId id = 0; id < nodes.size(); ++id) {
    if (!nodes[id].expanded) continue;
    for (StateId a = id; !needed[a]; a = nodes[a].parent) {  // parent g < child g: no cycles
      needed[a] = true;
      ++listed;
    }
  }
  std::vector<std::int64_t> index(nodes.size(), -1);
  std::vector<StateId> queue{root};
  queue.reserve(listed);
  log.entries.reserve(log.entries.size() + listed);
  log.slots = slots;
  log.values.reserve(log.values.size() + listed * static_cast<std::size_t>(slots));
  StateBuffer state;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const StateId id = queue[q];
    ProofLogEntry e;
    e.parent = id == root ? -1 : index[nodes[id].parent];
    e.action = id == root ? -1 : nodes[id].action;
    e.g = nodes[id].g;
    e.expanded = nodes[id].expanded;
    const StateView v = registry.read(id, state);
    log.values.insert(log.values.end(), v.values, v.values + slots);
    index[id] = static_cast<std::int64_t>(log.entries.size());
    log.entries.push_back(e);
    for (std::size_t k = first_child[id]; k < first_child[id + 1]; ++k)
      if (needed[children[k]]) queue.push_back(children[k]);
  }
  log.complete = complete;
}

}  // namespace

BestFirstOutcome best_first_search(const CompiledTask& task, Heuristic& heuristic, const BestFirstOptions& options,
                                   Budget& budget, const PlanCallback& on_plan) {
  BestFirstOutcome out;
  const bool monotone = task.monotone_cost();
  const bool prune_h = options.prune_with_h && monotone;
  // Bound in g-space: plan metric value = metric_value(g); metric_value is g + M(s0) (negated for maximize, which the
  // min-form accounts for), so compare g-values: bound_g = the g of a plan with metric value `bound`.
  const double m0 = task.metric_value(0.0);
  const bool maximize = task.cost_model().has_metric && !task.cost_model().minimize;
  auto g_of = [&](double metric) { return maximize ? m0 - metric : metric - m0; };
  double bound_g = options.incumbent ? g_of(*options.incumbent) : kInf;

  StateRegistry registry(task.words(), task.slots());
  ChunkedVector<Node> nodes;
  // The priority queue with its entries readable: the lower bound at a stop is the least f among them.
  struct Open : std::priority_queue<Entry, std::vector<Entry>, std::greater<>> {
    MemoryUse memory(std::size_t max_new) const { return vector_use(c, max_new); }
    double least_f() const {
      double f = kInf;
      for (const Entry& e : c) f = std::min(f, e.f);
      return f;
    }
    // The least g among entries that are not stale (as the loop below skips them).
    double least_live_g(const ChunkedVector<Node>& nodes) const {
      double g = kInf;
      for (const Entry& e : c) {
        const Node& n = nodes[e.id];
        if (e.g > n.g || (n.closed && e.g >= n.g)) continue;
        g = std::min(g, e.g);
      }
      return g;
    }
  } open;
  // Only an A* from the initial state with admissible pruning proves bounds (f = g + h with h admissible).
  const bool proves_bounds = options.prune_with_h && monotone && options.prefix.empty() && options.g_weight == 1.0 &&
                             options.h_weight == 1.0 && heuristic.admissible();
  // A stop before the space is exhausted: the bound the open list (and an interrupted expansion's f) still proves.
  auto stop_bound = [&](double interrupted_f = kInf) {
    if (proves_bounds) out.lower_bound_g = std::min(open.least_f(), interrupted_f);
  };
  std::vector<int> applicable;
  std::vector<Word> succ_bits(task.words());
  std::vector<double> succ_values(task.slots());
  const StateView succ{succ_bits.data(), succ_values.data()};
  StateBuffer expanding;            // the state expanded
  DecodedStateCache<256> compared;  // states compared with a new state for dominance
  ApplyScratch scratch;

  auto trace = [&](StateId id) {
    std::vector<int> plan;
    while (nodes[id].action >= 0) {
      plan.push_back(nodes[id].action);
      id = nodes[id].parent;
    }
    plan.insert(plan.end(), options.prefix.rbegin(), options.prefix.rend());
    std::reverse(plan.begin(), plan.end());
    return plan;
  };
  // Records a goal state reached with cost g; true if it improved the incumbent.
  auto record = [&](StateId id, double g) {
    if (!cheaper(g, bound_g)) return false;
    Plan p;
    p.actions = trace(id);
    const auto cost = replay(task, p.actions);
    if (!cost) return false;  // cannot happen for a consistent task; never report an unreplayable plan
    p.cost = *cost;
    const double pg = g_of(p.cost);
    if (!cheaper(pg, bound_g)) return false;
    bound_g = pg;
    out.best = p;
    if (on_plan) on_plan(p);
    return true;
  };
  // Dominance: the states by key (propositions and unordered slots), latest last.
  const NumericDominance* dominance =
      options.dominance && options.dominance->enabled() && monotone ? options.dominance : nullptr;
  std::unordered_map<std::uint64_t, std::vector<StateId>> same_key;
  std::size_t same_key_entries = 0, same_key_longest = 0;
  // The latest dominance_window states of a key are the ones compared.
  auto window_start = [&](const std::vector<StateId>& ids) {
    return ids.size() > options.dominance_window ? ids.size() - options.dominance_window : std::size_t{0};
  };
  auto dominated = [&](std::uint64_t key, const Word* bits, const double* values, double g) {
    const auto it = same_key.find(key);
    if (it == same_key.end()) return false;
    const std::vector<StateId>& ids = it->second;
    const std::size_t first = window_start(ids);
    for (std::size_t k = ids.size(); k-- > first;) {
      const StateView t = compared.get(registry, ids[k]);
      if (!cheaper(g, nodes[ids[k]].g) && dominance->dominates(t.bits, t.values, bits, values)) return true;
    }
    return false;
  };
  // Files a new state (`s`, its words and values) under its key and closes the open states it dominates at no
  // smaller g.
  auto file = [&](std::uint64_t key, StateId id, StateView s) {
    std::vector<StateId>& ids = same_key[key];
    for (std::size_t k = window_start(ids); k < ids.size(); ++k) {
      Node& other = nodes[ids[k]];
      if (other.closed || cheaper(other.g, nodes[id].g)) continue;
      const StateView o = compared.get(registry, ids[k]);
      if (dominance->dominates(s.bits, s.values, o.bits, o.values)) {
        other.closed = true;  // its queue entries are stale now; a cheaper path to it reopens it
        ++budget.dominance_pruned;
      }
    }
    ids.push_back(id);
    ++same_key_entries;
    same_key_longest = std::max(same_key_longest, ids.size());
  };
  // The memory of the lists if at most `max_new` states are generated (and queued) before the next check.
  auto memory = [&](std::size_t max_new) {
    MemoryUse use = registry.memory(max_new);
    use += nodes.memory(max_new);
    use += open.memory(max_new);
    if (dominance) {
      // Estimated: a hash node per key (64 bytes, the allocator's included), the keys' vectors (at most twice their
      // entries), the buckets; growth: new keys and entries, the longest vector's doubling, a rehash.
      use.held +=
          same_key.size() * 64 + same_key_entries * sizeof(StateId) * 2 + same_key.bucket_count() * sizeof(void*);
      use.growth +=
          max_new * (64 + 2 * sizeof(StateId)) + 2 * std::bit_ceil(same_key_longest + max_new) * sizeof(StateId);
      std::size_t buckets = same_key.bucket_count();
      const auto keys = static_cast<double>(same_key.size() + max_new);
      if (keys > static_cast<double>(buckets) * same_key.max_load_factor()) {
        while (keys > static_cast<double>(buckets) * same_key.max_load_factor()) buckets = 2 * buckets + 1;
        use.growth += 2 * buckets * sizeof(void*);
      }
    }
    return use;
  };
  auto bytes = [&] { return memory(0).held; };
  // The memory is checked every 256 expansions, and at the first expansion after kCheckGenerated successors since the
  // last check: at most that many and one expansion's (at most every action) before the next, nor more than 256
  // expansions'.
  const std::size_t actions = std::max<std::size_t>(task.actions().size(), 1),
                    max_new_per_check = std::min(kCheckGenerated + actions, 256 * actions);
  std::uint64_t generated_at_check = budget.generated;

  std::vector<Word> root_bits = task.initial_bits();
  std::vector<double> root_values = task.initial_values();
  double root_g = 0.0;
  for (int a : options.prefix) {
    double c = 0.0;
    if (!task.applicable(a, root_bits.data(), root_values.data()) ||
        !task.apply(a, root_bits.data(), root_values.data(), succ_bits.data(), succ_values.data(), c, scratch))
      return out;  // not a prefix of any plan: nothing below it
    root_g += c;
    root_bits.swap(succ_bits);
    root_values.swap(succ_values);
  }
  // Not a structured binding: the stop's log lambda below captures it (clang 14 refuses a captured binding).
  const auto root = registry.insert(root_bits.data(), root_values.data()).first;
  nodes.push_back({});
  nodes[root].g = root_g;
  const StateView root_view{root_bits.data(), root_values.data()};
  if (dominance) file(dominance->key(root_bits.data(), root_values.data()), root, root_view);
  nodes[root].h = prune_h ? heuristic.evaluate(root_view, bound_g - root_g) : heuristic.evaluate(root_view);
  if (task.is_goal(root_view.bits, root_view.values)) {
    record(root, root_g);
    if (options.stop_at_first && out.best) {
      out.end = BestFirstOutcome::End::FirstPlan;
      return out;
    }
  }
  // Proof logging (proof_log.hpp): only where every state not expanded at exhaustion has g >= the bound.
  // Dominance pruning is covered: the checker finds a dominating expanded state itself (its own relation).
  const bool logs = options.proof_log != nullptr && monotone && options.prefix.empty() && heuristic.name() == "blind";
  if (options.proof_log) *options.proof_log = ProofLog{};
  if (monotone && !cheaper(root_g + (prune_h ? nodes[root].h : 0.0), bound_g)) {
    if (logs) fill_proof_log(nodes, registry, root, task.slots(), *options.proof_log);
    return out;
  }
  if (std::isfinite(nodes[root].h))
    open.push({options.g_weight * root_g + options.h_weight * nodes[root].h, nodes[root].h, root_g, root});
  // A stop by the time or expansion limit (not memory: the log would need more), for the claim "bound"
  // (proof_log.hpp): the expanded states, and the least g of a state not expanded: in the open list (stale entries
  // left out: a cheaper entry of the same state, or the state closed: expanded, or dominated by a state with no
  // greater g, itself expanded or open), pruned by g + h or dead by h (pruned_g), the interrupted expansion's, the
  // incumbent's. Any admissible heuristic: the checker justifies the frontier with its own bound on h, not this one.
  const bool logs_stop = options.proof_log != nullptr && proves_bounds;
  double pruned_g = kInf;
  auto log_stop = [&](double interrupted_g = kInf) {
    if (!logs_stop) return;
    fill_proof_log(nodes, registry, root, task.slots(), *options.proof_log, false);
    options.proof_log->stopped_bound_g = std::min({open.least_live_g(nodes), pruned_g, interrupted_g, bound_g});
  };

  std::uint64_t ticks = 0, expanded_here = 0;
  while (!open.empty()) {
    if (budget.out_of_time()) {
      out.end = BestFirstOutcome::End::Timeout;
      stop_bound();
      log_stop();
      break;
    }
    if (budget.out_of_expansions() || expanded_here >= options.max_expansions) {
      out.end = BestFirstOutcome::End::NodeLimit;
      stop_bound();
      log_stop();
      break;
    }
    if ((++ticks & 255U) == 0 || budget.generated - generated_at_check >= kCheckGenerated) {
      generated_at_check = budget.generated;
      const MemoryUse use = memory(max_new_per_check);
      const std::size_t b = use.held;
      budget.peak_bytes = std::max(budget.peak_bytes, b);
      budget.note_states(registry.size(), registry.bytes());
      // Stop while the containers' growth before the next check (a full one doubles) would still fit, so the search
      // never holds more than the limit.
      if (budget.out_of_memory(use)) {
        out.end = BestFirstOutcome::End::Memory;
        stop_bound();
        break;
      }
    }
    const Entry e = open.top();
    open.pop();
    Node& n = nodes[e.id];
    if (e.g > n.g || (n.closed && e.g >= n.g)) continue;  // stale entry
    if (monotone && !cheaper(n.g + (prune_h ? n.h : 0.0), bound_g)) {
      pruned_g = std::min(pruned_g, n.g);
      continue;
    }
    const StateView s = registry.read(e.id, expanding);
    if (monotone && task.is_goal(s.bits, s.values)) continue;  // extensions cannot be cheaper
    n.closed = true;
    n.expanded = true;
    ++budget.expanded;
    ++expanded_here;
    const double g = n.g;
    task.applicable_actions(s.bits, s.values, applicable);
    for (int a : applicable) {
      double cost = 0.0;
      if (!task.apply(a, s.bits, s.values, succ_bits.data(), succ_values.data(), cost, scratch)) continue;
      ++budget.generated;
      const double ng = g + cost;
      if (monotone && !cheaper(ng, bound_g)) continue;
      std::uint64_t key = 0;  // of a state the registry does not hold yet (the dominance check needs it twice)
      if (dominance && !registry.contains(succ_bits.data(), succ_values.data())) {
        key = dominance->key(succ_bits.data(), succ_values.data());
        if (dominated(key, succ_bits.data(), succ_values.data(), ng)) {
          ++budget.dominance_pruned;
          continue;
        }
      }
      const auto [sid, is_new] = registry.insert(succ_bits.data(), succ_values.data());
      if (is_new) {
        nodes.push_back({ng, 0.0, e.id, a, false, false});
        if (dominance) file(key, sid, succ);
      } else {
        Node& old = nodes[sid];
        if (monotone && std::isinf(old.h) && cheaper(ng, old.g)) pruned_g = std::min(pruned_g, ng);
        if (!monotone || std::isinf(old.h) || !cheaper(ng, old.g)) continue;
        old.g = ng;
        old.parent = e.id;
        old.action = a;
        old.closed = false;
        old.expanded = false;
      }
      const bool goal = task.is_goal(succ_bits.data(), succ_values.data());
      if (goal && record(sid, ng) && options.stop_at_first) {
        out.end = BestFirstOutcome::End::FirstPlan;
        return out;
      }
      if (goal && monotone) continue;
      if (is_new) {
        nodes[sid].h = prune_h ? heuristic.evaluate(succ, bound_g - ng) : heuristic.evaluate(succ);
        // One expansion may evaluate hundreds of successors with a costly heuristic (block-grouping: ~0.1 s each):
        // the time limit is checked after every evaluation, not only per expansion.
        if (budget.out_of_time()) {
          nodes[sid].closed = true;  // not queued: the search ends here
          out.end = BestFirstOutcome::End::Timeout;
          // The rest of this expansion's successors are not queued: the expanded state's own f still bounds them.
          stop_bound(g + nodes[e.id].h);
          log_stop(g);
          budget.peak_bytes = std::max(budget.peak_bytes, bytes());
          return out;
        }
        if (std::isinf(nodes[sid].h)) {
          pruned_g = std::min(pruned_g, ng);
          continue;
        }
      }
      const double h = nodes[sid].h;
      if (prune_h && !cheaper(ng + h, bound_g)) {
        pruned_g = std::min(pruned_g, ng);
        continue;
      }
      open.push({options.g_weight * ng + options.h_weight * h, h, ng, sid});
    }
  }
  budget.peak_bytes = std::max(budget.peak_bytes, bytes());
  if (logs && out.end == BestFirstOutcome::End::Exhausted) {
    fill_proof_log(nodes, registry, root, task.slots(), *options.proof_log);
  } else if (out.end == BestFirstOutcome::End::Exhausted) {
    log_stop();  // another heuristic's pruning: only the claim "bound" (the least pruned g, or the incumbent's)
  }
  return out;
}

}  // namespace auvplan::planner
