#include "model/check.hpp"

#include <doctest/doctest.h>

#include <string>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"

using namespace auvplan::model;

namespace {

const std::string kData = std::string(AUVPLAN_SOURCE_DIR) + "/tests/model/data/";

const Domain& appendix_domain() {
  static const Domain d = read_domain_file(kData + "appendix_b_domain.pddl");
  return d;
}

std::string domain_error(const Domain& d) {
  try {
    check_domain(d);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string problem_error(const Problem& p) {
  try {
    check_problem(appendix_domain(), p);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

Action& action(Domain& d, const std::string& name) {
  for (Action& a : d.actions) {
    if (a.name == name) return a;
  }
  FAIL("no action " << name);
  return d.actions.front();
}

}  // namespace

TEST_CASE("the appendix B model passes the checks") {
  CHECK_NOTHROW(check_domain(appendix_domain()));
  CHECK_NOTHROW(
      check_problem(appendix_domain(), read_problem_file(kData + "appendix_b_problem.pddl", appendix_domain())));
}

TEST_CASE("domain mistakes name the action and parameter, predicate or fluent at fault") {
  Domain d = appendix_domain();
  action(d, "survey").parameters[1].types = {"place"};
  CHECK(domain_error(d) == "action 'survey', parameter '?to': unknown type 'place'");

  d = appendix_domain();
  action(d, "survey").precondition.children[0].atom.predicate = "auv_on";
  CHECK(domain_error(d) == "action 'survey': precondition: undeclared predicate 'auv_on'");

  d = appendix_domain();
  action(d, "transit_comm").effects[1].atom.arguments[0] = var("?via");
  CHECK(domain_error(d) ==
        "action 'transit_comm': effect: argument 1 of predicate 'auv_at' is '?via' of type "
        "'area', expected 'waypoint'");

  d = appendix_domain();
  action(d, "transit").effects[4].value.fluent.arguments.pop_back();
  CHECK(domain_error(d) == "action 'transit': effect: function 'time_transit' takes 2 arguments, got 1");

  d = appendix_domain();
  action(d, "transit").precondition.children[2].atom.arguments[1] = var("?elsewhere");
  CHECK(domain_error(d) == "action 'transit': precondition: undeclared variable '?elsewhere'");

  d = appendix_domain();
  action(d, "transit").effects[4].target.function = "total_tme";
  CHECK(domain_error(d) == "action 'transit': effect: undeclared function 'total_tme'");

  d = appendix_domain();
  action(d, "transit").effects[0].atom.arguments[0] = Term{"nowhere"};
  CHECK(domain_error(d) == "action 'transit': effect: unknown object or constant 'nowhere'");

  d = appendix_domain();
  action(d, "survey").effects[6].value.operands.pop_back();
  CHECK(domain_error(d) == "action 'survey': effect: '/' needs 2 operands, got 1");

  d = appendix_domain();
  action(d, "survey").precondition.children.push_back(Condition::negation(Condition::truth()));
  action(d, "survey").precondition.children.back().children.push_back(Condition::truth());
  CHECK(domain_error(d) == "action 'survey': precondition: 'not' needs 1 operand, got 2");
}

TEST_CASE("declaration mistakes: duplicates, names, the type hierarchy") {
  Domain d = appendix_domain();
  d.actions.push_back(d.actions[1]);
  CHECK(domain_error(d) == "action 'transit': duplicate action 'transit'");

  d = appendix_domain();
  d.actions[0].parameters[1].name = "?from";
  CHECK(domain_error(d) == "action 'survey': duplicate parameter '?from'");

  d = appendix_domain();
  d.predicates.push_back(d.predicates[2]);
  CHECK(domain_error(d) == "predicate 'can_transit': duplicate predicate 'can_transit'");

  d = appendix_domain();
  d.functions[0].name = "Total_Time";
  CHECK(domain_error(d).starts_with("function 'Total_Time': invalid function name 'Total_Time'"));

  d = appendix_domain();
  d.actions[0].name = "forall";
  CHECK(domain_error(d) == "action 'forall': reserved name 'forall' used as a action name");

  d = appendix_domain();
  d.types = {TypeDecl{"waypoint", "area"}, TypeDecl{"area", "waypoint"}};
  CHECK(domain_error(d) == "type 'waypoint': the type hierarchy has a cycle");

  d = appendix_domain();
  d.types[1].parent = "region";
  CHECK(domain_error(d) == "type 'area': parent: unknown type 'region'");

  d = appendix_domain();
  d.constants.push_back(TypedName{"home", {"waypoint", "area"}});
  CHECK(domain_error(d) == "constants, constant 'home': must have exactly one type");
}

TEST_CASE("problem mistakes name the object, atom or fluent at fault") {
  const Problem good = read_problem_file(kData + "appendix_b_problem.pddl", appendix_domain());
  Problem p = good;
  p.domain_name = "other";
  CHECK(problem_error(p) == "problem 'survey_task': is for domain 'other', not 'auv_survey'");

  p = good;
  p.objects.push_back(TypedName{"wp3", {"area"}});
  CHECK(problem_error(p) == "problem 'survey_task': objects: duplicate object 'wp3'");

  p = good;
  p.objects[0].types = {"harbour"};
  CHECK(problem_error(p) == "problem 'survey_task': objects, object 'start': unknown type 'harbour'");

  p = good;
  p.initial_atoms[2].arguments[1] = Term{"wp10"};
  CHECK(problem_error(p) == "problem 'survey_task': init: unknown object or constant 'wp10'");

  p = good;
  p.initial_atoms[2].arguments[1] = Term{"r0"};
  CHECK(problem_error(p) ==
        "problem 'survey_task': init: argument 2 of predicate 'is_survey' is 'r0' of type "
        "'area', expected 'waypoint'");

  p = good;
  p.initial_values.push_back(p.initial_values[4]);
  CHECK(problem_error(p) == "problem 'survey_task': init: fluent (sonar_range) is given an initial value twice");

  p = good;
  p.goal.children[0].rhs.fluent.function = "area_height";
  CHECK(problem_error(p) == "problem 'survey_task': goal: undeclared function 'area_height'");

  // (total-time) is the plan length in a metric (docs/pddl.md), with no arguments, and nowhere else.
  p = good;
  p.metric->expression.fluent.function = "total-time";
  CHECK(problem_error(p) == "(no error)");
  p.metric->expression.fluent.arguments = {Term{"wp0"}};
  CHECK(problem_error(p) == "problem 'survey_task': metric: total-time takes no arguments, got 1");
  p = good;
  p.goal.children[0].rhs.fluent = FluentTerm{"total-time", {}};
  CHECK(problem_error(p) == "problem 'survey_task': goal: unsupported feature total-time (it needs durative actions)");
}

TEST_CASE("the item rules report which argument is at fault") {
  const Domain& d = appendix_domain();
  rules::Scope scope(d);
  scope.push({TypedName{"?w", {"waypoint"}}, TypedName{"?a", {"area"}}});
  const auto issue = rules::atom_issue(scope, Atom{"is_revisit", {var("?w"), var("?a"), var("?a")}});
  REQUIRE(issue.has_value());
  CHECK(issue->argument == 1);
  CHECK(!rules::atom_issue(scope, Atom{"is_revisit", {var("?w"), var("?w"), var("?a")}}).has_value());
  scope.pop(1);
  CHECK(rules::term_issue(scope, var("?a")) == "undeclared variable '?a'");
  CHECK(rules::name_issue("wp-1_b", "object") == std::nullopt);
  CHECK(rules::name_issue("1wp", "object").has_value());
}
