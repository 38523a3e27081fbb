#include "planner/lazy_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include "planner/chunked_vector.hpp"
#include "planner/group_queue.hpp"
#include "planner/state_registry.hpp"

namespace auvplan::planner {

namespace {

constexpr std::size_t kCheckGenerated = 4096;  // successors between memory checks, at most (and one step's)

struct Node {
  StateId parent = 0;
  int action = -1;  // -1: the root
};

// Eager: the evaluated state `parent` (action -1), queued with its own h; among equal keys the newest state first
// (ids grow). The lazy lists (GroupQueue) hold the successor by `action` of `parent`, not evaluated yet, queued with
// the parent's h, in the same order: among equal keys the newest parent first, its successors in the order of their
// actions.
struct Entry {
  double key;
  StateId parent;
  int action;
  bool operator>(const Entry& o) const {
    if (key != o.key) return key > o.key;
    if (parent != o.parent) return parent < o.parent;
    return action > o.action;
  }
};

// Entries are distinct (an evaluated state once), so the order is total and any binary heap pops the same sequence;
// in blocks, a list of millions never doubles.
using Queue = ChunkedHeap<Entry>;

// One greedy best-first search, advanced one expansion at a time (see the header for the two modes).
class GreedyEngine {
 public:
  enum class Step { Continue, Plan, Exhausted, Timeout };

  GreedyEngine(const CompiledTask& task, Heuristic& heuristic, bool lazy, const GreedyOptions& options)
      : task_(task),
        heuristic_(heuristic),
        lazy_(lazy),
        options_(options),
        registry_(task.words(), task.slots()),
        preferred_(task.actions().size(), 0),
        succ_bits_(task.words()),
        succ_values_(task.slots()) {}

  Step step(Budget& budget, BestFirstOutcome& out, const PlanCallback& on_plan) {
    if (!started_) {
      started_ = true;
      const StateView root{task_.initial_bits().data(), task_.initial_values().data()};
      registry_.insert(root.bits, root.values);
      nodes_.push_back({});
      if (goal(0, root, out, on_plan)) return Step::Plan;
      const double h = heuristic_.evaluate(root);
      if (std::isinf(h)) return Step::Exhausted;
      if (lazy_) {
        expand_lazy(0, h, budget);
      } else {
        open_.push({h, 0, -1});
      }
      return Step::Continue;
    }
    return lazy_ ? step_lazy(budget, out, on_plan) : step_eager(budget, out, on_plan);
  }

  // The memory of its lists if it takes all of at most `steps` steps, of at most `successors` successors in all,
  // before the next check: one new state per lazy step (and at most `successors` queued in each list), a state per
  // successor of an eager step.
  MemoryUse memory(std::size_t steps, std::size_t successors) const {
    const std::size_t states = lazy_ ? steps : successors;
    MemoryUse use = registry_.memory(states);
    use += nodes_.memory(states);
    use += open_.memory(lazy_ ? 0 : successors);
    // A lazy step queues one group in each list.
    use += lazy_open_[0].memory(lazy_ ? successors : 0, lazy_ ? steps : 0);
    use += lazy_open_[1].memory(lazy_ ? successors : 0, lazy_ ? steps : 0);
    use.held += preferred_.capacity();
    return use;
  }
  std::size_t bytes() const { return memory(0, 0).held; }
  std::size_t states() const { return registry_.size(); }
  std::size_t state_bytes() const { return registry_.bytes(); }

  std::size_t actions() const { return task_.actions().size(); }
  double seconds = 0.0;  // time spent in step(), kept by the portfolio

 private:
  std::vector<int> trace(StateId id) const {
    std::vector<int> plan;
    while (nodes_[id].action >= 0) {
      plan.push_back(nodes_[id].action);
      id = nodes_[id].parent;
    }
    std::reverse(plan.begin(), plan.end());
    return plan;
  }

  // Records the plan to `id` if it is a goal state (`s`, its words and values).
  bool goal(StateId id, StateView s, BestFirstOutcome& out, const PlanCallback& on_plan) const {
    if (!task_.is_goal(s.bits, s.values)) return false;
    Plan p;
    p.actions = trace(id);
    const auto cost = replay(task_, p.actions);
    if (!cost) return false;  // cannot happen for a consistent task; never report an unreplayable plan
    p.cost = *cost;
    out.best = p;
    if (on_plan) on_plan(p);
    return true;
  }

