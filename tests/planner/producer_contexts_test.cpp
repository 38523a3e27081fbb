#include "planner/producer_contexts.hpp"

#include <cmath>
#include <random>

#include <doctest/doctest.h>

#include "model/grounding.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "planner/operator_counting.hpp"
#include "test_tasks.hpp"

using namespace auvplan;
using namespace auvplan::planner;
using namespace auvplan::planner::test;

namespace {

model::Number n(const char* text) {
  return model::Number::parse(text);
}

// oc with producer contexts against the exhaustive cost-to-go in every reachable state: never above it; returns the
// number of states where it is strictly above oc without them.
int admissible_and_stronger(const CompiledTask& t, const ExhaustiveResult& ex) {
  OperatorCountingHeuristic with(t), without(t, {}, true, false);
  int stronger = 0;
  for (std::size_t s = 0; s < ex.cost_to_go.size(); ++s) {
    const StateView v{ex.bits[s].data(), ex.values[s].data()};
    const double h = with.evaluate(v);
    CAPTURE(s);
    CHECK(h <= ex.cost_to_go[s] + 1e-6);
    if (h > without.evaluate(v) + 1e-6) ++stronger;
  }
  return stronger;
}

// The claims the LP relies on, checked on every reachable state: where a split's proposition p holds, every
// applicable action is one of its producers, deletes p, or is a consumer (so a consumer applies right after its
// last producer); and a consumer applicable right after producer t sees values within t's context.
int check_splits(const CompiledTask& task) {
  const ApplicationBounds ab = application_bounds(task);
  const ProducerContexts pc = producer_contexts(task, ab);
  const auto& splits = pc.splits;
  const auto ex = solve_exhaustively(task);
  std::vector<int> applicable;
  std::vector<Word> bits(task.words());
  std::vector<double> values(task.slots());
  ApplyScratch scratch;
  int contexts_checked = 0;
  for (std::size_t s = 0; s < ex.bits.size(); ++s) {
    task.applicable_actions(ex.bits[s].data(), ex.values[s].data(), applicable);
    for (const auto& sp : splits) {
      const int p = sp.proposition;
      if (!test_bit(ex.bits[s].data(), p)) continue;
      for (int a : applicable) {
        const auto& e = task.actions()[a].effects;
        const bool adds = std::find(e.add.begin(), e.add.end(), p) != e.add.end();
        const bool dels = std::find(e.del.begin(), e.del.end(), p) != e.del.end();
        CAPTURE(s);
        CAPTURE(a);
        CHECK((adds || dels));
      }
    }
    for (int t : applicable) {
      double cost = 0.0;
      if (!task.apply(t, ex.bits[s].data(), ex.values[s].data(), bits.data(), values.data(), cost, scratch)) continue;
      for (const auto& sp : splits) {
        if (!task.applicable(sp.action, bits.data(), values.data())) continue;
        auto in = [&](int g) {
          const auto& m = pc.groups[g].producers;
          return pc.groups[g].proposition == sp.proposition && std::find(m.begin(), m.end(), t) != m.end();
        };
        const auto it = std::find_if(sp.groups.begin(), sp.groups.end(), in);
        CAPTURE(s);
        CAPTURE(t);
        CAPTURE(sp.action);
        REQUIRE(it != sp.groups.end());  // every producer that can precede the consumer is in a listed group
        const auto& j = sp.bounds[static_cast<std::size_t>(it - sp.groups.begin())];
        for (int v = 0; v < task.slots(); ++v) {
          if (std::isnan(values[v])) continue;
          CHECK(values[v] >= j[v].lo);
          CHECK(values[v] <= j[v].hi);
        }
        ++contexts_checked;
      }
    }
  }
  return contexts_checked;
}

// Random tasks that alternate two modes, each action once: moves (need m0, give m1) change u by a random increase or
// reset; works (need m1, give m0) need u <= cap, grow u, credit w += 10 - u and cost c + k u; goal w >= g.
model::GroundTask random_alternating_task(std::mt19937& rng) {
  using model::Comparison;
  using model::NumericOp;
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  TaskBuilder b;
  const int cost = b.variable("total-cost", 0.0);
  const int u = b.variable("u", pick(0, 2)), w = b.variable("w", 0.0);
  const int m0 = b.prop("m0"), m1 = b.prop("m1");
  b.task.initial_true = {m0};
  const int actions = pick(5, 8);
  for (int k = 0; k < actions; ++k) {
    auto& a = b.action("a" + std::to_string(k));
    const int used = b.prop("used a" + std::to_string(k));
    a.precondition.negative.push_back(used);
    a.effects.add.push_back(used);
    GroundExpression c = num(pick(1, 3));
    if (pick(0, 1) == 0) {
      a.precondition.positive.push_back(m0);
      a.effects.del.push_back(m0);
      a.effects.add.push_back(m1);
      if (pick(0, 1) == 0) {
        a.effects.numeric.push_back(eff(NumericOp::Assign, u, num(pick(0, 2))));
        c = num(pick(3, 6));
      } else {
        a.effects.numeric.push_back(eff(NumericOp::Increase, u, num(pick(0, 2))));
      }
    } else {
      a.precondition.positive.push_back(m1);
      a.effects.del.push_back(m1);
      a.effects.add.push_back(m0);
      a.precondition.numeric.push_back(cmp(Comparison::LessEqual, var(u), num(pick(4, 9))));
      a.effects.numeric.push_back(eff(NumericOp::Increase, u, num(pick(1, 3))));
      a.effects.numeric.push_back(eff(NumericOp::Increase, w, sub(num(10), var(u))));
      c = add(num(pick(1, 3)), mul(num(pick(0, 2)), var(u)));
    }
    a.effects.numeric.push_back(eff(NumericOp::Increase, cost, c));
  }
  b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(w), num(pick(8, 25)))};
  b.minimize(var(cost));
  return b.task;
}

}  // namespace

