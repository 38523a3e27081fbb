#include "model/dsl.hpp"

#include <doctest/doctest.h>

#include "model/error.hpp"

using namespace auvplan::model;
using namespace auvplan::model::dsl;

namespace {

struct Logistics {
  DomainBuilder d{"logistics"};
  Type location = d.type("location");
  Type truck = d.type("truck");
  Predicate at = d.predicate("at", {{"?t", truck}, {"?l", location}});
  Predicate road = d.predicate("road", {{"?a", location}, {"?b", location}});
  Function fuel = d.function("fuel", {{"?t", truck}});
  Function distance = d.function("distance", {{"?a", location}, {"?b", location}});
  Function total_cost = d.function("total-cost");
};

}  // namespace

TEST_CASE("an action reads like its PDDL and builds the model tree") {
  Logistics l;
  ActionBuilder drive = l.d.action("drive");
  const Var t = drive.parameter("?t", l.truck);
  const Var a = drive.parameter("?a", l.location);
  const Var b = drive.parameter("?b", l.location);
  drive.precondition(l.at(t, a) && l.road(a, b) && l.fuel(t) >= l.distance(a, b));
  drive.effect({!l.at(t, a), l.at(t, b), decrease(l.fuel(t), l.distance(a, b)),
                increase(l.total_cost(), num("0.5") * l.distance(a, b) + 1)});
  const Domain domain = l.d.build();

  REQUIRE(domain.actions.size() == 1);
  const Action& action = domain.actions[0];
  CHECK(action.parameters.size() == 3);
  CHECK(action.parameters[0] == TypedName{"?t", {"truck"}});
  REQUIRE(action.precondition.kind == Condition::Kind::And);
  CHECK(action.precondition.children.size() == 3);  // flattened, like (and a b c)
  CHECK(action.precondition.children[2].kind == Condition::Kind::Compare);
  CHECK(action.precondition.children[2].comparison == Comparison::GreaterEqual);
  REQUIRE(action.effects.size() == 4);
  CHECK(action.effects[0].kind == Effect::Kind::Delete);
  CHECK(action.effects[1].kind == Effect::Kind::Add);
  CHECK(action.effects[2].op == NumericOp::Decrease);
  const Expression& cost = action.effects[3].value;
  REQUIRE(cost.kind == Expression::Kind::Arithmetic);
  CHECK(cost.op == ArithmeticOp::Add);
  CHECK(cost.operands[0].operands[0].constant == Number::parse("0.5"));
  CHECK(cost.operands[0].operands[0].constant.text() == "0.5");  // exact, as written
  CHECK(cost.operands[1].constant == Number::from_integer(1));
}

TEST_CASE("build() names the action and parameter of a type error") {
  Logistics l;
  ActionBuilder drive = l.d.action("drive");
  const Var t = drive.parameter("?t", l.truck);
  const Var a = drive.parameter("?a", l.location);
  drive.precondition(l.at(a, t));  // arguments swapped
  try {
    (void)l.d.build();
    FAIL("expected a ModelError");
  } catch (const ModelError& e) {
    const std::string what = e.what();
    CHECK(what.find("drive") != std::string::npos);
    CHECK(what.find("?a") != std::string::npos);
  }
}

TEST_CASE("build() rejects an arity error and an undeclared fluent") {
  {
    Logistics l;
    ActionBuilder drive = l.d.action("drive");
    const Var t = drive.parameter("?t", l.truck);
    drive.precondition(l.at(t));
    CHECK_THROWS_AS((void)l.d.build(), ModelError);
  }
  {
    Logistics l;
    ActionBuilder drive = l.d.action("drive");
    const Var t = drive.parameter("?t", l.truck);
    const Function undeclared{"speed", {"truck"}};
    drive.effect({increase(undeclared(t), 1)});
    CHECK_THROWS_AS((void)l.d.build(), ModelError);
  }
}

TEST_CASE("only atoms and negated atoms are effects; numeric effects need a fluent target") {
  Logistics l;
  const Var t = DomainBuilder::variable("?t", l.truck);
  const Var a = DomainBuilder::variable("?a", l.location);
  CHECK_THROWS_AS(Eff(l.at(t, a) && l.at(t, a)), ModelError);
  CHECK_THROWS_AS(increase(l.fuel(t) + 1, 2), ModelError);
  CHECK(Eff(!l.at(t, a)).e.kind == Effect::Kind::Delete);
}

TEST_CASE("a problem is built and checked against its domain") {
  Logistics l;
  ActionBuilder drive = l.d.action("drive");
  const Var t = drive.parameter("?t", l.truck);
  const Var a = drive.parameter("?a", l.location);
  const Var b = drive.parameter("?b", l.location);
  drive.precondition(l.at(t, a) && l.road(a, b));
  drive.effect({!l.at(t, a), l.at(t, b)});
  const Domain domain = l.d.build();

  ProblemBuilder p(domain, "p1");
  const Obj t1 = p.object("t1", l.truck);
  const Obj x = p.object("x", l.location);
  const Obj y = p.object("y", l.location);
  p.init(l.at(t1, x)).init(l.road(x, y)).init(l.fuel(t1), "12.5").init(l.distance(x, y), "3");
  p.goal(l.at(t1, y)).minimize(l.total_cost());
  const Problem problem = p.build();
  CHECK(problem.objects.size() == 3);
  CHECK(problem.initial_atoms.size() == 2);
  CHECK(problem.initial_values[0].value == Number::parse("12.5"));
  REQUIRE(problem.metric.has_value());
  CHECK(problem.metric->minimize);

  ProblemBuilder bad(domain, "p2");
  const Obj t2 = bad.object("t2", l.truck);
  bad.init(l.at(t2, t2));  // a truck is not a location
  bad.goal(l.at(t2, t2));
  CHECK_THROWS_AS((void)bad.build(), ModelError);
}
