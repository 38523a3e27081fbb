#include "planner/operator_counting.hpp"

#include <doctest/doctest.h>
#include <cmath>
#include <random>

#include "model/grounding.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "planner/planner.hpp"
#include "planner/relaxation_heuristic.hpp"
#include "test_tasks.hpp"

using namespace auvplan;
using namespace auvplan::planner;
using namespace auvplan::planner::test;

namespace {

double lp0(const model::GroundTask& g) {
  const CompiledTask t(g);
  OperatorCountingHeuristic h(t);
  return h.lp_bound({t.initial_bits().data(), t.initial_values().data()});
}

double oc0(const model::GroundTask& g) {
  const CompiledTask t(g);
  OperatorCountingHeuristic h(t);
  return h.evaluate({t.initial_bits().data(), t.initial_values().data()});
}

model::Number n(const char* text) {
  return model::Number::parse(text);
}

// Three legs 0-1, 2-3, 4-5, 30 m apart, from a start point; transits between neighbouring leg ends, GPS transits
// (resetting the uncertainty) from every leg end, a communication transit (resetting the data) from every leg end back
// to a leg start; at most two legs' data before a handover; the data must be handed over at the end.
model::SurveyProblemData three_leg_survey() {
  model::SurveyProblemData d;
  d.name = "three";
  d.waypoints = {"start", "w0", "w1", "w2", "w3", "w4", "w5"};
  d.areas = {"c"};
  d.area_width = n("150");
  d.leg_length = n("60");
  d.uncertainty_survey = n("20");
  d.survey_data = n("40");
  d.data_threshold = n("100");
  d.legs = {{"w0", "w1"}, {"w2", "w3"}, {"w4", "w5"}};
  d.transits = {{"start", "w0", n("10"), n("1")}, {"start", "w4", n("30"), n("3")}, {"w1", "w3", n("25"), n("2")},
                {"w3", "w1", n("25"), n("2")},    {"w3", "w5", n("25"), n("2")},    {"w5", "w3", n("25"), n("2")},
                {"w0", "w2", n("25"), n("2")},    {"w2", "w0", n("25"), n("2")},    {"w2", "w4", n("25"), n("2")},
                {"w4", "w2", n("25"), n("2")}};
  for (const char* from : {"w0", "w1", "w2", "w3", "w4", "w5"})
    for (const char* to : {"w0", "w2", "w4"})
      if (std::string(from) != to) {
        d.gps_transits.push_back({from, to, n("150"), n("0.5")});
        d.comms.push_back({from, to, "c", n("60"), n("4")});
      }
  d.bit_rates = {{"c", n("2")}};
  return d;
}

}  // namespace

TEST_CASE("operator-counting LP values worked out by hand") {
  // Road map: the flow a -> c -> d (2 + 2) is the cheapest way to make (at d) true.
  CHECK(lp0(road_task()) == doctest::Approx(4.0));
  // Counter to 7: 2 x2 + 3 x3 >= 7 at cost x2 + 2 x3 alone gives 3.5; its rounding with lambda = 1/2,
  // x2 + 2 x3 >= ceil(3.5) = 4, lifts it to the optimum 4.
  CHECK(lp0(counter_task()) == doctest::Approx(4.0));
  // Mini survey: width gained per leg at most 10, so at least ceil(24 / 10) = 3 legs (rounded goal row), each at cost
  // at least 5; hmax sees only 24 * 5 / 10 = 12.
  CHECK(lp0(mini_survey_task()) == doctest::Approx(15.0));
  CHECK(oc0(mini_survey_task()) == doctest::Approx(15.0));
  // Parity (x = 5 by steps of 2): the rounded row needs 3 steps, the upper half of the equality at most 2.5.
  CHECK(std::isinf(lp0(parity_task())));
  CHECK(std::isinf(oc0(parity_task())));
}

TEST_CASE("oc: the LP's shape on the mini survey") {
  const auto g = mini_survey_task();
  const CompiledTask t(g);
  const OperatorCountingHeuristic h(t);
  CHECK(h.columns() == 4);  // three survey legs and the reset
  CHECK(h.rows() >= 2);     // at least the width goal and its rounding
}

