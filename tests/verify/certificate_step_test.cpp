// The certificate checker's compiled steps (verify/certificate_step.hpp) against the validator's successor(): on
// every state reached within a bound and every candidate ground action, the same successor, the same "not
// applicable", and Fallback only where the validator fails the step; the goal and the metric the same.
#include "verify/certificate_step.hpp"

#include <doctest/doctest.h>

#include <deque>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "tests/cli/small_domains.hpp"
#include "verify/validator.hpp"

using namespace auvplan;

namespace {

// Every construct the compiled step mirrors, and each evaluation error it must leave to the validator: a division by
// zero (div when v = 1), conflicting assignments (clash with different values), an undefined fluent (readw before
// w is assigned).
constexpr const char* kCoverageDomain = R"((define (domain coverage)
  (:requirements :strips :typing :fluents :conditional-effects :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions)
  (:types c)
  (:predicates (on ?x - c) (done) (link ?x ?y - c))
  (:functions (v ?x - c) (w) (k ?x - c) (total-cost))
  (:action inc :parameters (?x - c)
    :precondition (and (not (done)) (< (v ?x) 2))
    :effect (and (increase (v ?x) (/ 1 (k ?x))) (increase (total-cost) 1)))
  (:action div :parameters (?x - c)
    :precondition (or (on ?x) (exists (?y - c) (> (v ?y) 1)))
    :effect (and (assign (w) (/ (v ?x) (- (v ?x) 1))) (increase (total-cost) 2)))
  (:action toggle :parameters (?x - c)
    :precondition (forall (?y - c) (imply (on ?y) (>= (v ?y) 0)))
    :effect (and (when (on ?x) (not (on ?x))) (when (not (on ?x)) (on ?x)) (increase (total-cost) 1)))
  (:action clash :parameters (?x ?y - c)
    :precondition (and (on ?x) (link ?x ?y) (not (= ?x ?y)))
    :effect (and (assign (w) (v ?x)) (assign (w) (v ?y)) (increase (total-cost) 1)))
  (:action readw :parameters ()
    :precondition (> (w) 0)
    :effect (and (done) (scale-up (w) 2) (increase (total-cost) (* 3 (w)))))
  (:action shrink :parameters ()
    :precondition (not (done))
    :effect (and (forall (?y - c) (when (on ?y) (decrease (v ?y) 0.5))) (increase (total-cost) 1)))
))";

constexpr const char* kCoverageProblem = R"((define (problem cover) (:domain coverage)
  (:objects a b - c)
  (:init (on a) (link a b) (link b a) (= (v a) 0) (= (v b) 0) (= (k a) 2) (= (k b) 3) (= (total-cost) 0))
  (:goal (and (done) (>= (v b) 1)))
  (:metric minimize (total-cost))))";

struct Agreement {
  std::size_t states = 0, applied = 0, not_applicable = 0, fallbacks = 0, mismatches = 0;
  std::size_t metrics_direct = 0;  // states whose metric metric_direct() read (the same value as metric())
};

