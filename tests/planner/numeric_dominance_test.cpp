#include "planner/numeric_dominance.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <doctest/doctest.h>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "planner/best_first_search.hpp"
#include "planner/heuristic.hpp"
#include "test_tasks.hpp"

using namespace auvplan;
using namespace auvplan::planner;
using namespace auvplan::planner::test;
using model::Comparison;
using model::NumericOp;
using Direction = NumericDominance::Direction;

namespace {

struct Search {
  double cost = std::numeric_limits<double>::infinity();
  bool exhausted = false;
  std::uint64_t expanded = 0, pruned = 0;
};

// A* exhausting the space (blind: no heuristic hides what dominance saves), with or without dominance.
Search astar(const CompiledTask& task, bool with_dominance) {
  const NumericDominance dominance(task);
  auto blind = make_heuristic("blind", task);
  BestFirstOptions o;
  o.prune_with_h = true;
  o.dominance = with_dominance ? &dominance : nullptr;
  Budget budget(SearchLimits{});
  const BestFirstOutcome out = best_first_search(task, *blind, o, budget, {});
  Search s;
  s.exhausted = out.end == BestFirstOutcome::End::Exhausted;
  if (out.best) s.cost = out.best->cost;  // the metric starts at 0 in every task here
  s.expanded = budget.expanded;
  s.pruned = budget.dominance_pruned;
  return s;
}

int slot(const CompiledTask& task, const std::string& name) {
  for (int s = 0; s < task.slots(); ++s)
    if (task.ground().numeric_variables[static_cast<std::size_t>(task.variable_of(s))] == "(" + name + ")") return s;
  FAIL("no slot " << name);
  return -1;
}

}  // namespace

TEST_CASE("the mini survey: a wider credit is better, a lower uncertainty is not (reset needs u > 0); optimum kept") {
  const model::GroundTask ground = mini_survey_task();
  const CompiledTask task(ground);
  const NumericDominance d(task);
  REQUIRE(d.enabled());
  // u < 10 wants u low, reset's u > 0 wants it high: no order (a state with u = 0 cannot reset).
  CHECK(d.direction(slot(task, "u")) == Direction::Equal);
  CHECK(d.direction(slot(task, "width")) == Direction::More);
  CHECK(d.describe(task) == "(width) more");
  const Search with = astar(task, true), without = astar(task, false);
  CHECK(with.exhausted);
  CHECK(with.cost == 23.0);  // s, reset, s, reset, s (test_tasks.hpp)
  CHECK(without.cost == 23.0);
  CHECK(with.pruned > 0);
  CHECK(with.expanded < without.expanded);
}

// tests/planner/data/survey_gps40_*.pddl: `auvplan generate tests/system/data/thesis_gps40.json` (the generator's
// domain with the navigation model; 4 legs, GPS fixes at 40 m).
TEST_CASE("a generated survey problem: uncertainty less, width more; the same optimum with fewer expansions") {
  const std::string data = std::string(AUVPLAN_SOURCE_DIR) + "/tests/planner/data/";
  const model::Domain domain = model::read_domain_file(data + "survey_gps40_domain.pddl");
  const model::Problem problem = model::read_problem_file(data + "survey_gps40_problem.pddl", domain);
  const model::GroundTask ground = model::ground(domain, problem);
  const CompiledTask task(ground, CompileOptions{.comparison_tolerance = 1e-9});
  const NumericDominance d(task);
  REQUIRE(d.enabled());
  CHECK(d.direction(slot(task, "total_uncertainty")) == Direction::Less);
  CHECK(d.direction(slot(task, "total_width")) == Direction::More);
  const Search with = astar(task, true), without = astar(task, false);
  REQUIRE(without.exhausted);
  REQUIRE(with.exhausted);
  CHECK(with.cost == doctest::Approx(1695.3266666666666).epsilon(1e-12));  // also `auvplan solve --optimal`
  CHECK(without.cost == doctest::Approx(with.cost).epsilon(1e-12));
  CHECK(with.expanded * 2 < without.expanded);  // 600 against 1504 (blind A*)
}

