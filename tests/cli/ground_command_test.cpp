#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_program.hpp"
#include "tests/cli/small_domains.hpp"

using auvplan::cli_test::kHopDomain;
using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::temporary_file;

namespace {

const char* const kProblem = R"((define (problem three)
  (:domain hops)
  (:objects x y z - place)
  (:init (at x) (link x y) (link y z) (link z x) (= (fuel) 10) (= (cost x y) 3) (= (cost y z) 4) (= (cost z x) 5))
  (:goal (at z)))
)";

std::string shared(const std::string& relative) { return std::string(AUVPLAN_SHARED_DIR) + "/" + relative; }

struct Malformed {
  const char* kind;
  const char* domain;   // nullptr: the good domain
  const char* problem;  // nullptr: the good problem
  const char* position; // expected "file:line:col" suffix, e.g. ":3:5:"
  bool problem_at_fault = false;  // the error is in the problem file (default: in the file that was replaced)
};

}  // namespace

TEST_CASE("auvplan ground reports the task's size, as text and as JSON") {
  const std::string d = temporary_file("hops-domain.pddl", kHopDomain);
  const std::string p = temporary_file("hops-problem.pddl", kProblem);
  const auto text = run_auvplan({"ground", d, p});
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("actions: 3 (of 9 before pruning)") != std::string::npos);
  const auto r = run_auvplan({"ground", d, p, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["actions"] == 3);
  CHECK(j["actions_before_pruning"] == 9);
  CHECK(j["facts"] == 3);              // (at x) (at y) (at z); the links are static
  CHECK(j["numeric_variables"] == 1);  // fuel; the costs are static
  CHECK(j["time_s"].get<double>() >= 0.0);
}

TEST_CASE("auvplan ground on a shared IPC 2023 instance") {
  const auto r = run_auvplan({"ground", shared("benchmarks/ipc2023-numeric/counters/domain.pddl"),
                              shared("benchmarks/ipc2023-numeric/counters/instances/pfile1.pddl"), "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["numeric_variables"] == 4);  // four counters; max_int is static
  CHECK(j["actions"] == 8);
}

TEST_CASE("an initial value of an undeclared function is grounded without it, and said on stderr") {
  const std::string d = temporary_file("hops-domain.pddl", kHopDomain);
  std::string problem = kProblem;
  const std::string init = "(:init (at x)";
  problem.replace(problem.find(init), init.size(), "(:init (at x) (= (fuel-used) 2)");
  const std::string p = temporary_file("hops-fuel-used.pddl", problem);
  for (const char* command : {"ground", "solve"}) {
    CAPTURE(command);
    const auto r = run_auvplan({command, d, p, "--json"});
    CHECK(r.exit_code == 0);
    CHECK(r.err == "auvplan: note: " + p +
                       ":4:20: the initial value of (fuel-used) is ignored: the domain declares no function "
                       "'fuel-used' (no action, goal or metric can read it)\n");
    CHECK(nlohmann::json::parse(r.out).is_object());  // stdout stays the JSON
  }
}

TEST_CASE("malformed inputs exit 2 with file:line:col on stderr, never a crash") {
  const Malformed cases[] = {
      {"unbalanced parentheses", "(define (domain d) (:predicates (p)", nullptr, ":1:"},
      {"unknown type", "(define (domain d) (:types a) (:predicates (p ?x - b)))", nullptr, ":1:"},
      {"undeclared predicate", "(define (domain d) (:predicates (p))\n (:action a :parameters () :precondition (q) "
                               ":effect (p)))", nullptr, ":2:"},
      {"wrong arity", "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?y) :precondition (p) "
                      ":effect (p ?y)))", nullptr, ":2:"},
      {"number where a term is expected", "(define (domain d) (:predicates (p ?x))\n (:action a :parameters () "
                                          ":effect (p 3)))", nullptr, ":2:"},
      {"unsupported requirement", "(define (domain d)\n (:requirements :durative-actions))", nullptr, ":2:"},
      {"durative action", "(define (domain d)\n (:durative-action a :parameters () :duration (= ?duration 1) "
                          ":condition (and) :effect (and)))", nullptr, ":2:"},
      {"undeclared variable", "(define (domain d) (:predicates (p ?x))\n (:action a :parameters () :effect (p ?z)))",
       nullptr, ":2:"},
      {"undeclared function", "(define (domain d) (:predicates (p))\n (:action a :parameters () :effect "
                              "(increase (f) 1)))", nullptr, ":2:"},
      {"bad number", "(define (domain d) (:functions (f))\n (:action a :parameters () :effect (increase (f) 1.2.3)))",
       nullptr, ":2:"},
      {"duplicate object", nullptr, "(define (problem t) (:domain hops)\n (:objects x x - place) (:init) (:goal (at x)))",
       ":2:"},
      {"unknown object", nullptr, "(define (problem t) (:domain hops) (:objects x - place)\n (:init (at w)) "
                                  "(:goal (at x)))", ":2:"},
      {"section that belongs to the domain", nullptr, "(define (problem t) (:domain hops) (:types) (:objects x)\n "
                                                      "(:init (at x)) (:goal (at x)))", ":1:37:"},
      {"object of the wrong type", "(define (domain d) (:types a b) (:predicates (p ?x - a)))",
       "(define (problem t) (:domain d)\n (:objects x - a y - b) (:init (p y)) (:goal (p x)))", ":2:35:", true},
      {"wrong domain name", nullptr, "(define (problem t)\n (:domain other) (:objects x - place) (:init) "
                                     "(:goal (at x)))", ":2:"},
      {"empty file", "", nullptr, ":1:"},
      {"unexpected end of file", nullptr, "(define (problem t) (:domain hops) (:objects x - place)\n (:init (at x)",
       ":2:"},
      {"text after the definition", "(define (domain d) (:predicates (p)))\n junk", nullptr, ":2:"},
  };
  int index = 0;
  for (const Malformed& m : cases) {
    CAPTURE(std::string(m.kind));
    const std::string d = temporary_file("d" + std::to_string(index) + ".pddl", m.domain ? m.domain : kHopDomain);
    const std::string p = temporary_file("p" + std::to_string(index) + ".pddl", m.problem ? m.problem : kProblem);
    ++index;
    const auto r = run_auvplan({"ground", d, p});
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    const std::string& file = (m.domain && !m.problem_at_fault) ? d : p;
    CHECK(r.err.find(file + std::string(m.position)) != std::string::npos);
  }
}

TEST_CASE("a missing file is bad input naming the file") {
  const auto r = run_auvplan({"ground", "/nonexistent/domain.pddl", "/nonexistent/problem.pddl"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/nonexistent/domain.pddl") != std::string::npos);
}
