#include "planner/plan_improvement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace auvplan::planner {

namespace {

// The search's tolerance: the same cost reached by another order of additions is not an improvement.
bool cheaper(double x, double bound) { return x < bound - 1e-9 * std::max(1.0, std::abs(bound)); }

class Improver {
public:
  Improver(const CompiledTask& task, const Budget& budget, PlanImprovementStats& stats)
      : task_(task), budget_(budget), stats_(stats), words_(task.words()), slots_(task.slots()),
        monotone_(task.monotone_cost()), cur_bits_(words_), next_bits_(words_), cur_values_(slots_),
        next_values_(slots_), mid_bits_(words_), mid_values_(slots_) {}

  Plan run(const Plan& start, const PlanCallback& on_plan) {
    Plan best = start;
    plan_ = start.actions;
    if (!rebuild(0)) return best;  // not a valid plan: leave it alone
    bool improved = true;
    while (improved && !timed_out_) {
      improved = false;
      // One sweep of eliminations, reported once (a long plan may lose hundreds of detours one by one).
      for (std::size_t i = 0; i < plan_.size() && !timed_out_;) {
        if (eliminate_at(i))
          improved = true;
        else
          ++i;
      }
      if (improved) report(best, on_plan);
      for (std::size_t i = 0; i < plan_.size() && !timed_out_;) {
        if (improve_at(i, false)) {
          improved = true;
          report(best, on_plan);
        } else {
          ++i;
        }
      }
      if (improved) continue;
      for (std::size_t i = 0; i < plan_.size() && !timed_out_; ++i) {
        if (improve_at(i, true)) {
          improved = true;
          report(best, on_plan);
          break;  // back to the cheaper single-step moves
        }
      }
      if (improved || timed_out_) continue;
      if (improve_two_substitutions()) {
        improved = true;
        report(best, on_plan);
      }
    }
    return best;
  }

private:
  const Word* bits(std::size_t k) const { return states_bits_.data() + k * words_; }
  const double* values(std::size_t k) const { return states_values_.data() + k * slots_; }
  double total() const { return g_.back(); }

  // Recomputes the states after step `from` onwards; false if the plan does not replay to the goal.
  bool rebuild(std::size_t from) {
    const std::size_t n = plan_.size();
    if (from == 0) {
      states_bits_.assign(task_.initial_bits().begin(), task_.initial_bits().end());
      states_values_.assign(task_.initial_values().begin(), task_.initial_values().end());
      g_.assign(1, 0.0);
    }
    states_bits_.resize((n + 1) * words_);
    states_values_.resize((n + 1) * slots_);
    g_.resize(n + 1);
    for (std::size_t k = from; k < n; ++k) {
      double c = 0.0;
      if (!task_.applicable(plan_[k], bits(k), values(k))) return false;
      if (!task_.apply(plan_[k], bits(k), values(k), states_bits_.data() + (k + 1) * words_,
                       states_values_.data() + (k + 1) * slots_, c, scratch_))
        return false;
      g_[k + 1] = g_[k] + c;
    }
    return task_.is_goal(bits(n), values(n));
  }

  // Greedy action elimination (Nakhost & Mueller 2010): without step i, the rest is replayed skipping every step
  // that is no longer applicable (a truck's drive back after its drive there was removed); taken when the goal
  // still holds and the plan is cheaper. It removes detours whose steps are far apart, which the moves on one or
  // two consecutive steps cannot.
  bool eliminate_at(std::size_t i) {
    // Each call replays the whole rest of the plan: the clock is read every time (a 50 000-step plan would
    // otherwise replay 12.8 million steps between two reads).
    ++stats_.evaluated;
    if (budget_.out_of_time()) {
      timed_out_ = true;
      return false;
    }
    std::copy(bits(i), bits(i) + words_, cur_bits_.begin());
    std::copy(values(i), values(i) + slots_, cur_values_.begin());
    double g = g_[i];
    kept_.assign(plan_.begin(), plan_.begin() + static_cast<std::ptrdiff_t>(i));
    for (std::size_t k = i + 1; k < plan_.size(); ++k) {
      double c = 0.0;
      if (!task_.applicable(plan_[k], cur_bits_.data(), cur_values_.data())) continue;
      if (!task_.apply(plan_[k], cur_bits_.data(), cur_values_.data(), next_bits_.data(), next_values_.data(), c,
                       scratch_))
        continue;
      g += c;
      cur_bits_.swap(next_bits_);
      cur_values_.swap(next_values_);
      kept_.push_back(plan_[k]);
    }
    if (!task_.is_goal(cur_bits_.data(), cur_values_.data()) || !cheaper(g, total())) return false;
    plan_.swap(kept_);
    return rebuild(i);
  }

