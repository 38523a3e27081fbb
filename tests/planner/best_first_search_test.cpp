#include "planner/best_first_search.hpp"

#include <chrono>
#include <string>

#include <doctest/doctest.h>

#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;

namespace {
BestFirstOutcome run(const CompiledTask& t, const std::string& h, double gw, double hw, bool prune, Budget& budget,
                     std::vector<double>* reported = nullptr) {
  auto heur = make_heuristic(h, t);
  BestFirstOptions o;
  o.g_weight = gw;
  o.h_weight = hw;
  o.prune_with_h = prune;
  return best_first_search(t, *heur, o, budget, [&](const Plan& p) {
    if (reported) reported->push_back(p.cost);
  });
}
}  // namespace

TEST_CASE("A* finds the exact optimum with every admissible heuristic") {
  const std::vector<std::pair<auvplan::model::GroundTask, double>> tasks = {
      {road_task(), 4.0}, {counter_task(), 4.0}, {mini_survey_task(), 23.0}, {grid_task(5), 8.0}};
  for (const auto& [g, optimum] : tasks) {
    const CompiledTask t(g);
    for (const char* h : {"hmax", "oc", "blind"}) {
      CAPTURE(h);
      Budget budget(SearchLimits{});
      const auto out = run(t, h, 1, 1, true, budget);
      CHECK(out.end == BestFirstOutcome::End::Exhausted);
      REQUIRE(out.best.has_value());
      CHECK(out.best->cost == doctest::Approx(optimum));
      CHECK(replay(t, out.best->actions) == out.best->cost);
    }
  }
}

TEST_CASE("exhaustive weighted A* and best-first with inadmissible heuristics also end at the optimum") {
  // Without h-pruning (only g >= incumbent is pruned) an exhausted search has seen every cheaper path.
  const auto t_ground = mini_survey_task();
  const CompiledTask t(t_ground);
  for (const char* h : {"hadd", "hmrp"}) {
    for (double w : {1.0, 2.0, 5.0}) {
      Budget budget(SearchLimits{});
      std::vector<double> reported;
      const auto out = run(t, h, 1, w, false, budget, &reported);
      CHECK(out.end == BestFirstOutcome::End::Exhausted);
      REQUIRE(out.best.has_value());
      CHECK(out.best->cost == 23.0);
      REQUIRE_FALSE(reported.empty());
      CHECK(reported.back() == 23.0);
      for (std::size_t i = 1; i < reported.size(); ++i) CHECK(reported[i] < reported[i - 1]);
    }
  }
}

TEST_CASE("greedy best-first stops at its first plan") {
  const auto t_ground = grid_task(6);
  const CompiledTask t(t_ground);
  auto h = make_heuristic("hadd", t);
  BestFirstOptions o;
  o.g_weight = 0.0;
  o.stop_at_first = true;
  Budget budget(SearchLimits{});
  const auto out = best_first_search(t, *h, o, budget, {});
  CHECK(out.end == BestFirstOutcome::End::FirstPlan);
  REQUIRE(out.best.has_value());
  CHECK(out.best->cost == 10.0);  // hadd is perfect on a grid walk
  CHECK(budget.expanded == 10);
}

TEST_CASE("an incumbent prunes: nothing better than the optimum exists") {
  const auto t_ground = mini_survey_task();
  const CompiledTask t(t_ground);
  auto h = make_heuristic("hmax", t);
  BestFirstOptions o;
  o.incumbent = 23.0;
  o.prune_with_h = true;
  Budget budget(SearchLimits{});
  const auto out = best_first_search(t, *h, o, budget, {});
  CHECK(out.end == BestFirstOutcome::End::Exhausted);
  CHECK_FALSE(out.best.has_value());
}

TEST_CASE("node budget is honoured exactly") {
  const auto t_ground = grid_task(30);
  const CompiledTask t(t_ground);
  SearchLimits limits;
  limits.max_expansions = 100;
  Budget budget(limits);
  const auto out = run(t, "blind", 1, 1, true, budget);
  CHECK(out.end == BestFirstOutcome::End::NodeLimit);
  CHECK(budget.expanded == 100);
  CHECK_FALSE(out.best.has_value());
}

TEST_CASE("memory limit stops the search") {
  const auto t_ground = grid_task(60);
  const CompiledTask t(t_ground);
  SearchLimits limits;
  // The first check comes after 256 expansions: ~500 states of 57 words (one bit set), packed to a byte a word.
  limits.memory_limit_bytes = 64 * 1024;
  Budget budget(limits);
  const auto out = run(t, "blind", 1, 1, true, budget);
  CHECK(out.end == BestFirstOutcome::End::Memory);
  CHECK(budget.peak_bytes > limits.memory_limit_bytes);
  CHECK(budget.peak_bytes < 4 * limits.memory_limit_bytes);
}