TEST_CASE("no order where an effect reverses it, an equality or a conditional effect reads it, or a cost punishes it") {
  SUBCASE("x := 10 - x reverses the order of x") {
    TaskBuilder b;
    const int x = b.variable("x", 0.0);
    auto& a = b.action("flip");
    a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(20))};
    a.effects.numeric = {eff(NumericOp::Assign, x, sub(num(10), var(x)))};
    b.task.goal.numeric = {cmp(Comparison::LessEqual, var(x), num(3))};
    const CompiledTask task(b.task);
    CHECK_FALSE(NumericDominance(task).enabled());
  }
  SUBCASE("an equality reads x") {
    TaskBuilder b;
    const int x = b.variable("x", 0.0);
    auto& a = b.action("inc");
    a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(8))};
    a.effects.numeric = {eff(NumericOp::Increase, x, num(2))};
    b.task.goal.numeric = {cmp(Comparison::Equal, var(x), num(4))};
    const CompiledTask task(b.task);
    CHECK_FALSE(NumericDominance(task).enabled());
  }
  SUBCASE("a conditional effect's condition reads x") {
    TaskBuilder b;
    const int x = b.variable("x", 0.0);
    const int y = b.variable("y", 0.0);
    auto& a = b.action("inc");
    a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(8))};
    a.effects.numeric = {eff(NumericOp::Increase, x, num(1))};
    model::ConditionalEffect when;
    when.condition.numeric = {cmp(Comparison::GreaterEqual, var(x), num(3))};
    when.effects.numeric = {eff(NumericOp::Increase, y, num(1))};
    a.conditional_effects = {when};
    b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(y), num(2))};
    const CompiledTask task(b.task);
    const NumericDominance d(task);
    CHECK(d.direction(slot(task, "x")) == Direction::Equal);
    CHECK(d.direction(slot(task, "y")) == Direction::More);
  }
  SUBCASE("a cost that grows with a slot the conditions want larger") {
    TaskBuilder b;
    const int cost = b.variable("total-cost", 0.0);
    const int x = b.variable("x", 0.0);
    auto& a = b.action("inc");
    a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(8))};
    a.effects.numeric = {eff(NumericOp::Increase, x, num(1)), eff(NumericOp::Increase, cost, add(num(1), var(x)))};
    b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(x), num(3))};
    b.minimize(var(cost));
    const CompiledTask task(b.task);
    CHECK_FALSE(NumericDominance(task).enabled());
  }
  SUBCASE("a quotient by a divisor that may be zero") {
    TaskBuilder b;
    const int x = b.variable("x", 3.0);
    const int y = b.variable("y", 0.0);
    auto& a = b.action("step");
    // Only x >= -3 reads x: the conditions and y -= 1 / x (for x > 0: larger x, larger y) would order it More; x passes
    // 0 on the way, where 1 / x has a pole: no order.
    a.precondition.numeric = {cmp(Comparison::GreaterEqual, var(x), num(-3))};
    a.effects.numeric = {eff(NumericOp::Decrease, x, num(1)), eff(NumericOp::Decrease, y, div(num(1), var(x)))};
    b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(y), num(2))};
    const CompiledTask task(b.task);
    const NumericDominance d(task);
    CHECK(d.direction(slot(task, "x")) == Direction::Equal);
    CHECK(d.direction(slot(task, "y")) == Direction::More);
  }
}

TEST_CASE(
    "dominance: the same propositions and unordered slots; ordered slots by their direction; undefined only "
    "with undefined") {
  const model::GroundTask ground = mini_survey_task();
  const CompiledTask task(ground);
  const NumericDominance d(task);
  const auto u = static_cast<std::size_t>(slot(task, "u")), w = static_cast<std::size_t>(slot(task, "width"));
  std::vector<Word> bits = task.initial_bits(), other_bits = bits;
  set_bit(other_bits.data(), 0);
  std::vector<double> t(static_cast<std::size_t>(task.slots()), 0.0), s = t;
  t[u] = 3.0, t[w] = 17.0;
  s[u] = 3.0, s[w] = 12.0;
  CHECK(d.dominates(bits.data(), t.data(), bits.data(), s.data()));  // wider, the rest the same
  CHECK_FALSE(d.dominates(bits.data(), s.data(), bits.data(), t.data()));
  CHECK(d.dominates(bits.data(), t.data(), bits.data(), t.data()));
  CHECK_FALSE(d.dominates(bits.data(), t.data(), other_bits.data(), s.data()));
  CHECK(d.key(bits.data(), t.data()) == d.key(bits.data(), s.data()));  // only an ordered slot differs
  s[u] = 6.0;  // an unordered slot differs: no dominance, another key
  CHECK_FALSE(d.dominates(bits.data(), t.data(), bits.data(), s.data()));
  CHECK(d.key(bits.data(), t.data()) != d.key(bits.data(), s.data()));
  s[u] = 3.0, s[w] = std::nan("");
  CHECK_FALSE(d.dominates(bits.data(), t.data(), bits.data(), s.data()));
  t[w] = std::nan("");
  CHECK(d.dominates(bits.data(), t.data(), bits.data(), s.data()));
}

// Dominance must never change the optimum A* proves (the exhaustive solver's); on the survey-like tasks it must also
// prune often, or this test would prove little.
TEST_CASE("random numeric tasks: the optimum with dominance is the exhaustive optimum") {
  std::mt19937 rng(20261221);
  for (const bool survey_like : {false, true}) {
    CAPTURE(survey_like);
    int monotone = 0, enabled = 0, pruning = 0, solvable = 0;
    for (int trial = 0; trial < 300; ++trial) {
      CAPTURE(trial);
      const model::GroundTask ground = random_numeric_task(rng, survey_like);
      const CompiledTask task(ground);
      if (!task.monotone_cost()) continue;
      ++monotone;
      const double exhaustive = solve_exhaustively(task).cost_to_go[0];
      enabled += NumericDominance(task).enabled() ? 1 : 0;
      const Search with = astar(task, true);
      CHECK(with.exhausted);
      if (std::isinf(exhaustive)) {
        CHECK(std::isinf(with.cost));
        continue;
      }
      ++solvable;
      CHECK(with.cost == doctest::Approx(exhaustive));
      pruning += with.pruned > 0 ? 1 : 0;
    }
    MESSAGE(std::string(survey_like ? "survey-like" : "free")
            << ": " << monotone << " monotone, " << solvable << " solvable, " << enabled << " with an order, "
            << pruning << " pruned");
    // At seed 20261221: free 96 monotone, 72 solvable, 30 ordered; survey-like 300, 253, 298, 148 pruned.
    CHECK(solvable >= 50);
    CHECK(enabled >= 20);
    if (survey_like) CHECK(pruning >= 100);
  }
}
