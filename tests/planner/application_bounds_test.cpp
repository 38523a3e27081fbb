#include "planner/application_bounds.hpp"

#include <cmath>
#include <random>

#include <doctest/doctest.h>

#include "model/grounding.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "test_tasks.hpp"

using namespace auvplan;
using namespace auvplan::planner;
using namespace auvplan::planner::test;

namespace {

// Every action applicable in a reachable state sees values inside its bounds; returns how many (action, slot)
// bounds are strictly tighter than the task's relaxed bounds.
int check_against_reachable_states(const CompiledTask& task) {
  const ApplicationBounds ab = application_bounds(task);
  REQUIRE_FALSE(ab.empty());
  const auto ex = solve_exhaustively(task);
  std::vector<int> applicable;
  for (std::size_t s = 0; s < ex.bits.size(); ++s) {
    task.applicable_actions(ex.bits[s].data(), ex.values[s].data(), applicable);
    for (int a : applicable) {
      CAPTURE(a);
      CHECK_FALSE(ab.per_action[a].empty());  // empty: proven never applicable
      const auto j = ab.for_action(a, task.bounds());
      for (int v = 0; v < task.slots(); ++v) {
        const double x = ex.values[s][v];
        if (std::isnan(x)) continue;
        CAPTURE(s);
        CAPTURE(a);
        CAPTURE(v);
        CHECK(x >= j[v].lo);
        CHECK(x <= j[v].hi);
      }
    }
  }
  int tighter = 0;
  for (int a = 0; a < static_cast<int>(task.actions().size()); ++a) {
    const auto j = ab.for_action(a, task.bounds());
    for (int v = 0; v < task.slots(); ++v) tighter += j[v] == task.bounds()[v] ? 0 : 1;
  }
  return tighter;
}

}  // namespace

TEST_CASE("application bounds on a two-leg survey: a survey starts with the uncertainty a transit leaves") {
  const model::Domain domain = model::survey_domain({});
  const model::Problem problem = model::survey_problem(two_leg_survey(), {});
  const model::GroundTask g = model::ground(domain, problem);
  const CompiledTask t(g);
  const ApplicationBounds ab = application_bounds(t);
  REQUIRE_FALSE(ab.empty());
  int u = -1;
  for (int v = 0; v < t.slots(); ++v)
    if (g.numeric_variables[t.variable_of(v)] == "(total_uncertainty)") u = v;
  REQUIRE(u >= 0);
  CHECK(t.bounds()[u].lo == 0.0);  // the initial state's 0
  int surveys = 0;
  for (int a = 0; a < static_cast<int>(g.actions.size()); ++a) {
    const Interval j = ab.for_action(a, t.bounds())[u];
    CAPTURE(g.actions[a].to_string());
    if (g.actions[a].schema == "survey") {
      ++surveys;
      // The start reaches only w0, and the survey from there deletes is_survey(w1 w0): h^2 finds that survey never
      // applicable. The others start at the GPS fix's 0.5 (the first transit leaves 1), not at 0.
      if (g.actions[a].arguments[0] == "w1") {
        CHECK(ab.per_action[a].empty());
      } else {
        CHECK(j.lo == doctest::Approx(0.5));
      }
    }
    if (g.actions[a].schema == "transit" && g.actions[a].arguments[0] == "start") CHECK(j.lo == 0.0);
    // Pairs with can_transit: a transit from w1 follows the survey w0 -> w1 (u 0.5 or 1, plus 5).
    if (g.actions[a].schema == "transit" && g.actions[a].arguments[0] == "w1") {
      CHECK(j.lo == doctest::Approx(5.5));
      CHECK(j.hi == doctest::Approx(6.0));
    }
  }
  CHECK(surveys == 4);  // two legs, either direction
  CHECK(check_against_reachable_states(t) > 0);
}

TEST_CASE("application bounds contain every reachable state of random numeric tasks (exhaustive)") {
  std::mt19937 rng(20261222);
  for (const bool survey_like : {false, true}) {
    CAPTURE(survey_like);
    int tasks = 0, tighter = 0;
    for (int trial = 0; trial < 200; ++trial) {
      CAPTURE(trial);
      const model::GroundTask ground = random_numeric_task(rng, survey_like);
      const CompiledTask task(ground);
      ++tasks;
      tighter += check_against_reachable_states(task) > 0 ? 1 : 0;
    }
    MESSAGE((survey_like ? "survey-like" : "free") << ": " << tighter << " of " << tasks << " tighter somewhere");
    CHECK(tighter >= tasks / 4);  // the check above must bite
  }
}

TEST_CASE("application bounds are skipped on tasks beyond their size bound") {
  const auto g = mini_survey_task();
  const CompiledTask t(g);
  CHECK(application_bounds(t, {}, 1).empty());
  CHECK_FALSE(application_bounds(t).empty());
  CHECK(application_bounds(t, {}, 1).for_action(0, t.bounds()) == t.bounds());
}