namespace {
// Admissible (0) but slow: busy for `seconds` per evaluation, like a costly heuristic on a large task.
class SlowHeuristic final : public Heuristic {
 public:
  explicit SlowHeuristic(double seconds) : seconds_(seconds) {}
  std::string_view name() const override { return "slow"; }
  bool admissible() const override { return true; }
  using Heuristic::evaluate;
  double evaluate(StateView) override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds_);
    while (std::chrono::steady_clock::now() < until) {
    }
    ++evaluations;
    return 0.0;
  }
  int evaluations = 0;

 private:
  double seconds_;
};
}  // namespace

TEST_CASE("the time limit is kept within one heuristic evaluation, not one expansion") {
  // 20 counters, each action adds 1 to one; goal x0 = 0.5 (relaxed reachable, never reached): every expansion has 20
  // new successors, 1 s of evaluations at 50 ms each.
  TaskBuilder b;
  std::vector<int> xs;
  for (int i = 0; i < 20; ++i) xs.push_back(b.variable("x" + std::to_string(i), 0.0));
  for (int i = 0; i < 20; ++i) {
    auto& a = b.action("inc", {std::to_string(i)});
    a.precondition.numeric = {cmp(auvplan::model::Comparison::LessEqual, var(xs[i]), num(100))};
    a.effects.numeric = {eff(auvplan::model::NumericOp::Increase, xs[i], num(1))};
  }
  b.task.goal.numeric = {cmp(auvplan::model::Comparison::Equal, var(xs[0]), num(0.5))};
  const CompiledTask t(b.task);
  SlowHeuristic h(0.05);
  SearchLimits limits;
  limits.time_limit_s = 0.3;
  Budget budget(limits);
  const auto out = best_first_search(t, h, BestFirstOptions{}, budget, nullptr);
  CHECK(out.end == BestFirstOutcome::End::Timeout);
  CHECK(budget.elapsed_s() >= 0.3);
  CHECK(budget.elapsed_s() < 0.3 + 0.15);  // one evaluation (0.05 s) and slack; the rest of an expansion is 1 s
  CHECK(h.evaluations >= 6);
  CHECK(h.evaluations <= 9);
}

TEST_CASE("an A* stopped by its cap proves its least open g + h as a lower bound: never above the optimum") {
  const std::vector<std::pair<auvplan::model::GroundTask, double>> tasks = {{road_task(), 4.0},
                                                                            {counter_task(), 4.0},
                                                                            {mini_survey_task(), 23.0},
                                                                            {grid_task(6), 10.0},
                                                                            {counters_task(4), 10.0}};
  int improved_on_root = 0;
  for (const auto& [g, optimum] : tasks) {
    const CompiledTask t(g);
    for (const char* h : {"blind", "hmax", "oc"}) {
      CAPTURE(h);
      auto heur = make_heuristic(h, t);
      const double root_h = heur->evaluate(StateView{t.initial_bits().data(), t.initial_values().data()});
      for (std::uint64_t cap = 1; cap <= 64; ++cap) {
        CAPTURE(cap);
        BestFirstOptions o;
        o.prune_with_h = true;
        o.max_expansions = cap;
        Budget budget(SearchLimits{});
        const BestFirstOutcome out = best_first_search(t, *heur, o, budget, {});
        if (out.end == BestFirstOutcome::End::Exhausted) {
          CHECK_FALSE(out.lower_bound_g.has_value());  // the incumbent is the optimum: no bound to report
          break;
        }
        REQUIRE(out.end == BestFirstOutcome::End::NodeLimit);
        REQUIRE(out.lower_bound_g.has_value());
        // In g: the metrics here start at 0, so the bound compares with the optimum directly.
        CHECK(std::min(*out.lower_bound_g, out.best ? out.best->cost : 1e300) <= optimum + 1e-9);
        CHECK(*out.lower_bound_g >= root_h - 1e-9);
        if (*out.lower_bound_g > root_h + 1e-9) ++improved_on_root;
      }
    }
  }
  CHECK(improved_on_root > 20);  // the bound grows past the root's h as the search goes on
}

TEST_CASE("only an admissible A* from the initial state reports a bound (not greedy, weighted A* or a prefix search)") {
  const auto g = grid_task(6);
  const CompiledTask t(g);
  auto hadd = make_heuristic("hadd", t);
  auto hmax = make_heuristic("hmax", t);
  BestFirstOptions o;
  o.max_expansions = 3;
  Budget b1(SearchLimits{});
  o.prune_with_h = true;
  CHECK_FALSE(best_first_search(t, *hadd, o, b1, {}).lower_bound_g);  // inadmissible guide
  o.h_weight = 2.0;
  Budget b2(SearchLimits{});
  CHECK_FALSE(best_first_search(t, *hmax, o, b2, {}).lower_bound_g);  // weighted
  o.h_weight = 1.0;
  o.prefix = {0};
  Budget b3(SearchLimits{});
  CHECK_FALSE(best_first_search(t, *hmax, o, b3, {}).lower_bound_g);  // below a prefix
  o.prefix.clear();
  Budget b4(SearchLimits{});
  CHECK(best_first_search(t, *hmax, o, b4, {}).lower_bound_g);
}
