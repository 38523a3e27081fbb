#include "model/pddl_writer.hpp"

#include <doctest/doctest.h>

#include <cctype>
#include <filesystem>
#include <string>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"
#include "model/requirements.hpp"

using namespace auvplan::model;

namespace {

const std::string kData = std::string(AUVPLAN_SOURCE_DIR) + "/tests/model/data/";

// read(write(d)) == d, where the declared requirements of the copy are the used ones (the writer declares exactly
// those); the comparison therefore checks them separately and then compares everything else.
void check_domain_round_trip(const Domain& d) {
  const std::string text = write_domain(d);
  Domain copy = read_domain(text, "written.pddl");
  CHECK(copy.requirements == used_requirements(d));
  copy.requirements = d.requirements;
  CHECK(copy == d);
  CHECK(write_domain(copy) == text);  // and writing is stable
}

void check_problem_round_trip(const Problem& p, const Domain& d) {
  const std::string text = write_problem(p, d);
  const Problem copy = read_problem(text, d, "written.pddl");
  CHECK(copy == p);
  CHECK(write_problem(copy, d) == text);
}

}  // namespace

TEST_CASE("a small domain and problem are written exactly so") {
  const Domain d = read_domain(R"(
    (define (domain Small) (:requirements :adl :fluents)
      (:types wp - object base - wp)
      (:predicates (at ?w - wp) (done))
      (:functions (cost) (dist ?a ?b - wp))
      (:action go :parameters (?a ?b - wp)
        :precondition (and (at ?a) (not (= ?a ?b)) (< (dist ?a ?b) 1.50e2))
        :effect (and (not (at ?a)) (at ?b) (increase (cost) (* 0.5 (dist ?a ?b)))))
      (:action finish :effect (done))))");
  CHECK(write_domain(d) ==
        "(define (domain small)\n"
        "  (:requirements :strips :typing :negative-preconditions :equality :fluents)\n"
        "  (:types\n"
        "    wp - object\n"
        "    base - wp\n"
        "  )\n"
        "  (:predicates\n"
        "    (at ?w - wp)\n"
        "    (done)\n"
        "  )\n"
        "  (:functions\n"
        "    (cost)\n"
        "    (dist ?a ?b - wp)\n"
        "  )\n"
        "  (:action go\n"
        "    :parameters (?a ?b - wp)\n"
        "    :precondition (and\n"
        "      (at ?a)\n"
        "      (not (= ?a ?b))\n"
        "      (< (dist ?a ?b) 150)\n"
        "    )\n"
        "    :effect (and\n"
        "      (not (at ?a))\n"
        "      (at ?b)\n"
        "      (increase (cost) (* 0.5 (dist ?a ?b)))\n"
        "    )\n"
        "  )\n"
        "  (:action finish\n"
        "    :parameters ()\n"
        "    :effect (and\n"
        "      (done)\n"
        "    )\n"
        "  )\n"
        ")\n");
  const Problem p = read_problem(R"(
    (define (problem P1) (:domain small)
      (:objects a b - wp h - base)
      (:init (at a) (= (cost) 0) (= (dist a b) 1E1) (= (dist b a) -.25))
      (:goal (or (done) (at h)))
      (:metric minimize (+ (cost) 2)))
  )",
                                 d);
  CHECK(write_problem(p, d) ==
        "(define (problem p1)\n"
        "  (:domain small)\n"
        "  (:requirements :disjunctive-preconditions)\n"
        "  (:objects\n"
        "    a b - wp\n"
        "    h - base\n"
        "  )\n"
        "  (:init\n"
        "    (at a)\n"
        "    (= (cost) 0)\n"
        "    (= (dist a b) 10)\n"
        "    (= (dist b a) -0.25)\n"
        "  )\n"
        "  (:goal (or\n"
        "    (done)\n"
        "    (at h)\n"
        "  ))\n"
        "  (:metric minimize (+ (cost) 2))\n"
        ")\n");
  check_domain_round_trip(d);
  check_problem_round_trip(p, d);
}

TEST_CASE("the appendix B domain and problem round-trip") {
  const Domain d = read_domain_file(kData + "appendix_b_domain.pddl");
  const std::string text = write_domain(d);
  CHECK(text.find("(:requirements :strips :typing :fluents)\n") != std::string::npos);
  CHECK(text.find("(increase (total_time) (/ (+ (leg_length) (* 2 (total_uncertainty))) (survey_speed)))") !=
        std::string::npos);
  check_domain_round_trip(d);
  check_problem_round_trip(read_problem_file(kData + "appendix_b_problem.pddl", d), d);
}

TEST_CASE("object-typed names before typed ones keep their type; untyped domains stay untyped") {
  const Domain typed = read_domain(R"((define (domain t) (:types a b - object c - a)
    (:predicates (p ?x - object ?y - c ?z)) (:action go :parameters (?x ?y - object ?z - a) :effect (and))))");
  const std::string text = write_domain(typed);
  CHECK(text.find("    a b - object\n    c - a\n") != std::string::npos);
  CHECK(text.find("(p ?x - object ?y - c ?z)") != std::string::npos);
  CHECK(text.find(":parameters (?x ?y - object ?z - a)") != std::string::npos);
  check_domain_round_trip(typed);

  const Domain untyped = read_domain(
      "(define (domain u) (:predicates (p ?x) (q ?x ?y))"
      " (:action go :parameters (?x ?y) :precondition (p ?x) :effect (q ?x ?y)))");
  const std::string plain = write_domain(untyped);
  CHECK(plain.find("(:requirements :strips)") != std::string::npos);
  CHECK(plain.find(" - ") == std::string::npos);
  check_domain_round_trip(untyped);
}

