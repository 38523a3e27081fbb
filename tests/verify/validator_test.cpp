#include "verify/validator.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "model/dsl.hpp"
#include "verify/plan_file.hpp"

using namespace auvplan::model;
using namespace auvplan::model::dsl;
using auvplan::verify::GroundName;
using auvplan::verify::parse_plan;
using auvplan::verify::Rational;
using auvplan::verify::validate;
using auvplan::verify::ValidationFailure;
using auvplan::verify::ValidationOptions;
using auvplan::verify::ValidationResult;

namespace {

// A small delivery domain that exercises every part of the condition and effect language.
struct Delivery {
  Domain domain;
  Problem problem;

  Delivery() {
    DomainBuilder d("delivery");
    const Type place = d.type("place");
    const Type robot = d.type("robot");
    const Type item = d.type("item");
    const Type heavy = d.type("heavy", item);
    const Obj depot = d.constant("depot", place);
    const Predicate at = d.predicate("at", {{"?r", robot}, {"?p", place}});
    const Predicate link = d.predicate("link", {{"?a", place}, {"?b", place}});
    const Predicate item_at = d.predicate("item_at", {{"?i", item}, {"?p", place}});
    const Predicate holding = d.predicate("holding", {{"?r", robot}, {"?i", item}});
    const Predicate broken = d.predicate("broken", {{"?r", robot}});
    const Predicate visited = d.predicate("visited", {{"?p", place}});
    const Predicate lit = d.predicate("lit", {{"?p", place}});
    const Function battery = d.function("battery", {{"?r", robot}});
    const Function dist = d.function("dist", {{"?a", place}, {"?b", place}});
    const Function speed = d.function("speed", {{"?r", robot}});
    const Function load = d.function("load", {{"?r", robot}});
    const Function capacity = d.function("capacity", {{"?r", robot}});
    const Function weight = d.function("weight", {{"?i", item}});
    const Function total_cost = d.function("total_cost");

    ActionBuilder move = d.action("move");
    const Var r = move.parameter("?r", robot), from = move.parameter("?from", place), to = move.parameter("?to", place);
    move.precondition(at(r, from) && link(from, to) && !broken(r) && battery(r) >= dist(from, to));
    move.effect({!at(r, from), at(r, to), visited(to), decrease(battery(r), dist(from, to)),
                 increase(total_cost(), dist(from, to) / speed(r))});

    ActionBuilder pick = d.action("pick");
    const Var pr = pick.parameter("?r", robot), pi = pick.parameter("?i", item), pp = pick.parameter("?p", place);
    pick.precondition(at(pr, pp) && item_at(pi, pp) && load(pr) + weight(pi) <= capacity(pr));
    pick.effect({holding(pr, pi), !item_at(pi, pp), increase(load(pr), weight(pi)), increase(total_cost(), 1)});

    ActionBuilder drop = d.action("drop");
    const Var dr = drop.parameter("?r", robot), di = drop.parameter("?i", item), dp = drop.parameter("?p", place);
    drop.precondition(at(dr, dp) && holding(dr, di));
    drop.effect(
        {!holding(dr, di), item_at(di, dp), decrease(load(dr), weight(di)), increase(total_cost(), num("0.5"))});

    const Var q = DomainBuilder::variable("?p", place);
    const Var any_item = DomainBuilder::variable("?i", item);
    ActionBuilder light_all = d.action("light_all");
    const Var lr = light_all.parameter("?r", robot);
    light_all.precondition(forall({q}, implies(link(depot, q), visited(q))));
    light_all.effect({forall_effect({q}, {when(visited(q), {lit(q)})}), increase(total_cost(), num("0.1"))});

    ActionBuilder signal = d.action("signal");
    const Var sr = signal.parameter("?r", robot);
    signal.precondition(at(sr, depot) || exists({any_item}, holding(sr, any_item)));
    signal.effect({increase(total_cost(), num("0.2"))});

    ActionBuilder calibrate = d.action("calibrate");
    const Var cr = calibrate.parameter("?r", robot), cp = calibrate.parameter("?p", place),
              cq = calibrate.parameter("?q", place);
    calibrate.precondition(!same(cp, cq));
    calibrate.effect({assign(battery(cr), dist(cp, cq)), assign(battery(cr), dist(cq, cp))});

    ActionBuilder stay = d.action("stay");
    const Var yr = stay.parameter("?r", robot), yp = stay.parameter("?p", place);
    stay.precondition(at(yr, yp));
    stay.effect({!at(yr, yp), at(yr, yp), increase(total_cost(), num("0.25"))});

    ActionBuilder charge = d.action("charge");
    const Var hr = charge.parameter("?r", robot);
    charge.precondition(at(hr, depot));
    charge.effect({increase(battery(hr), 10), increase(battery(hr), num("2.5")), decrease(battery(hr), num("0.5")),
                   scale_up(speed(hr), 3), scale_down(speed(hr), 2)});

    ActionBuilder overcharge = d.action("overcharge");
    const Var orr = overcharge.parameter("?r", robot);
    overcharge.effect({assign(battery(orr), 1), increase(battery(orr), 1)});

    ActionBuilder drain = d.action("drain");
    const Var xr = drain.parameter("?r", robot);
    drain.effect({scale_down(battery(xr), load(xr))});

    domain = d.build();

    ProblemBuilder p(domain, "deliver_box");
    const Obj a = p.object("a", place), b = p.object("b", place), c = p.object("c", place);
    const Obj r1 = p.object("r1", robot), r2 = p.object("r2", robot), r3 = p.object("r3", robot);
    const Obj box1 = p.object("box1", item), anvil = p.object("anvil", heavy);
    p.init(link(depot, a)).init(link(a, depot)).init(link(a, b)).init(link(b, a)).init(link(b, c)).init(link(c, b));
    p.init(link(depot, c));  // no (dist depot c): reading it is an undefined-fluent failure
    p.init(dist(depot, a), "10").init(dist(a, depot), "10").init(dist(a, b), "2.5").init(dist(b, a), "3");
    p.init(dist(b, c), "0.1").init(dist(c, b), "0.1");
    p.init(at(r1, depot)).init(at(r2, depot)).init(at(r3, depot)).init(broken(r3));
    p.init(battery(r1), "20").init(battery(r2), "50").init(battery(r3), "100");
    p.init(speed(r1), "1.2").init(speed(r2), "0").init(speed(r3), "1");
    p.init(load(r1), "0").init(capacity(r1), "10").init(load(r3), "0");
    p.init(weight(box1), "4").init(weight(anvil), "7.5");
    p.init(item_at(box1, a)).init(item_at(anvil, a));
    p.init(total_cost(), "0");
    p.goal(item_at(box1, b) && battery(r1) >= 1);
    p.minimize(total_cost());
    problem = p.build();
  }

