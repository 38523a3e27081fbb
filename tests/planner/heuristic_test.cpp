#include "planner/heuristic.hpp"

#include <cmath>
#include <doctest/doctest.h>

#include "planner/relaxation_heuristic.hpp"
#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;

namespace {
double h0(const std::string& name, const auvplan::model::GroundTask& g) {
  const CompiledTask t(g);
  auto h = make_heuristic(name, t);
  return h->evaluate({t.initial_bits().data(), t.initial_values().data()});
}
}  // namespace

TEST_CASE("heuristics by name declare admissibility") {
  const auto g = road_task();
  const CompiledTask t(g);
  CHECK(make_heuristic("blind", t)->admissible());
  CHECK(make_heuristic("hmax", t)->admissible());
  CHECK(make_heuristic("oc", t)->admissible());
  CHECK_FALSE(make_heuristic("hadd", t)->admissible());
  CHECK_FALSE(make_heuristic("hmrp", t)->admissible());
  CHECK(make_heuristic("hmrp", t)->name() == "hmrp");
  CHECK_THROWS_AS(make_heuristic("ff", t), auvplan::model::InputError);
  CHECK(make_heuristic("goalrate", t)->admissible());
  CHECK(heuristic_names().size() == 8);
}

TEST_CASE("initial heuristic values worked out by hand") {
  // Road map: cheapest relaxed path a-c-d.
  CHECK(h0("hmax", road_task()) == 4.0);
  CHECK(h0("hadd", road_task()) == 4.0);
  CHECK(h0("hmrp", road_task()) == 4.0);
  CHECK(h0("blind", road_task()) == 0.0);
  // Counter to 7: hmax = gap 7 * best cost per unit 1/2; hadd = inc2 repeated ceil(7/2) = 4 times.
  CHECK(h0("hmax", counter_task()) == 3.5);
  CHECK(h0("hadd", counter_task()) == 4.0);
  CHECK(h0("hmrp", counter_task()) == 4.0);
  // Mini survey: hmax = 24 * (5 / 10); hadd = 3 legs at the current cost 5 and width 10 each.
  CHECK(h0("hmax", mini_survey_task()) == 12.0);
  CHECK(h0("hadd", mini_survey_task()) == 15.0);
  // Parity: x >= 5 half of the equality: 5 * 1/2.
  CHECK(h0("hmax", parity_task()) == 2.5);
}

TEST_CASE("a goal unreachable in the relaxation is a dead end for every relaxation heuristic") {
  TaskBuilder b;
  const int p = b.prop("p"), goal = b.prop("goal");
  auto& a = b.action("a");
  a.precondition.positive = {goal};
  a.effects.add = {p};
  b.task.goal.positive = {goal};
  for (const char* name : {"hmax", "hadd", "hmrp"}) CHECK(std::isinf(h0(name, b.task)));
}

TEST_CASE("hmax and oc never exceed the exhaustive optimal cost-to-go") {
  const std::vector<std::pair<const char*, auvplan::model::GroundTask>> tasks = {
      {"road", road_task()}, {"counter", counter_task()}, {"mini survey", mini_survey_task()},
      {"parity", parity_task()}, {"grid", grid_task(4)}};
  for (const auto& [label, g] : tasks) {
    const std::string name = label;  // CAPTURE's lambda cannot name a structured binding in clang 14
    CAPTURE(name);
    const CompiledTask t(g);
    const auto ex = solve_exhaustively(t);
    CHECK(ex.cost_to_go.size() > 3);
    for (const char* name : {"hmax", "oc", "blind"}) {
      CAPTURE(std::string(name));
      auto h = make_heuristic(name, t);
      for (std::size_t s = 0; s < ex.cost_to_go.size(); ++s) {
        const double hv = h->evaluate({ex.bits[s].data(), ex.values[s].data()});
        CAPTURE(s);
        CHECK(hv <= ex.cost_to_go[s] + 1e-9);
        if (std::isinf(hv)) CHECK(std::isinf(ex.cost_to_go[s]));
      }
    }
    for (const char* name : {"hadd", "hmrp"}) {  // safe dead-end detection
      auto h = make_heuristic(name, t);
      for (std::size_t s = 0; s < ex.cost_to_go.size(); ++s)
        if (std::isinf(h->evaluate({ex.bits[s].data(), ex.values[s].data()}))) CHECK(std::isinf(ex.cost_to_go[s]));
    }
  }
}

TEST_CASE("exhaustive solver reference values") {
  const auto road_ground = road_task();
  const CompiledTask road(road_ground);
  CHECK(solve_exhaustively(road).cost_to_go[0] == 4.0);
  const auto survey_ground = mini_survey_task();
  const CompiledTask survey(survey_ground);
  CHECK(solve_exhaustively(survey).cost_to_go[0] == 23.0);
  const auto counter_ground = counter_task();
  const CompiledTask counter(counter_ground);
  CHECK(solve_exhaustively(counter).cost_to_go[0] == 4.0);
  const auto parity_ground = parity_task();
  const CompiledTask parity(parity_ground);
  CHECK(std::isinf(solve_exhaustively(parity).cost_to_go[0]));
}

TEST_CASE("an interrupt stops building any heuristic's tables; one that never fires changes nothing") {
  constexpr int n = 300;  // 300 actions, 600 numeric pseudo-facts: 180 000 achiever checks
  const auto g = counters_task(n);
  const CompiledTask t(g);
  const StateView s0{t.initial_bits().data(), t.initial_values().data()};
  const std::vector<std::pair<std::string, double>> expected = {
      {"hmax", n}, {"hadd", n * (n + 1) / 2}, {"hmrp", n * (n + 1) / 2}, {"hadd1", n * (n + 1)},
      {"hmrp1", n * (n + 1)}, {"oc", n * (n + 1) / 2}};
  for (const auto& entry : expected) {
    const std::string name = entry.first;  // not a structured binding: clang 14 rejects one in CAPTURE's lambda
    const double h0 = entry.second;
    CAPTURE(name);
    const double h = make_heuristic(name, t)->evaluate(s0);
    if (name == "oc") {  // the LP's optimum less its safety margin, a relative 1e-7 (operator_counting.cpp)
      CHECK(h <= h0);
      CHECK(h >= h0 * (1.0 - 2e-7));
    } else {
      CHECK(h == h0);
    }
    CallCounter never;
    CHECK(make_heuristic(name, t, never.callback())->evaluate(s0) == h);
    REQUIRE(never.calls >= 40);  // one per 4096 achiever checks at least
    for (int fire_at : {1, never.calls / 2, never.calls}) {
      CAPTURE(fire_at);
      CallCounter fires{fire_at};
      CHECK_THROWS_AS(make_heuristic(name, t, fires.callback()), Interrupted);
      CHECK(fires.calls == fire_at);
    }
  }
  CallCounter blind;  // nothing to build
  CHECK(make_heuristic("blind", t, blind.callback())->evaluate(s0) == 0.0);
  CHECK(blind.calls == 0);
}
