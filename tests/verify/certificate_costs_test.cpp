// The checker's cost analysis (verify/certificate_costs.hpp): which metrics it supports and why not.
#include <doctest/doctest.h>

#include <string>

#include "model/pddl_reader.hpp"
#include "verify/certificate_costs.hpp"

using namespace auvplan;

namespace {

// One action moving between places; `effect` adds its numeric effects, `metric` the problem's metric.
verify::CertificateCosts costs_of(const std::string& effect, const std::string& metric,
                                  const std::string& init = "(= (fuel) 10) (= (total-cost) 0) (= (step) 2)") {
  const model::Domain d = model::read_domain(
      "(define (domain d) (:requirements :typing :fluents) (:types place) (:predicates (at ?p - place)) "
      "(:functions (fuel) (total-cost) (step)) "
      "(:action go :parameters (?a ?b - place) :precondition (and (at ?a) (>= (fuel) 1)) "
      ":effect (and (not (at ?a)) (at ?b) " +
      effect + ")))");
  const model::Problem p = model::read_problem("(define (problem p) (:domain d) (:objects x y - place) (:init (at x) " +
                                                   init + ") (:goal (at y)) " + metric + ")",
                                               d);
  return verify::analyse_certificate_costs(d, p);
}

}  // namespace

TEST_CASE("a cost function increased by a value the sign analysis proves nonnegative is supported") {
  const auto c = costs_of("(increase (total-cost) (* 2 (step))) (increase (step) 1) (decrease (fuel) 1)",
                          "(:metric minimize (total-cost))");
  INFO(c.reason);
  CHECK(c.supported);
  CHECK(c.cost_functions == std::set<std::string>{"total-cost"});
  CHECK(c.nonnegative.contains("step"));        // 2, then increased by 1
  CHECK_FALSE(c.nonnegative.contains("fuel"));  // decreased
}

TEST_CASE("no metric: unit costs") {
  const auto c = costs_of("(decrease (fuel) 1)", "");
  CHECK(c.supported);
  CHECK(c.unit);
}

TEST_CASE("costs that may be negative, and metrics that are no linear form over cost functions, are unsupported") {
  SUBCASE("the cost reads a function that may become negative") {
    const auto c = costs_of("(increase (total-cost) (fuel)) (decrease (fuel) 1)", "(:metric minimize (total-cost))");
    CHECK_FALSE(c.supported);
    CHECK(c.reason.find(">= 0") != std::string::npos);
  }
  SUBCASE("a decrease of the minimised cost") {
    const auto c = costs_of("(decrease (total-cost) 1)", "(:metric minimize (total-cost))");
    CHECK_FALSE(c.supported);
  }
  SUBCASE("maximising a cost that only grows is a negative cost") {
    const auto c = costs_of("(increase (total-cost) 1)", "(:metric maximize (total-cost))");
    CHECK_FALSE(c.supported);
  }
  SUBCASE("maximising its negation is fine") {
    const auto c = costs_of("(increase (total-cost) 1)", "(:metric maximize (- 0 (total-cost)))");
    INFO(c.reason);
    CHECK(c.supported);
  }
  SUBCASE("the metric reads a state variable") {
    const auto c =
        costs_of("(increase (total-cost) 1) (decrease (fuel) 1)", "(:metric minimize (+ (total-cost) (fuel)))");
    CHECK_FALSE(c.supported);
    CHECK(c.reason.find("(fuel)") != std::string::npos);
  }
  SUBCASE("total-time without its declaration") {
    const auto c = costs_of("(increase (total-cost) 1)", "(:metric minimize (total-time))");
    CHECK_FALSE(c.supported);
    CHECK(c.reason.find("total-time") != std::string::npos);
  }
}