  // Like evaluate (from the state (b, v), `head` then steps [j, n)), ignoring cost and goal: true when every step
  // is applicable.
  bool executable(const Word* b, const double* v, const int* head, int head_len, std::size_t j) {
    if ((++stats_.evaluated & 255U) == 0 && budget_.out_of_time()) timed_out_ = true;
    std::copy(b, b + words_, cur_bits_.begin());
    std::copy(v, v + slots_, cur_values_.begin());
    auto step = [&](int a) {
      double c = 0.0;
      if (!task_.applicable(a, cur_bits_.data(), cur_values_.data())) return false;
      if (!task_.apply(a, cur_bits_.data(), cur_values_.data(), next_bits_.data(), next_values_.data(), c, scratch_))
        return false;
      cur_bits_.swap(next_bits_);
      cur_values_.swap(next_values_);
      return true;
    };
    for (int k = 0; k < head_len; ++k)
      if (!step(head[k])) return false;
    for (std::size_t k = j; k < plan_.size(); ++k)
      if (!step(plan_[k])) return false;
    return true;
  }

  // Two simultaneous single-step substitutions at steps i < k, each of which alone keeps the plan executable (it
  // may miss the goal or cost more alone: e.g. one step made cheaper and a later one made more useful). The best
  // such pair is applied; true if it makes the plan cheaper.
  bool improve_two_substitutions() {
    const std::size_t n = plan_.size();
    std::vector<std::vector<int>> keep(n);  // substitutes of step i that keep the plan executable
    for (std::size_t i = 0; i < n && !timed_out_; ++i) {
      task_.applicable_actions(bits(i), values(i), first_);
      for (int a : first_)
        if (a != plan_[i] && executable(bits(i), values(i), &a, 1, i + 1)) keep[i].push_back(a);
    }
    double best = total();
    std::vector<int> best_plan;
    std::vector<int> head;
    for (std::size_t i = 0; i < n && !timed_out_; ++i) {
      for (std::size_t k = i + 1; k < n && !timed_out_; ++k) {
        for (int a : keep[i]) {
          for (int b : keep[k]) {
            head.assign(plan_.begin() + static_cast<std::ptrdiff_t>(i), plan_.begin() + static_cast<std::ptrdiff_t>(k + 1));
            head.front() = a;
            head.back() = b;
            const auto g = evaluate(bits(i), values(i), g_[i], head.data(), static_cast<int>(head.size()), k + 1);
            if (g && cheaper(*g, best)) {
              best = *g;
              best_plan = plan_;
              best_plan[i] = a;
              best_plan[k] = b;
            }
          }
        }
      }
    }
    if (best_plan.empty()) return false;
    std::size_t first_change = 0;
    while (best_plan[first_change] == plan_[first_change]) ++first_change;
    plan_ = std::move(best_plan);
    return rebuild(first_change);
  }

  // g of the plan: steps [0, i) (ending in the state (b, v) with cost g0 after `head`), then steps [j, n); nullopt
  // when it is not a plan or (monotone costs) not cheaper than the current one.
  std::optional<double> evaluate(const Word* b, const double* v, double g0, const int* head, int head_len,
                                 std::size_t j) {
    if ((++stats_.evaluated & 255U) == 0 && budget_.out_of_time()) timed_out_ = true;
    std::copy(b, b + words_, cur_bits_.begin());
    std::copy(v, v + slots_, cur_values_.begin());
    double g = g0;
    const double bound = total();
    auto step = [&](int a) {
      double c = 0.0;
      if (!task_.applicable(a, cur_bits_.data(), cur_values_.data())) return false;
      if (!task_.apply(a, cur_bits_.data(), cur_values_.data(), next_bits_.data(), next_values_.data(), c, scratch_))
        return false;
      g += c;
      cur_bits_.swap(next_bits_);
      cur_values_.swap(next_values_);
      return !monotone_ || cheaper(g, bound);
    };
    for (int k = 0; k < head_len; ++k)
      if (!step(head[k])) return std::nullopt;
    for (std::size_t k = j; k < plan_.size(); ++k)
      if (!step(plan_[k])) return std::nullopt;
    if (!task_.is_goal(cur_bits_.data(), cur_values_.data()) || !cheaper(g, bound)) return std::nullopt;
    return g;
  }