// Breadth first from the initial state with the validator's successor, up to `limit` states.
Agreement compare_with_validator(const std::string& domain_text, const std::string& problem_text, std::size_t limit) {
  const model::Domain domain = model::read_domain(domain_text);
  const model::Problem problem = model::read_problem(problem_text, domain);
  const verify::Evaluator ev(domain, problem);
  model::GroundingOptions o;
  o.relaxed_reachability = false;
  const model::GroundTask task = model::ground(domain, problem, o);
  std::vector<std::pair<const model::Action*, verify::Binding>> candidates;
  for (const auto& a : task.actions) {
    if (a.auxiliary) continue;
    const model::Action* action = domain.find_action(a.schema);
    verify::PlanStep step;
    step.action = a.schema;
    step.arguments = a.arguments;
    if (auto b = verify::bind_step(ev, *action, step)) candidates.emplace_back(action, std::move(*b));
  }
  const verify::State initial = verify::initial_state(domain, problem);
  verify::StateInterner interner(initial.statics);
  const verify::CompiledSteps steps(domain, problem, ev, candidates, initial, interner);
  Agreement r;
  std::set<std::string> seen{initial.to_string()};
  std::deque<verify::State> open{initial};
  verify::StateView view, next_view;
  verify::StateStore store;
  verify::CompactState scratch;
  while (!open.empty() && r.states < limit) {
    const verify::State s = std::move(open.front());
    open.pop_front();
    ++r.states;
    // Read from a StateStore, as the checker reads its listed states.
    store.add(interner.compact(s).ref());
    view.load(store[store.size() - 1], interner.atom_count(), interner.fluent_count());
    const bool goal = ev.holds(problem.goal, {}, s);
    if (steps.goal(view) != (goal ? 1 : 0)) ++r.mismatches;
    if (problem.metric) {
      const std::optional<verify::Rational> metric = steps.metric(view);
      if (!metric || *metric != ev.value(problem.metric->expression, {}, s)) ++r.mismatches;
      bool handled = false;
      const std::optional<verify::Rational> direct = steps.metric_direct(store[store.size() - 1], handled);
      if (handled) {
        ++r.metrics_direct;
        if (direct != metric) ++r.mismatches;
      }
    }
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      // Into a fresh state and into the scratch state of every step before (as the checker does): the same state.
      verify::CompactState next;
      const verify::StepOutcome outcome = steps.apply(k, view, next);
      if (steps.apply(k, view, scratch) != outcome || (outcome == verify::StepOutcome::Applied && scratch != next))
        ++r.mismatches;
      const std::optional<verify::State> exact = verify::successor(ev, *candidates[k].first, candidates[k].second, s);
      if (outcome == verify::StepOutcome::Applied) {
        ++r.applied;
        if (!exact || interner.compact(*exact) != next) ++r.mismatches;
      } else {
        ++(outcome == verify::StepOutcome::Fallback ? r.fallbacks : r.not_applicable);
        if (exact) ++r.mismatches;
      }
      if (exact && seen.insert(exact->to_string()).second) open.push_back(*exact);
    }
    view.unload();
  }
  return r;
}

}  // namespace

TEST_CASE("compiled steps agree with the validator on every construct, and leave evaluation errors to it") {
  const Agreement r = compare_with_validator(kCoverageDomain, kCoverageProblem, 400);
  MESSAGE("applied " << r.applied << ", not applicable " << r.not_applicable << ", fallbacks " << r.fallbacks);
  CHECK(r.states == 400);
  CHECK(r.mismatches == 0);
  CHECK(r.applied > 1000);
  CHECK(r.not_applicable > 100);
  // div at v = 1, clash with different values, readw with w undefined: each occurs in the first 400 states.
  CHECK(r.fallbacks > 10);
  CHECK(r.metrics_direct == 400);  // the metric (total-cost) is one fluent: read directly, the same value
}

// The successor's merge of atoms and fluents (certificate_step.cpp): an atom both deleted and added (true after the
// step, deletes first), one added that is already true or twice, one deleted that is false, a fluent assigned that
// the state does not have yet (u, undefined in the initial state), below and above the state's other fluents.
TEST_CASE("compiled steps merge deletes, adds and new fluents as the validator does") {
  const std::string domain = R"((define (domain merge) (:requirements :strips :typing :fluents)
  (:types c)
  (:predicates (on ?x - c) (seen ?x - c) (free))
  (:functions (a0) (v ?x - c) (u) (z9) (total-cost))
  (:action mark :parameters (?x ?y - c)
    :precondition (on ?x)
    :effect (and (not (on ?x)) (on ?x) (seen ?x) (seen ?x) (not (seen ?y)) (not (free)) (assign (u) (v ?x))
                 (increase (v ?y) 1) (increase (total-cost) 1)))
  (:action spread :parameters (?x - c)
    :precondition (and (seen ?x) (< (v ?x) 3))
    :effect (and (on ?x) (free) (not (free)) (assign (a0) (v ?x)) (assign (z9) (+ (v ?x) 0.5))
                 (increase (total-cost) 2)))))";
  const std::string problem = R"((define (problem m) (:domain merge) (:objects p q r - c)
  (:init (on p) (free) (= (v p) 0) (= (v q) 1.25) (= (v r) 2) (= (total-cost) 0))
  (:goal (and (seen r) (> (u) 2)))
  (:metric minimize (total-cost))))";
  const Agreement r = compare_with_validator(domain, problem, 300);
  MESSAGE("states " << r.states << ", applied " << r.applied);
  CHECK(r.states > 50);
  CHECK(r.mismatches == 0);
  CHECK(r.fallbacks == 0);
  CHECK(r.applied > 200);
  CHECK(r.metrics_direct == r.states);
}

