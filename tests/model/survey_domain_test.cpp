#include "model/survey_domain.hpp"

#include <doctest/doctest.h>

#include <algorithm>

using namespace auvplan::model;

namespace {
bool has_atom_effect(const Action& a, Effect::Kind kind, const std::string& predicate) {
  return std::any_of(a.effects.begin(), a.effects.end(),
                     [&](const Effect& e) { return e.kind == kind && e.atom.predicate == predicate; });
}
std::size_t conjunct_count(const Action& a) {
  return a.precondition.kind == Condition::Kind::And ? a.precondition.children.size() : 1;
}
}  // namespace

TEST_CASE("the survey domain has appendix B's shape with its options off") {
  const Domain d = survey_domain();
  CHECK(d.name == "auv_survey");
  CHECK(d.types.size() == 2);
  CHECK(d.predicates.size() == 8);
  CHECK(d.functions.size() == 20);
  REQUIRE(d.actions.size() == 5);
  CHECK(d.actions[0].name == "survey");
  CHECK(d.actions[4].name == "transit_comm");
  CHECK(conjunct_count(d.actions[0]) == 5);
  CHECK(d.actions[0].effects.size() == 10);
  CHECK(conjunct_count(d.actions[1]) == 3);
  CHECK(d.find_predicate("has_survey") == nullptr);
  CHECK(d.find_function("comm_radius") == nullptr);
}

TEST_CASE("the deadlock-free option guards every transit with has_survey of its target") {
  const Domain d = survey_domain({.deadlock_free = true, .comm_guard = false});
  REQUIRE(d.find_predicate("has_survey") != nullptr);
  const Action* survey = d.find_action("survey");
  REQUIRE(survey != nullptr);
  CHECK(has_atom_effect(*survey, Effect::Kind::Delete, "has_survey"));
  for (const char* name : {"transit", "transit_gps", "transit_revisit", "transit_comm"}) {
    const Action* a = d.find_action(name);
    REQUIRE(a != nullptr);
    const auto& last = a->precondition.children.back();
    CHECK(last.kind == Condition::Kind::Atom);
    CHECK(last.atom.predicate == "has_survey");
    CHECK(last.atom.arguments[0].name == "?to");
  }
}

TEST_CASE("the communication guard compares the uncertainty with the area's radius") {
  const Domain d = survey_domain({.deadlock_free = false, .comm_guard = true});
  REQUIRE(d.find_function("comm_radius") != nullptr);
  const Action* comm = d.find_action("transit_comm");
  REQUIRE(comm != nullptr);
  const auto& guard = comm->precondition.children.back();
  CHECK(guard.kind == Condition::Kind::Compare);
  CHECK(guard.comparison == Comparison::Less);
  CHECK(guard.rhs.fluent.function == "comm_radius");
  CHECK(conjunct_count(*d.find_action("transit")) == 3);  // other transits unchanged
}

TEST_CASE("the navigation model caps the uncertainty every move leaves and credits a leg at its end (issue 14)") {
  const SurveyDomainOptions options = SurveyDomainOptions{}.with_navigation_model();
  const Domain d = survey_domain(options);
  REQUIRE(d.find_function("max_uncertainty") != nullptr);
  for (const Action& a : d.actions) {
    const auto& cap = a.precondition.children.back();
    CHECK(cap.kind == Condition::Kind::Compare);
    CHECK(cap.comparison == Comparison::LessEqual);
    CHECK(cap.rhs.fluent.function == "max_uncertainty");
  }
  CHECK(conjunct_count(*d.find_action("survey")) == 6);
  const Action& survey = *d.find_action("survey");
  const auto& guard = survey.precondition.children[3];
  CHECK(guard.comparison == Comparison::Greater);
  CHECK(guard.rhs.kind == Expression::Kind::Arithmetic);  // sonar_range > total_uncertainty + uncertainty_survey
  CHECK(guard.rhs.op == ArithmeticOp::Add);
  const SurveyModel m = survey_model(options);
  CHECK(m.invariants.back().name == "total_uncertainty_within_horizon");
}

