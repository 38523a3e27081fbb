// The checker's goal bound for the claim "bound" (verify/certificate_goal_bound.hpp): the cost per unit of a numeric
// goal's shortfall, from the least cost and the most growth of each action over the reachable states.
#include "verify/certificate_goal_bound.hpp"

#include <doctest/doctest.h>

#include <string>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"

using namespace auvplan;

namespace {

struct Bound {
  verify::GoalCostBound h;
  std::string description;
};

// Actions dig (adds `gain` to (dug), costs `cost`) and rest (costs 1); goal (>= (dug) 10), or `goal`.
Bound bound_of(const std::string& gain, const std::string& cost, const std::string& goal = "(>= (dug) 10)",
               const std::string& extra_effect = "") {
  const model::Domain d = model::read_domain(
      "(define (domain d) (:requirements :typing :fluents) (:types tool) (:predicates (ready)) "
      "(:functions (dug) (tired) (total-cost) (power ?t - tool)) "
      "(:action dig :parameters (?t - tool) :precondition (ready) "
      ":effect (and (increase (dug) " +
      gain + ") (increase (total-cost) " + cost + ") (increase (tired) 1)" + extra_effect +
      ")) (:action rest :parameters () :precondition (ready) :effect (and (assign (tired) 0) (increase (total-cost) "
      "1))))");
  const model::Problem p = model::read_problem(
      "(define (problem p) (:domain d) (:objects spade shovel - tool) (:init (ready) (= (dug) 0) (= (tired) 0) "
      "(= (total-cost) 0) (= (power spade) 2) (= (power shovel) 5)) (:goal " +
          goal + ") (:metric minimize (total-cost)))",
      d);
  model::GroundingOptions o;
  o.relaxed_reachability = false;
  const model::GroundTask task = model::ground(d, p, o);
  const verify::CertificateCosts costs = verify::analyse_certificate_costs(d, p);
  INFO(costs.reason);
  REQUIRE(costs.supported);
  verify::GoalCostBound h(task, costs);
  return {h, h.describe()};
}

verify::Rational h_at(const verify::GoalCostBound& h, const verify::Rational& dug) {
  std::vector<std::optional<verify::Rational>> values;
  for (const auto& f : h.functions()) values.push_back(f.name == "dug" ? std::optional(dug) : std::nullopt);
  return h(values, std::vector<bool>(h.atoms().size(), false));
}

}  // namespace

TEST_CASE("the least cost per unit of growth: the spade's 3 per 2 against the shovel's 3 per 5") {
  const Bound b = bound_of("(power ?t)", "(+ 2 (/ (power ?t) (power ?t)))");
  // dig with the spade: +2 for 3; with the shovel: +5 for 3: 3/5 per unit.
  REQUIRE(b.h.enabled());
  INFO(b.description);
  CHECK(b.description == "0.6 per unit of 1 * (dug) short of 10");
  CHECK(h_at(b.h, verify::Rational(0)) == verify::Rational(6));  // 10 short: 6
  CHECK(h_at(b.h, verify::Rational(7)) == verify::Rational::fraction("9", "5"));
  CHECK(h_at(b.h, verify::Rational(10)) == verify::Rational(0));
  CHECK(h_at(b.h, verify::Rational(12)) == verify::Rational(0));
}

TEST_CASE("a state-dependent cost: its least value over the reachable states (tired >= 0)") {
  // cost 1 + tired >= 1, gain 5 (shovel) or 2: 1/5 per unit.
  const Bound b = bound_of("(power ?t)", "(+ 1 (tired))");
  INFO(b.description);
  CHECK(h_at(b.h, verify::Rational(0)) == verify::Rational(2));
}

TEST_CASE("no bound where growth is unbounded, free or by assignment, or the goal is not linear in one function") {
  CHECK_FALSE(bound_of("(tired)", "1").h.enabled());     // tired >= 0 has no upper bound
  CHECK_FALSE(bound_of("(power ?t)", "0").h.enabled());  // growth at no cost
  CHECK_FALSE(bound_of("(power ?t)", "1", "(>= (dug) 10)", " (assign (dug) 3)").h.enabled());
  CHECK_FALSE(bound_of("(power ?t)", "1", "(>= (+ (dug) (tired)) 10)").h.enabled());
  CHECK_FALSE(bound_of("(power ?t)", "1", "(ready)").h.enabled());
  // (<= (dug) 10): dug only grows; the condition needs no growth of -dug that any action offers.
  CHECK_FALSE(bound_of("(power ?t)", "1", "(<= (dug) 10)").h.enabled());
}