TEST_CASE("the metric read directly: one fluent, undefined, or left to metric()") {
  const std::string domain = R"((define (domain d) (:requirements :strips :fluents) (:predicates (done))
  (:functions (cost) (x))
  (:action go :parameters () :precondition (not (done)) :effect (and (done) (increase (x) 1)))))";
  auto metric_of = [&](const std::string& metric, const std::string& init, bool& handled) {
    const model::Domain dom = model::read_domain(domain);
    const model::Problem prob = model::read_problem(
        "(define (problem p) (:domain d) (:init " + init + ") (:goal (done)) (:metric minimize " + metric + "))", dom);
    const verify::Evaluator ev(dom, prob);
    const verify::State initial = verify::initial_state(dom, prob);
    verify::StateInterner interner(initial.statics);
    const verify::CompiledSteps steps(dom, prob, ev, {}, initial, interner);
    const verify::CompactState c = interner.compact(initial);
    return steps.metric_direct(c.ref(), handled);
  };
  bool handled = false;
  CHECK(metric_of("(x)", "(= (x) 2.5) (= (cost) 1)", handled) == verify::Rational(model::Number::parse("2.5")));
  CHECK(handled);
  CHECK(!metric_of("(x)", "(= (cost) 1)", handled).has_value());  // x undefined: the fallback, as metric()
  CHECK(handled);
  CHECK(!metric_of("(+ (x) 1)", "(= (x) 2)", handled).has_value());  // an expression: metric() decides
  CHECK(!handled);
}

TEST_CASE("compiled steps agree with the validator on a road grid") {
  std::string objects, init = "(at p0) (= (total-cost) 0)";
  for (int i = 0; i < 12; ++i) {
    objects += " p" + std::to_string(i);
    init += " (road p" + std::to_string(i) + " p" + std::to_string((i + 1) % 12) + ") (= (length p" +
            std::to_string(i) + " p" + std::to_string((i + 1) % 12) + ") " + std::to_string(1 + i % 4) + ".25)";
  }
  const std::string problem = "(define (problem ring) (:domain roads) (:objects" + objects + " - place) (:init " +
                              init + ") (:goal (at p11)) (:metric minimize (total-cost)))";
  const Agreement r = compare_with_validator(cli_test::kRoadDomain, problem, 100);
  CHECK(r.states == 100);  // the ring with its growing total-cost: every state new
  CHECK(r.mismatches == 0);
  CHECK(r.fallbacks == 0);
  CHECK(r.applied == 100);
}

TEST_CASE("a value beyond the validator's 10,000 digits, assigned or increased, is left to the validator") {
  // x = 10^18 squared (or x + x^2) per step: 18 * 2^k digits, so the tenth step passes 10,000 digits.
  for (const std::string effect : {"(assign (x) (* (x) (x)))", "(increase (x) (* (x) (x)))"}) {
    CAPTURE(effect);
    const std::string domain =
        "(define (domain big) (:requirements :strips :fluents) (:functions (x)) (:action square :parameters () "
        ":precondition (>= (x) 0) :effect " +
        effect + "))";
    const std::string problem =
        "(define (problem p) (:domain big) (:init (= (x) 1000000000000000000)) (:goal (< (x) 0)))";
    const Agreement r = compare_with_validator(domain, problem, 100);
    CHECK(r.mismatches == 0);
    CHECK(r.states == 10);
    CHECK(r.applied == 9);
    CHECK(r.fallbacks == 1);
  }
}