TEST_CASE("oc is admissible on a three-leg survey with GPS, communication and a data threshold (exhaustive)") {
  for (bool deadlock_free : {false, true}) {
    CAPTURE(deadlock_free);
    model::SurveyDomainOptions options;
    options.deadlock_free = deadlock_free;
    const model::Domain domain = model::survey_domain(options);
    const model::Problem problem = model::survey_problem(three_leg_survey(), options);
    const model::GroundTask g = model::ground(domain, problem);
    const CompiledTask t(g);
    REQUIRE(t.monotone_cost());
    const auto ex = solve_exhaustively(t);
    REQUIRE(ex.cost_to_go.size() > 50);
    REQUIRE(std::isfinite(ex.cost_to_go[0]));
    auto oc = make_heuristic("oc", t);
    auto hmax = make_heuristic("hmax", t);
    int stronger = 0, dead_ends = 0;
    for (std::size_t s = 0; s < ex.cost_to_go.size(); ++s) {
      const StateView v{ex.bits[s].data(), ex.values[s].data()};
      const double h = oc->evaluate(v);
      CAPTURE(s);
      CHECK(h <= ex.cost_to_go[s] + 1e-6);
      // Bounded evaluations (early stops, dual bounds of earlier LPs) stay below the true cost-to-go too.
      for (double f : {0.5, 0.9, 1.0})
        if (std::isfinite(ex.cost_to_go[s])) CHECK(oc->evaluate(v, f * ex.cost_to_go[s]) <= ex.cost_to_go[s] + 1e-6);
      if (std::isinf(h)) ++dead_ends;
      if (h > hmax->evaluate(v) + 1e-6) ++stronger;
    }
    CHECK(stronger > 0);  // the LP adds information on this task
    MESSAGE("states " << ex.cost_to_go.size() << ", oc > hmax on " << stronger << ", dead ends " << dead_ends);
    // A* with oc proves the same optimum as the exhaustive search.
    PlannerOptions o;
    o.algorithm = Algorithm::AStar;
    o.heuristic = "oc";
    const auto r = solve(t, o);
    REQUIRE(r.plan);
    CHECK(r.optimal);
    CHECK(r.plan->cost == doctest::Approx(t.metric_value(ex.cost_to_go[0])));
  }
}

TEST_CASE("oc: an interrupt stops building the LP (and its hmax); one that never fires gives the same LP") {
  const auto g = counters_task(200);
  const CompiledTask t(g);
  const StateView s0{t.initial_bits().data(), t.initial_values().data()};
  OperatorCountingHeuristic plain(t);
  CallCounter never;
  OperatorCountingHeuristic polled(t, never.callback());
  CHECK(polled.rows() == plain.rows());
  CHECK(polled.columns() == plain.columns());
  CHECK(plain.columns() == 200);
  CHECK(plain.lp_bound(s0) <= 20100.0);  // the optimum 200 * 201 / 2 less the LP's relative safety margin of 1e-7
  CHECK(plain.lp_bound(s0) >= 20100.0 * (1.0 - 2e-7));
  CHECK(polled.lp_bound(s0) == plain.lp_bound(s0));
  // The hmax part polls first, then the LP's own loops (one as it starts).
  CallCounter hmax;
  RelaxationHeuristic alone(t, RelaxationHeuristic::Kind::Max, 0.0, hmax.callback());
  REQUIRE(never.calls > hmax.calls + 1);
  for (int fire_at : {1, hmax.calls, hmax.calls + 1, never.calls}) {
    CAPTURE(fire_at);
    CallCounter fires{fire_at};
    CHECK_THROWS_AS(OperatorCountingHeuristic(t, fires.callback()), Interrupted);
    CHECK(fires.calls == fire_at);
  }
}

// The application bounds (application_bounds.hpp) only narrow the values each action's cost and changes are bounded
// over: on random tasks oc with them stays below the exhaustive cost-to-go of every reachable state, and above oc
// without them; on some states strictly.
TEST_CASE("oc with application bounds: admissible against exhaustive search, stronger than without") {
  std::mt19937 rng(20261223);
  int states = 0, stronger = 0;
  for (const bool survey_like : {false, true})
    for (int trial = 0; trial < 150; ++trial) {
      CAPTURE(survey_like);
      CAPTURE(trial);
      const model::GroundTask g = random_numeric_task(rng, survey_like);
      const CompiledTask t(g);
      if (!t.monotone_cost()) continue;
      const auto ex = solve_exhaustively(t);
      OperatorCountingHeuristic with(t), without(t, {}, false);
      for (std::size_t s = 0; s < ex.cost_to_go.size(); ++s) {
        CAPTURE(s);
        const StateView v{ex.bits[s].data(), ex.values[s].data()};
        const double h = with.evaluate(v), h0 = without.evaluate(v);
        ++states;
        CHECK(h <= ex.cost_to_go[s] + 1e-6);
        CHECK(h >= h0 - 1e-6);
        if (h > h0 + 1e-6) ++stronger;
      }
    }
  MESSAGE("states " << states << ", stronger on " << stronger);
  CHECK(stronger > 0);
}

TEST_CASE("oc with application bounds on the three-leg survey: a survey never starts at uncertainty 0") {
  const model::Domain domain = model::survey_domain({});
  const model::Problem problem = model::survey_problem(three_leg_survey(), {});
  const model::GroundTask g = model::ground(domain, problem);
  const CompiledTask t(g);
  const StateView s0{t.initial_bits().data(), t.initial_values().data()};
  OperatorCountingHeuristic with(t), without(t, {}, false);
  const double h = with.evaluate(s0), h0 = without.evaluate(s0);
  MESSAGE("root: " << h0 << " -> " << h << ", optimum " << solve_exhaustively(t).cost_to_go[0]);
  CHECK(h > h0 + 1e-6);
  CHECK(h <= solve_exhaustively(t).cost_to_go[0] + 1e-6);
}