  // The words and values of state `id`, decoded once for the successors of the same parent.
  StateView state(StateId id) { return decoded_.get(registry_, id); }
  // The successor generated last: succ_bits_ and succ_values_.
  StateView successor() const { return {succ_bits_.data(), succ_values_.data()}; }

  // Generates the successor of `parent` by `action` (into successor()); the new state's id, or nothing for an
  // inapplicable action or a state generated before.
  std::optional<StateId> generate(StateId parent, int action) {
    const StateView s = state(parent);
    double cost = 0.0;
    if (!task_.apply(action, s.bits, s.values, succ_bits_.data(), succ_values_.data(), cost, scratch_)) return {};
    const auto [id, is_new] = registry_.insert(succ_bits_.data(), succ_values_.data());
    if (!is_new) return {};
    nodes_.push_back({parent, action});
    return id;
  }

  // Queues the successors of the evaluated state `id` with its h, preferred ones in both lists; successors already
  // visited (in the registry) are not queued.
  void expand_lazy(StateId id, double h, Budget& budget) {
    ++budget.expanded;
    if (h < best_h_) {
      best_h_ = h;
      priority_[1] -= options_.boost;  // progress: the preferred list gets extra turns
    }
    relaxed_plan_.clear();
    const bool use_preferred = options_.preferred_operators && heuristic_.relaxed_plan_actions(relaxed_plan_);
    for (int a : relaxed_plan_) preferred_[a] = 1;
    const StateView s = state(id);
    task_.applicable_actions(s.bits, s.values, applicable_);
    queued_[0].clear();
    queued_[1].clear();
    for (int a : applicable_) {
      double cost = 0.0;
      if (!task_.apply(a, s.bits, s.values, succ_bits_.data(), succ_values_.data(), cost, scratch_) ||
          registry_.contains(succ_bits_.data(), succ_values_.data()))
        continue;
      ++budget.generated;
      queued_[0].push_back(a);
      if (use_preferred && preferred_[a]) queued_[1].push_back(a);
    }
    for (int a : relaxed_plan_) preferred_[a] = 0;
    lazy_open_[0].push_group(h, id, queued_[0]);  // ids grow: each group's parent is the greatest so far
    lazy_open_[1].push_group(h, id, queued_[1]);
  }

  Step step_lazy(Budget& budget, BestFirstOutcome& out, const PlanCallback& on_plan) {
    if (lazy_open_[0].empty() && lazy_open_[1].empty()) return Step::Exhausted;
    const int q = lazy_open_[0].empty() || (!lazy_open_[1].empty() && priority_[1] < priority_[0]) ? 1 : 0;
    ++priority_[q];
    const GroupQueue::Entry e = lazy_open_[q].top();
    lazy_open_[q].pop();
    const auto id = generate(e.parent, e.action);
    if (!id) return Step::Continue;
    if (goal(*id, successor(), out, on_plan)) return Step::Plan;
    const double h = heuristic_.evaluate(successor());
    if (!std::isinf(h)) expand_lazy(*id, h, budget);  // else a dead end
    return Step::Continue;
  }

  Step step_eager(Budget& budget, BestFirstOutcome& out, const PlanCallback& on_plan) {
    if (open_.empty()) return Step::Exhausted;
    const Entry e = open_.top();
    open_.pop();
    ++budget.expanded;
    {
      const StateView s = state(e.parent);
      task_.applicable_actions(s.bits, s.values, applicable_);
    }
    budget.generated += applicable_.size();
    for (std::size_t i = 0; i < applicable_.size(); ++i) {
      const auto id = generate(e.parent, applicable_[i]);
      if (!id) continue;
      if (goal(*id, successor(), out, on_plan)) return Step::Plan;
      const double h = heuristic_.evaluate(successor());
      if (!std::isinf(h)) open_.push({h, *id, -1});
      // One expansion may evaluate hundreds of successors with a costly heuristic: the time limit is checked after
      // every evaluation. The rest of this expansion is lost, but the search ends here anyway.
      if (budget.out_of_time()) return Step::Timeout;
    }
    return Step::Continue;
  }

