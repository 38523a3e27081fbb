// The checker's own dominance relation (verify/certificate_dominance.hpp): the directions it verifies, and the
// relation on states.
#include <doctest/doctest.h>

#include <string>

#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "verify/certificate_dominance.hpp"
#include "verify/validator.hpp"

using namespace auvplan;

namespace {

struct Task {
  model::Domain domain;
  model::Problem problem;
};

// A tank `fuel` used up by moves that need (>= (fuel) 1), and a counter `mark` given by `effect`.
Task tank(const std::string& effect) {
  Task t;
  t.domain = model::read_domain(
      "(define (domain d) (:requirements :typing :fluents) (:types place) (:predicates (at ?p - place)) "
      "(:functions (fuel) (mark) (total-cost)) "
      "(:action go :parameters (?a ?b - place) :precondition (and (at ?a) (>= (fuel) 1)) "
      ":effect (and (not (at ?a)) (at ?b) (decrease (fuel) 1) (increase (total-cost) 1) " +
      effect + ")))");
  t.problem = model::read_problem(
      "(define (problem p) (:domain d) (:objects x y - place) (:init (at x) (= (fuel) 3) (= (mark) 0) "
      "(= (total-cost) 0)) (:goal (at y)) (:metric minimize (total-cost)))",
      t.domain);
  return t;
}

verify::CertificateDominance dominance_of(const Task& t) {
  const auto costs = verify::analyse_certificate_costs(t.domain, t.problem);
  REQUIRE(costs.supported);
  return verify::analyse_certificate_dominance(t.domain, t.problem, costs);
}

}  // namespace

TEST_CASE("more fuel is never worse, and a lower counter that no condition reads") {
  CHECK(dominance_of(tank("(increase (mark) 1)")).describe() == "fuel more, mark less");
}

TEST_CASE("a value that an effect copies into the wrong direction is demoted to equal") {
  // (mark) := (fuel): more fuel gives a larger mark, but a lower mark was guessed better, so both must be equal.
  CHECK(dominance_of(tank("(assign (mark) (fuel))")).describe() == "none");
}

TEST_CASE("a conditional effect whose condition reads an ordered value demotes it") {
  CHECK(dominance_of(tank("(when (> (fuel) 2) (increase (mark) 1))")).describe() == "mark less");
}

TEST_CASE("the survey domain: less uncertainty and data, more width") {
  const model::Domain d = model::survey_domain();
  const model::Problem p = model::read_problem(
      "(define (problem p) (:domain auv_survey) (:objects s w - waypoint) (:init (auv_at s) (can_transit) "
      "(= (total_time) 0) (= (total_uncertainty) 0) (= (total_data) 0) (= (total_width) 0) (= (sonar_range) 100) "
      "(= (survey_speed) 1) (= (area_width) 10) (= (leg_length) 5) (= (survey_data) 0) (= (data_threshold) 1) "
      "(= (max_uncertainty) 1000) (= (uncertainty_survey) 1)) (:goal (>= (total_width) (area_width))) "
      "(:metric minimize (total_time)))",
      d);
  const auto costs = verify::analyse_certificate_costs(d, p);
  REQUIRE(costs.supported);
  const auto dom = verify::analyse_certificate_dominance(d, p, costs);
  CHECK(dom.describe() == "total_data less, total_uncertainty less, total_width more");

  // The relation on states: the same atoms, ordered values in the right directions.
  const verify::State s = verify::initial_state(d, p);
  verify::State t = s;
  t.fluents[{"total_uncertainty", {}}] = verify::Rational(3);
  CHECK(verify::dominance_group_hash(dom, costs, s) == verify::dominance_group_hash(dom, costs, t));
  CHECK(verify::same_dominance_group(dom, costs, s, t));
  CHECK(verify::dominates(dom, costs, s, t));
  CHECK_FALSE(verify::dominates(dom, costs, t, s));
  verify::State u = s;
  u.fluents[{"total_width", {}}] = verify::Rational(4);
  CHECK(verify::dominates(dom, costs, u, s));
  CHECK_FALSE(verify::dominates(dom, costs, u, t) == verify::dominates(dom, costs, t, u));
  verify::State w = s;
  w.atoms.insert({"can_survey", {}});
  CHECK_FALSE(verify::same_dominance_group(dom, costs, s, w));
  verify::State x = s;
  x.fluents[{"total_time", {}}] = verify::Rational(7);  // the cost function: no part of the group
  CHECK(verify::same_dominance_group(dom, costs, s, x));
}
