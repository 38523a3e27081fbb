#include "model/requirements.hpp"

#include <doctest/doctest.h>

#include "model/pddl_reader.hpp"

using namespace auvplan::model;

namespace {
using Strings = std::vector<std::string>;

Strings used(const std::string& body, const std::string& header = "") {
  return used_requirements(read_domain("(define (domain r) " + header + " " + body + ")"));
}
}  // namespace

TEST_CASE("the requirements used are found from the formulas, in canonical order") {
  const std::string preds = "(:predicates (p ?x) (q))";
  CHECK(used(preds + "(:action a :parameters (?x) :precondition (p ?x) :effect (not (q)))") == Strings{":strips"});
  CHECK(used("(:types t)" + preds) == Strings{":strips", ":typing"});
  CHECK(used(preds + "(:action a :precondition (not (q)) :effect (q))") ==
        Strings{":strips", ":negative-preconditions"});
  CHECK(used(preds + "(:action a :parameters (?x ?y) :precondition (= ?x ?y) :effect (q))") ==
        Strings{":strips", ":equality"});
  CHECK(used(preds + "(:action a :parameters (?x ?y) :precondition (not (= ?x ?y)) :effect (q))") ==
        Strings{":strips", ":negative-preconditions", ":equality"});
  CHECK(used(preds + "(:action a :precondition (not (and (q) (q))) :effect (q))") ==
        Strings{":strips", ":disjunctive-preconditions"});
  CHECK(used(preds + "(:action a :precondition (exists (?x) (p ?x)) :effect (forall (?y) (p ?y)))") ==
        Strings{":strips", ":existential-preconditions", ":conditional-effects"});
  CHECK(used(preds + "(:action a :effect (when (forall (?y) (p ?y)) (q)))") ==
        Strings{":strips", ":universal-preconditions", ":conditional-effects"});
  CHECK(used("(:functions (total-cost)) (:action a :effect (increase (total-cost) 1))") ==
        Strings{":strips", ":action-costs"});
  CHECK(used("(:functions (total-cost) (fuel))") == Strings{":strips", ":fluents"});
  // Declared but unused requirements do not count.
  CHECK(used(preds, "(:requirements :adl :typing :fluents)") == Strings{":strips"});
}

TEST_CASE("a problem adds what its goal uses") {
  const Domain d = read_domain("(define (domain r) (:predicates (p ?x)))");
  const Problem p = read_problem("(define (problem q) (:domain r) (:objects a) (:init) (:goal (not (p a))))", d);
  CHECK(used_requirements(d) == Strings{":strips"});
  CHECK(used_requirements(d, &p) == Strings{":strips", ":negative-preconditions"});
}

TEST_CASE("supported and unsupported requirements") {
  for (const char* r : {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
                        ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
                        ":conditional-effects", ":adl", ":fluents", ":numeric-fluents", ":action-costs"}) {
    CHECK(is_supported_requirement(r));
  }
  for (const char* r : {":durative-actions", ":derived-predicates", ":timed-initial-literals", ":preferences",
                        ":constraints", ":object-fluents", "strips", ":time"}) {
    CHECK_FALSE(is_supported_requirement(r));
  }
}