TEST_CASE("producer contexts on a two-leg survey: a survey after a GPS fix, or after a plain transit") {
  const model::Domain domain = model::survey_domain({});
  const model::Problem problem = model::survey_problem(two_leg_survey(), {});
  const model::GroundTask g = model::ground(domain, problem);
  const CompiledTask t(g);
  const ProducerContexts pc = producer_contexts(t, application_bounds(t));
  int u = -1;
  for (int v = 0; v < t.slots(); ++v)
    if (g.numeric_variables[t.variable_of(v)] == "(total_uncertainty)") u = v;
  REQUIRE(u >= 0);
  int gps = 0, plain = 0;
  for (const auto& sp : pc.splits) {
    CHECK(g.actions[sp.action].schema == "survey");  // the only consumers whose cost reads a variable
    for (std::size_t k = 0; k < sp.groups.size(); ++k) {
      // One group per schema and added facts: the transits of one kind into the survey's start.
      const auto& members = pc.groups[sp.groups[k]].producers;
      for (int m : members) CHECK(g.actions[m].schema == g.actions[members[0]].schema);
      const auto& producer = g.actions[members[0]];
      CAPTURE(producer.to_string());
      const Interval j = sp.bounds[k][u];
      if (producer.schema == "transit_gps") {
        ++gps;
        CHECK(j.lo == doctest::Approx(0.5));
        CHECK(j.hi == doctest::Approx(0.5));
      } else if (producer.arguments[0] != "start") {
        ++plain;
        CHECK(j.lo == doctest::Approx(7.5));  // a survey ended there (>= 0.5 + 5), then the transit's 2
      }
    }
  }
  CHECK(gps > 0);
  CHECK(plain > 0);
  CHECK(check_splits(t) > 0);
  // The LP with the contexts is stronger at the start, and still below the optimum.
  const StateView s0{t.initial_bits().data(), t.initial_values().data()};
  OperatorCountingHeuristic with(t), without(t, {}, true, false);
  const double optimum = solve_exhaustively(t).cost_to_go[0];
  MESSAGE("root: " << without.evaluate(s0) << " -> " << with.evaluate(s0) << ", optimum " << optimum);
  CHECK(with.evaluate(s0) > without.evaluate(s0) + 1e-6);
  CHECK(with.evaluate(s0) <= optimum + 1e-6);
}

TEST_CASE("producer contexts on random tasks: the claims hold in every reachable state; oc stays admissible") {
  std::mt19937 rng(20261224);
  int with_splits = 0, checked = 0, stronger = 0;
  for (const int kind : {0, 1, 2})
    for (int trial = 0; trial < 150; ++trial) {
      CAPTURE(kind);
      CAPTURE(trial);
      // kind 0, 1: the shared free and survey-like tasks (few splits); 2: alternating modes (many).
      const model::GroundTask g = kind < 2 ? random_numeric_task(rng, kind == 1) : random_alternating_task(rng);
      const CompiledTask t(g);
      const ApplicationBounds ab = application_bounds(t);
      if (producer_contexts(t, ab).empty()) continue;
      ++with_splits;
      checked += check_splits(t);
      if (!t.monotone_cost()) continue;
      stronger += admissible_and_stronger(t, solve_exhaustively(t));
    }
  MESSAGE(with_splits << " tasks with splits, " << checked << " consumer contexts checked, stronger on " << stronger);
  CHECK(with_splits >= 100);  // mostly the alternating tasks
  CHECK(stronger > 0);
}

TEST_CASE("oc with producer contexts matches exhaustive search on three-leg surveys (every reachable state)") {
  model::SurveyProblemData d = two_leg_survey();
  d.waypoints = {"start", "w0", "w1", "w2", "w3", "w4", "w5"};
  d.area_width = n("250");
  d.legs.push_back({"w4", "w5"});
  d.transits.push_back({"w2", "w4", n("15"), n("2")});
  d.transits.push_back({"w3", "w5", n("15"), n("2")});
  d.transits.push_back({"w5", "w3", n("15"), n("2")});
  for (const char* from : {"w0", "w1", "w2", "w3"})
    for (const char* to : {"w4", "w5"}) d.gps_transits.push_back({from, to, n("160"), n("0.5")});
  for (bool deadlock_free : {false, true}) {
    CAPTURE(deadlock_free);
    model::SurveyDomainOptions options;
    options.deadlock_free = deadlock_free;
    const model::GroundTask g = model::ground(model::survey_domain(options), model::survey_problem(d, options));
    const CompiledTask t(g);
    CHECK(check_splits(t) > 0);
    const auto ex = solve_exhaustively(t);
    REQUIRE(std::isfinite(ex.cost_to_go[0]));
    const int stronger = admissible_and_stronger(t, ex);
    MESSAGE("states " << ex.cost_to_go.size() << ", stronger on " << stronger);
    CHECK(stronger > 0);
  }
}