TEST_CASE("ADL constructs round-trip and declare what they use") {
  const Domain d = read_domain(R"(
    (define (domain adl) (:requirements :adl)
      (:types a b) (:constants home - a)
      (:predicates (p ?x - (either a b)) (q ?x - a))
      (:functions (n ?x - a) (total-cost))
      (:action act :parameters (?x - (either a b) ?y - a)
        :precondition (and (or (p ?x) (imply (q ?y) (exists (?z - a) (q ?z)))) (forall (?z - a) (>= (n ?z) -1.5)))
        :effect (and (forall (?z - a) (when (q ?z) (and (not (q ?z)) (scale-down (n ?z) 2))))
                     (increase (total-cost) (- (n ?y))) (assign (n home) (/ 1 3)))))
  )");
  CHECK(used_requirements(d) == std::vector<std::string>{":strips", ":typing", ":disjunctive-preconditions",
                                                         ":existential-preconditions", ":universal-preconditions",
                                                         ":conditional-effects", ":fluents"});
  const std::string text = write_domain(d);
  CHECK(text.find("(p ?x - (either a b))") != std::string::npos);
  CHECK(text.find("(forall (?z - a) (when (q ?z) (and (not (q ?z)) (scale-down (n ?z) 2))))") != std::string::npos);
  CHECK(text.find("(:constants home - a)") != std::string::npos);
  check_domain_round_trip(d);
}

TEST_CASE("numbers are written in canonical decimal form, never with an exponent") {
  const Domain d = read_domain(
      "(define (domain n) (:functions (f)) (:action a :effect (and"
      " (increase (f) 1.5E-3) (decrease (f) 2e4) (assign (f) -000.0100))))");
  const std::string text = write_domain(d);
  CHECK(text.find("(increase (f) 0.0015)") != std::string::npos);
  CHECK(text.find("(decrease (f) 20000)") != std::string::npos);
  CHECK(text.find("(assign (f) -0.01)") != std::string::npos);
  for (std::size_t i = 1; i < text.size(); ++i) {  // no digit is followed by an exponent
    CHECK_FALSE((std::isdigit(static_cast<unsigned char>(text[i - 1])) && (text[i] == 'e' || text[i] == 'E')));
  }
  check_domain_round_trip(d);
}

TEST_CASE("deeply nested formulas are written and read back") {
  std::string expression = "1";
  for (int i = 0; i < 400; ++i) expression = "(* " + expression + " (f))";
  const Domain d =
      read_domain("(define (domain deep) (:functions (f)) (:action a :effect (increase (f) " + expression + ")))");
  check_domain_round_trip(d);
}

TEST_CASE("formulas nested up to the reader's limit are read, checked, written and compared") {
  // define, action, 497 nested (not ...), the atom: 500 levels, the most the reader accepts.
  std::string condition = "(p)";
  for (int i = 0; i < 497; ++i) condition = "(not " + condition + ")";
  const Domain d =
      read_domain("(define (domain deep) (:predicates (p))\n (:action a :precondition " + condition + " :effect (p)))");
  check_domain_round_trip(d);
  CHECK_THROWS_WITH_AS(read_domain("(define (domain deep) (:predicates (p))\n (:action a :precondition (not " +
                                   condition + ") :effect (p)))"),
                       "<domain>:2:2517: nesting deeper than 500 levels", ParseError);
}

TEST_CASE("the writer refuses an invalid model") {
  Domain d;
  d.name = "bad";
  d.actions.push_back(Action{"go", {}, Condition::of(Atom{"undeclared", {}}), {}});
  CHECK_THROWS_AS(write_domain(d), ModelError);
  d.actions.clear();
  d.predicates.push_back(PredicateDecl{"and", {}});
  CHECK_THROWS_WITH_AS(write_domain(d), "predicate 'and': reserved name 'and' used as a predicate name", ModelError);
}

TEST_CASE("a total-time metric is written back as (total-time)") {
  const Domain d = read_domain(
      "(define (domain d) (:requirements :strips :fluents) (:functions (fuel))\n"
      "  (:action burn :effect (increase (fuel) 2)))",
      "d.pddl");
  const Problem p = read_problem(
      "(define (problem p) (:domain d) (:init (= (fuel) 0)) (:goal (>= (fuel) 4))\n"
      "  (:metric minimize (+ (* 4 (total-time)) (fuel))))",
      d, "p.pddl");
  const std::string text = write_problem(p, d);
  CHECK(text.find("(:metric minimize (+ (* 4 (total-time)) (fuel)))") != std::string::npos);
  check_problem_round_trip(p, d);
  // The DSL's model, too: a fluent term "total-time" without arguments is accepted only in the metric.
  Problem in_goal = p;
  in_goal.goal = Condition::compare(Comparison::Less, Expression::of(FluentTerm{"total-time", {}}),
                                    Expression::number("5"));
  CHECK_THROWS_WITH_AS(write_problem(in_goal, d),
                       "problem 'p': goal: unsupported feature total-time (it needs durative actions)", ModelError);
}

TEST_CASE("every parseable IPC 2023 domain and instance round-trips") {
  const std::filesystem::path root = std::filesystem::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";
  int domains = 0, problems = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    CAPTURE(dir.path().string());
    const Domain d = read_domain_file((dir.path() / "domain.pddl").string());
    check_domain_round_trip(d);
    ++domains;
    for (const auto& f : std::filesystem::directory_iterator(dir.path() / "instances")) {
      const Problem p = read_problem_file(f.path().string(), d);  // zenotravel's total-time metrics included
      check_problem_round_trip(p, d);
      ++problems;
    }
  }
  CHECK(domains == 10);
  CHECK(problems == 200);
}