  ValidationResult run(const std::string& plan) const { return validate(domain, problem, parse_plan(plan)); }
};

// The failure's message, or "valid" / "valid, metric = X".
std::string outcome(const ValidationResult& r) {
  return r.summary();
}

Rational dec(const char* text) {
  return Rational(Number::parse(text));
}

}  // namespace

TEST_CASE("a valid plan and its exact metric") {
  const Delivery t;
  const auto r = t.run("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  REQUIRE(r.valid);
  CHECK_FALSE(r.failure);
  // 10/1.2 + 1 + 2.5/1.2 + 0.5 = 143/12.
  REQUIRE(r.metric);
  CHECK(*r.metric == Rational::fraction("143", "12"));
  CHECK(r.summary() == "valid, metric = 143/12 (~11.916667)");
  CHECK(*r.metric_value() == doctest::Approx(143.0 / 12.0));
  CHECK(r.minimize);
  CHECK(r.notes.empty());
  // The trace: the initial state and one state per step.
  REQUIRE(r.trace.size() == 5);
  CHECK(r.trace[0].holds(GroundName{"item_at", {"box1", "a"}}));
  CHECK(r.trace[2].holds(GroundName{"holding", {"r1", "box1"}}));
  CHECK(*r.trace[2].value(GroundName{"load", {"r1"}}) == Rational(4));
  CHECK(*r.trace[3].value(GroundName{"battery", {"r1"}}) == dec("7.5"));
  CHECK(r.trace[4].holds(GroundName{"item_at", {"box1", "b"}}));
  CHECK_FALSE(r.trace[4].holds(GroundName{"holding", {"r1", "box1"}}));
  CHECK(*r.trace[4].value(GroundName{"load", {"r1"}}) == Rational(0));
  CHECK(r.trace[4].holds(GroundName{"visited", {"b"}}));
  // What no action changes (links, distances, weights, ...) is stored once and shared along the trace.
  REQUIRE(r.trace[0].statics);
  CHECK(r.trace[4].statics == r.trace[0].statics);
  CHECK(r.trace[0].statics->atoms.contains(GroundName{"link", {"depot", "a"}}));
  CHECK_FALSE(r.trace[0].atoms.contains(GroundName{"link", {"depot", "a"}}));
  CHECK(r.trace[4].holds(GroundName{"link", {"depot", "a"}}));
  CHECK(*r.trace[4].value(GroundName{"dist", {"a", "b"}}) == dec("2.5"));
  CHECK(r.trace[0] == auvplan::verify::initial_state(t.problem));  // the same contents, split differently
  CHECK_FALSE(r.trace[1] == r.trace[0]);
  CHECK(r.trace[4].to_string().find("(= (dist a b) 2.5)\n") != std::string::npos);
}

TEST_CASE("without keep_trace the validator holds two states; on_state sees every one, the verdict is the same") {
  const Delivery t;
  const auto plan = parse_plan("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  std::vector<std::size_t> steps;
  std::vector<Rational> battery;
  ValidationOptions options;
  options.keep_trace = false;
  options.on_state = [&](std::size_t i, const auvplan::verify::State& s) {
    steps.push_back(i);
    battery.push_back(*s.value(GroundName{"battery", {"r1"}}));
  };
  const ValidationResult r = validate(t.domain, t.problem, plan, options);
  const ValidationResult full = t.run("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  REQUIRE(r.valid);
  CHECK(*r.metric == Rational::fraction("143", "12"));
  REQUIRE(r.trace.size() == 2);  // the initial and the final state
  CHECK(r.trace[0] == full.trace[0]);
  CHECK(r.trace[1] == full.trace[4]);
  CHECK(steps == std::vector<std::size_t>{0, 1, 2, 3, 4});
  REQUIRE(battery.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(battery[i] == *full.trace[i].value(GroundName{"battery", {"r1"}}));
  // A failure at step 3: the states before it, the trace ending at step 2 (the initial and that one).
  steps.clear();
  battery.clear();
  const ValidationResult bad = validate(t.domain, t.problem,
                                        parse_plan("(move r1 depot a)\n(pick r1 box1 a)\n"
                                                   "(drop r1 box1 b)\n"),
                                        options);
  REQUIRE_FALSE(bad.valid);
  CHECK(bad.failure->step == 3);
  CHECK(steps == std::vector<std::size_t>{0, 1, 2});
  REQUIRE(bad.trace.size() == 2);
  CHECK(bad.trace[1] == full.trace[2]);
}

TEST_CASE("a metric that is a finite decimal is printed exactly") {
  Delivery t;
  t.problem.metric->expression = Expression::arithmetic(
      ArithmeticOp::Add, {Expression::of(FluentTerm{"battery", {Term{"r1"}}}), Expression::number("0.1")});
  const auto r = t.run("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  CHECK(outcome(r) == "valid, metric = 7.6");
}

TEST_CASE("subtypes, quantified and disjunctive preconditions that hold; conditional forall effects") {
  const Delivery t;
  // anvil is heavy, a subtype of item; signal holds through the exists; light_all lights only visited places.
  const auto r = t.run(
      "(move r1 depot a)\n(pick r1 anvil a)\n(signal r1)\n(drop r1 anvil a)\n(pick r1 box1 a)\n(move r1 a b)\n"
      "(drop r1 box1 b)\n(move r1 b c)\n(light_all r1)\n");
  REQUIRE(r.valid);
  const auto& last = r.trace.back();
  CHECK(last.holds(GroundName{"lit", {"a"}}));
  CHECK(last.holds(GroundName{"lit", {"b"}}));
  CHECK(last.holds(GroundName{"lit", {"c"}}));
  CHECK_FALSE(last.holds(GroundName{"lit", {"depot"}}));
  // 25/3 + 1 + 0.2 + 0.5 + 1 + 25/12 + 0.5 + 0.1/1.2 + 0.1 = 25/3 + 25/12 + 1/12 + 3.3 = 10.5 + 3.3
  CHECK(*r.metric == dec("13.8"));
}

TEST_CASE("several increases of one fluent add up; scale-ups and scale-downs multiply") {
  const Delivery t;
  const auto r = t.run("(charge r1)\n");
  REQUIRE(r.trace.size() == 2);
  CHECK(*r.trace[1].value(GroundName{"battery", {"r1"}}) == Rational(32));  // 20 + 10 + 2.5 - 0.5
  CHECK(*r.trace[1].value(GroundName{"speed", {"r1"}}) == dec("1.8"));      // 1.2 * 3 / 2
  CHECK(outcome(r) == "goal not satisfied: (item_at box1 b) is false");
}

TEST_CASE("an atom both deleted and added stays true, with a note") {
  const Delivery t;
  const auto r = t.run("(stay r1 depot)\n");
  CHECK(r.trace[1].holds(GroundName{"at", {"r1", "depot"}}));
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0] ==
        "step 1 (stay r1 depot): (at r1 depot) is both deleted and added; deletes apply first (as in VAL), so it is "
        "true after the step");
}

TEST_CASE("two assigns of the same value are consistent") {
  const Delivery t;
  const auto r = t.run("(calibrate r1 b c)\n");
  CHECK(*r.trace[1].value(GroundName{"battery", {"r1"}}) == dec("0.1"));
}

TEST_CASE("an empty plan is checked against the goal in the initial state") {
  const Delivery t;
  const auto r = t.run("; nothing\n");
  CHECK_FALSE(r.valid);
  CHECK(r.trace.size() == 1);
  CHECK(r.failure->kind == ValidationFailure::Kind::GoalFalse);
  CHECK(r.failure->step == 0);
}

// ---- invalid plans: each asserts the step and the message ----

TEST_CASE("invalid: unsatisfied atom precondition") {
  const auto r = Delivery().run("(move r1 depot a)\n\n(move r1 b c)\n");
  REQUIRE(r.failure);
  CHECK(r.failure->kind == ValidationFailure::Kind::PreconditionFalse);
  CHECK(r.failure->step == 2);
  CHECK(r.failure->line == 3);
  CHECK(r.failure->action == "(move r1 b c)");
  CHECK(r.failure->message() == "step 2 (move r1 b c): (at r1 b) is false");
  CHECK(r.trace.size() == 2);  // the initial state and the state after step 1
}

TEST_CASE("invalid: numeric precondition, with the values of its terms") {
  const auto s = Delivery().run("(move r1 depot a)\n(move r1 a depot)\n(move r1 depot a)\n");
  CHECK(s.failure->kind == ValidationFailure::Kind::PreconditionFalse);
  CHECK(s.failure->message() == "step 3 (move r1 depot a): (>= (battery r1) (dist depot a)) is false: 0 >= 10");
  const auto u = Delivery().run("(move r1 depot a)\n(pick r1 box1 a)\n(pick r1 anvil a)\n");
  CHECK(u.failure->message() ==
        "step 3 (pick r1 anvil a): (<= (+ (load r1) (weight anvil)) (capacity r1)) is false: 11.5 <= 10 where "
        "(load r1) = 4, (weight anvil) = 7.5, (capacity r1) = 10");
}

TEST_CASE("invalid: unknown action") {
  const auto r = Delivery().run("(move r1 depot a)\n(FLY r1 a)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::UnknownAction);
  CHECK(r.failure->message() == "step 2 (fly r1 a): unknown action 'fly'");
}

TEST_CASE("invalid: unknown object") {
  const auto r = Delivery().run("(move r1 depot z)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::UnknownObject);
  CHECK(r.failure->message() == "step 1 (move r1 depot z): unknown object 'z' (argument 3)");
}

TEST_CASE("invalid: wrong arity") {
  const auto r = Delivery().run("(move r1 a)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::WrongArity);
  CHECK(r.failure->message() == "step 1 (move r1 a): wrong number of arguments: move takes 3 (?r ?from ?to), got 2");
}

TEST_CASE("invalid: wrong type") {
  const auto r = Delivery().run("(move box1 depot a)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::WrongType);
  CHECK(r.failure->message() ==
        "step 1 (move box1 depot a): argument 1 'box1' has type item, but ?r of move needs robot");
  const auto s = Delivery().run("(pick r1 depot a)\n");  // a constant of the wrong type
  CHECK(s.failure->message() ==
        "step 1 (pick r1 depot a): argument 2 'depot' has type place, but ?i of pick needs item");
}

TEST_CASE("invalid: undefined fluent read in a precondition, in an effect, and updated") {
  const auto r = Delivery().run("(move r1 depot c)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::UndefinedFluent);
  CHECK(
      r.failure->message() ==
      "step 1 (move r1 depot c): undefined fluent (dist depot c) in the precondition (>= (battery r1) (dist depot c))");
  const auto u = Delivery().run("(charge r3)\n(drain r2)\n");  // (load r2) is undefined
  CHECK(u.failure->step == 2);
  CHECK(u.failure->message() ==
        "step 2 (drain r2): undefined fluent (load r2) in the effect (scale-down (battery r2) (load r2))");
}

TEST_CASE("invalid: division by zero in an effect and in a scale-down") {
  const auto r = Delivery().run("(move r2 depot a)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::DivisionByZero);
  CHECK(r.failure->step == 1);
  CHECK(r.failure->message() ==
        "step 1 (move r2 depot a): division by zero in (/ (dist depot a) (speed r2)): (speed r2) = 0 in the effect "
        "(increase (total_cost) (/ (dist depot a) (speed r2)))");
  const auto s = Delivery().run("(drain r1)\n");  // (load r1) = 0
  CHECK(s.failure->kind == ValidationFailure::Kind::DivisionByZero);
  CHECK(s.failure->message() ==
        "step 1 (drain r1): division by zero in the effect (scale-down (battery r1) (load r1))");
}

TEST_CASE("invalid: unmet goal, naming the failing conjunct with its values") {
  const auto r = Delivery().run("(move r1 depot a)\n(pick r1 box1 a)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::GoalFalse);
  CHECK(r.failure->step == 0);
  CHECK(r.failure->action.empty());
  CHECK(r.failure->message() == "goal not satisfied: (item_at box1 b) is false");
  CHECK(r.trace.size() == 3);
  const auto s = Delivery().run(
      "(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n(calibrate r1 b c)\n(move r1 b c)\n");
  CHECK(s.failure->message() == "goal not satisfied: (>= (battery r1) 1) is false: 0 >= 1");
}

TEST_CASE("invalid: negative precondition violated") {
  const auto r = Delivery().run("(move r3 depot a)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::PreconditionFalse);
  CHECK(r.failure->message() == "step 1 (move r3 depot a): (not (broken r3)) is false: (broken r3) is true");
}

TEST_CASE("invalid: universally quantified precondition violated, naming the binding") {
  const auto r = Delivery().run("(move r1 depot a)\n(light_all r1)\n");
  CHECK(r.failure->message() ==
        "step 2 (light_all r1): (forall (?p - place) (imply (link depot ?p) (visited ?p))) is false for ?p = c: "
        "(imply (link depot c) (visited c)) is false: (link depot c) is true and (visited c) is false");
}

TEST_CASE("invalid: disjunction with an existential, none of which holds") {
  const auto r = Delivery().run("(move r1 depot a)\n(signal r1)\n");
  CHECK(r.failure->message() ==
        "step 2 (signal r1): (or (at r1 depot) (exists (?i - item) (holding r1 ?i))) is false: none of: (at r1 depot) "
        "is false; (exists (?i - item) (holding r1 ?i)) is false: none of its 2 bindings satisfies it");
}

TEST_CASE("invalid: term equality under a negation") {
  const auto r = Delivery().run("(calibrate r1 a a)\n");
  CHECK(r.failure->message() == "step 1 (calibrate r1 a a): (not (= a a)) is false: (= a a) is true");
}

TEST_CASE("invalid: two assigns of different values to one fluent") {
  const auto r = Delivery().run("(calibrate r1 a b)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::ConflictingEffects);
  CHECK(r.failure->message() ==
        "step 1 (calibrate r1 a b): (assign (battery r1) (dist a b)) and (assign (battery r1) (dist b a)) assign "
        "different values to (battery r1): 2.5 and 3");
}

TEST_CASE("invalid: an assign and an increase of one fluent") {
  const auto r = Delivery().run("(overcharge r1)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::ConflictingEffects);
  CHECK(r.failure->message() ==
        "step 1 (overcharge r1): (assign (battery r1) 1) and (increase (battery r1) 1) both update (battery r1) and "
        "their result depends on an order PDDL leaves undefined");
}

TEST_CASE("only the first failure is reported") {
  const auto r = Delivery().run("(move r1 depot a)\n(fly)\n(move r1 z z)\n");
  CHECK(r.failure->step == 2);
  CHECK_FALSE(r.valid);
}

TEST_CASE("undefined fluents in the goal and the metric") {
  Delivery t;
  t.problem.goal = Condition::all(
      {t.problem.goal, Condition::compare(Comparison::Less, Expression::of(FluentTerm{"load", {Term{"r2"}}}),
                                          Expression::number("1"))});
  const auto r = t.run("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  CHECK(r.failure->kind == ValidationFailure::Kind::UndefinedFluent);
  CHECK(r.failure->message() == "undefined fluent (load r2) in the goal (< (load r2) 1)");
  Delivery m;
  m.problem.metric->expression = Expression::of(FluentTerm{"speed", {Term{"r9"}}});
  const auto s = m.run("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  CHECK(s.failure->kind == ValidationFailure::Kind::MetricUndefined);
  CHECK(s.failure->message() == "undefined fluent (speed r9) in the metric (speed r9)");
}

TEST_CASE("total-time, when the domain declares no such fluent, counts the steps") {
  Delivery t;
  t.problem.metric->expression = Expression::of(FluentTerm{"total-time", {}});
  const auto r = t.run("(move r1 depot a)\n(pick r1 box1 a)\n(move r1 a b)\n(drop r1 box1 b)\n");
  CHECK(outcome(r) == "valid, metric = 4");
}