  const CompiledTask& task_;
  Heuristic& heuristic_;
  bool lazy_;
  GreedyOptions options_;
  StateRegistry registry_;
  ChunkedVector<Node> nodes_;
  Queue open_;                  // eager
  GroupQueue lazy_open_[2];     // lazy: 0 every successor, 1 successors by a preferred operator
  std::vector<int> queued_[2];  // an expansion's actions queued in each
  int priority_[2] = {0, 0};
  std::vector<int> applicable_, relaxed_plan_;
  std::vector<char> preferred_;
  std::vector<Word> succ_bits_;
  std::vector<double> succ_values_;
  DecodedStateCache<1> decoded_;
  ApplyScratch scratch_;
  double best_h_ = std::numeric_limits<double>::infinity();
  bool started_ = false;
};

BestFirstOutcome run(std::vector<std::unique_ptr<GreedyEngine>>& engines, const GreedyOptions& options, Budget& budget,
                     const PlanCallback& on_plan) {
  BestFirstOutcome out;
  using End = BestFirstOutcome::End;
  const std::uint64_t start_expanded = budget.expanded;
  // Checked every 256 steps, and at the first step after kCheckGenerated successors since the last check: at most
  // that many and one step's (at most every action) before the next, nor more than 256 steps', all in any one engine.
  auto memory = [&](std::size_t steps, std::size_t successors) {
    MemoryUse use;
    for (const auto& e : engines) use += e->memory(steps, successors);
    return use;
  };
  auto bytes = [&] { return memory(0, 0).held; };
  const std::size_t actions = std::max<std::size_t>(engines.empty() ? 1 : engines.front()->actions(), 1),
                    max_successors = std::min(kCheckGenerated + actions, 256 * actions);
  std::uint64_t generated_at_check = budget.generated;
  const bool timed = engines.size() > 1;
  for (std::uint64_t ticks = 0;; ++ticks) {
    if (budget.out_of_time()) {
      out.end = End::Timeout;
      break;
    }
    if (budget.out_of_expansions() || budget.expanded - start_expanded >= options.max_expansions) {
      out.end = End::NodeLimit;
      break;
    }
    if ((ticks & 255U) == 0 || budget.generated - generated_at_check >= kCheckGenerated) {
      generated_at_check = budget.generated;
      const MemoryUse use = memory(256, max_successors);
      const std::size_t b = use.held;
      budget.peak_bytes = std::max(budget.peak_bytes, b);
      std::uint64_t states = 0;
      std::size_t state_bytes = 0;
      for (const auto& e : engines) {
        states += e->states();
        state_bytes += e->state_bytes();
      }
      budget.note_states(states, state_bytes);
      if (budget.out_of_memory(use)) {  // the containers' growth before the next check would not fit
        out.end = End::Memory;
        break;
      }
    }
    GreedyEngine& engine = **std::min_element(engines.begin(), engines.end(),
                                              [](const auto& a, const auto& b) { return a->seconds < b->seconds; });
    const auto t0 = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    const auto step = engine.step(budget, out, on_plan);
    if (timed) engine.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (step == GreedyEngine::Step::Plan) {
      out.end = End::FirstPlan;
      break;
    }
    if (step == GreedyEngine::Step::Exhausted) {
      out.end = End::Exhausted;  // a complete search: the task is unsolvable
      break;
    }
    if (step == GreedyEngine::Step::Timeout) {
      out.end = End::Timeout;
      break;
    }
  }
  budget.peak_bytes = std::max(budget.peak_bytes, bytes());
  return out;
}

}  // namespace

BestFirstOutcome lazy_greedy_search(const CompiledTask& task, Heuristic& heuristic, const GreedyOptions& options,
                                    Budget& budget, const PlanCallback& on_plan) {
  std::vector<std::unique_ptr<GreedyEngine>> engines;
  engines.push_back(std::make_unique<GreedyEngine>(task, heuristic, true, options));
  return run(engines, options, budget, on_plan);
}

BestFirstOutcome eager_greedy_search(const CompiledTask& task, Heuristic& heuristic, const GreedyOptions& options,
                                     Budget& budget, const PlanCallback& on_plan) {
  std::vector<std::unique_ptr<GreedyEngine>> engines;
  engines.push_back(std::make_unique<GreedyEngine>(task, heuristic, false, options));
  return run(engines, options, budget, on_plan);
}

BestFirstOutcome greedy_portfolio(const CompiledTask& task, Heuristic& eager, Heuristic& lazy,
                                  const GreedyOptions& options, Budget& budget, const PlanCallback& on_plan) {
  std::vector<std::unique_ptr<GreedyEngine>> engines;
  engines.push_back(std::make_unique<GreedyEngine>(task, eager, false, options));
  engines.push_back(std::make_unique<GreedyEngine>(task, lazy, true, options));
  return run(engines, options, budget, on_plan);
}

}  // namespace auvplan::planner