  // The best move that changes steps from i on (removing 1 or 2 steps, inserting 0 or 1 actions, or with `pairs`
  // 2 actions); applies it and returns true if it makes the plan cheaper.
  bool improve_at(std::size_t i, bool pairs) {
    const std::size_t n = plan_.size();
    double best = total();
    std::vector<int> best_head;
    std::size_t best_j = 0;
    bool found = false;
    auto consider = [&](const std::optional<double>& g, std::vector<int> head, std::size_t j) {
      if (g && cheaper(*g, best)) {
        best = *g;
        best_head = std::move(head);
        best_j = j;
        found = true;
      }
    };
    task_.applicable_actions(bits(i), values(i), first_);
    for (std::size_t removed = 1; removed <= 2 && i + removed <= n && !timed_out_; ++removed) {
      const std::size_t j = i + removed;
      if (!pairs) {
        consider(evaluate(bits(i), values(i), g_[i], nullptr, 0, j), {}, j);
        for (int a : first_) {
          if (removed == 1 && a == plan_[i]) continue;
          consider(evaluate(bits(i), values(i), g_[i], &a, 1, j), {a}, j);
        }
        continue;
      }
      for (int a : first_) {
        if (timed_out_) break;
        double c = 0.0;
        if (!task_.apply(a, bits(i), values(i), mid_bits_.data(), mid_values_.data(), c, scratch_)) continue;
        if (monotone_ && !cheaper(g_[i] + c, best)) continue;
        task_.applicable_actions(mid_bits_.data(), mid_values_.data(), second_);
        for (int b : second_) {
          if (removed == 2 && a == plan_[i] && b == plan_[i + 1]) continue;
          consider(evaluate(mid_bits_.data(), mid_values_.data(), g_[i] + c, &b, 1, j), {a, b}, j);
        }
      }
    }
    if (!found) return false;
    std::vector<int> next(plan_.begin(), plan_.begin() + static_cast<std::ptrdiff_t>(i));
    next.insert(next.end(), best_head.begin(), best_head.end());
    next.insert(next.end(), plan_.begin() + static_cast<std::ptrdiff_t>(best_j), plan_.end());
    plan_ = std::move(next);
    return rebuild(i);  // replays: true by construction
  }

  void report(Plan& best, const PlanCallback& on_plan) {
    const auto cost = replay(task_, plan_);
    if (!cost) return;  // cannot happen: every accepted plan was replayed to the goal
    best.actions = plan_;
    best.cost = *cost;
    ++stats_.improvements;
    if (on_plan) on_plan(best);
  }

  const CompiledTask& task_;
  const Budget& budget_;
  PlanImprovementStats& stats_;
  std::size_t words_, slots_;
  bool monotone_;
  bool timed_out_ = false;
  std::vector<int> plan_;
  std::vector<int> kept_;  // eliminate_at's replayed steps
  std::vector<Word> states_bits_;
  std::vector<double> states_values_;
  std::vector<double> g_;
  std::vector<Word> cur_bits_, next_bits_;
  std::vector<double> cur_values_, next_values_;
  std::vector<Word> mid_bits_;
  std::vector<double> mid_values_;
  std::vector<int> first_, second_;
  ApplyScratch scratch_;
};

}  // namespace

Plan improve_plan(const CompiledTask& task, const Plan& plan, const Budget& budget, const PlanCallback& on_plan,
                  PlanImprovementStats* stats) {
  PlanImprovementStats local;
  Improver improver(task, budget, stats ? *stats : local);
  return improver.run(plan, on_plan);
}

}  // namespace auvplan::planner