TEST_CASE(
    "per leg (issue 16): the survey reads its leg's length and growth; the repaired guard asks for a leg with room") {
  const SurveyDomainOptions options = SurveyDomainOptions{.deadlock_free_repaired = true}.with_navigation_model();
  const Domain d = survey_domain(options);
  REQUIRE(d.find_function("leg_length") != nullptr);
  CHECK(d.find_function("leg_length")->parameters.size() == 2);
  CHECK(d.find_function("uncertainty_survey")->parameters.size() == 2);
  CHECK(survey_domain().find_function("leg_length")->parameters.empty());  // appendix B: one for every leg
  const Action& survey = *d.find_action("survey");
  const auto& guard =
      survey.precondition.children[3];  // sonar_range > total_uncertainty + (uncertainty_survey ?from ?to)
  REQUIRE(guard.rhs.operands.size() == 2);
  CHECK(guard.rhs.operands[1].fluent.function == "uncertainty_survey");
  CHECK(guard.rhs.operands[1].fluent.arguments == std::vector<Term>{{"?from"}, {"?to"}});
  // The repaired transit's "next survey possible" reads the largest growth of a leg out of its target.
  REQUIRE(d.find_function("uncertainty_survey_from") != nullptr);
  CHECK(d.find_function("uncertainty_survey_from")->parameters.size() == 1);
  CHECK(survey_domain().find_function("uncertainty_survey_from") == nullptr);
  const auto reads = [](const Condition& c, const std::string& function, const auto& self) -> bool {
    const auto in = [&](const Expression& e, const auto& expr_self) -> bool {
      if (e.kind == Expression::Kind::Fluent && e.fluent.function == function) return true;
      for (const Expression& o : e.operands)
        if (expr_self(o, expr_self)) return true;
      return false;
    };
    if (c.kind == Condition::Kind::Compare && (in(c.lhs, in) || in(c.rhs, in))) return true;
    for (const Condition& child : c.children)
      if (self(child, function, self)) return true;
    return false;
  };
  CHECK(reads(d.find_action("transit")->precondition, "uncertainty_survey_from", reads));
  CHECK_FALSE(reads(d.find_action("transit")->precondition, "uncertainty_survey", reads));
  CHECK(reads(survey.precondition, "uncertainty_survey", reads));
  const SurveyModel m = survey_model(options);
  for (const char* name : {"leg_length_nonnegative", "uncertainty_survey_nonnegative"}) {
    const auto a = std::find_if(m.assumptions.begin(), m.assumptions.end(),
                                [&](const NamedCondition& c) { return c.name == name; });
    REQUIRE(a != m.assumptions.end());
    CHECK(a->condition.kind == Condition::Kind::Forall);
  }
}

TEST_CASE("invariants and assumptions are named") {
  const SurveyModel m = survey_model();
  CHECK(m.invariants.size() == 8);
  CHECK(m.invariants[3].name == "total_time_nonnegative");
  CHECK(std::any_of(m.assumptions.begin(), m.assumptions.end(),
                    [](const NamedCondition& a) { return a.name == "survey_speed_positive"; }));
}

#include "model/pddl_reader.hpp"

TEST_CASE("the appendix B domain of the thesis is structurally identical to the DSL's (options off)") {
  const Domain from_thesis =
      read_domain_file(std::string(AUVPLAN_SOURCE_DIR) + "/tests/model/data/appendix_b_domain.pddl");
  Domain from_dsl = survey_domain();
  CHECK(from_thesis.name == from_dsl.name);
  CHECK(from_thesis.types == from_dsl.types);
  CHECK(from_thesis.predicates == from_dsl.predicates);
  CHECK(from_thesis.functions == from_dsl.functions);
  REQUIRE(from_thesis.actions.size() == from_dsl.actions.size());
  for (std::size_t i = 0; i < from_dsl.actions.size(); ++i) {
    CAPTURE(from_dsl.actions[i].name);
    CHECK(from_thesis.actions[i] == from_dsl.actions[i]);
  }
  // The thesis declares (:requirements :strips :typing :fluents); the DSL declares what the domain uses.
  from_dsl.requirements = from_thesis.requirements;
  CHECK(from_thesis == from_dsl);
}
