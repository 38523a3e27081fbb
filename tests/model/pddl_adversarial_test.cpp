// Inputs users really produce (issue 7): very deep nesting, very large files, names that look like keywords,
// Unicode and CRLF, duplicate declarations and odd numbers. Each must parse, or fail with a clean ParseError that
// says where and what; none may crash or exhaust the stack.
#include <doctest/doctest.h>

#include <chrono>
#include <string>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"

using namespace auvplan::model;

namespace {

const char* const kDomain =
    "(define (domain k) (:requirements :typing :fluents) (:types wp)\n"
    "  (:predicates (at ?w - wp) (link ?a ?b - wp)) (:functions (f ?w - wp) (total-cost))\n"
    "  (:action go :parameters (?a ?b - wp) :precondition (and (at ?a) (link ?a ?b))\n"
    "   :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (f ?b)))))\n";

std::string nested(const std::string& open, const std::string& leaf, const std::string& close, int levels) {
  std::string s;
  s.reserve((open.size() + close.size()) * levels + leaf.size());
  for (int i = 0; i < levels; ++i) s += open;
  s += leaf;
  for (int i = 0; i < levels; ++i) s += close;
  return s;
}

std::string problem_with(const std::string& objects, const std::string& init, const std::string& goal) {
  return "(define (problem p) (:domain k) (:objects " + objects + ") (:init " + init + ") (:goal " + goal + "))";
}

}  // namespace

TEST_CASE("100,000 levels of nested expressions are a clean error in every place they can occur") {
  const Domain domain = read_domain(kDomain);
  constexpr int kLevels = 100000;
  SUBCASE("arithmetic in an effect") {
    const std::string d = "(define (domain d) (:functions (f)) (:action a :effect (increase (f) " +
                          nested("(+ 1 ", "1", ")", kLevels) + ")))";
    CHECK_THROWS_WITH_AS(read_domain(d, "d.pddl"), doctest::Contains("nesting deeper than 500 levels"), ParseError);
  }
  SUBCASE("and / not in a precondition") {
    const std::string d = "(define (domain d) (:predicates (p)) (:action a :precondition " +
                          nested("(and (not ", "(p)", "))", kLevels / 2) + " :effect (p)))";
    CHECK_THROWS_WITH_AS(read_domain(d, "d.pddl"), doctest::Contains("nesting deeper than 500 levels"), ParseError);
  }
  SUBCASE("a problem's goal") {
    const std::string p = problem_with("a b - wp", "(at a)", nested("(and ", "(at b)", ")", kLevels));
    CHECK_THROWS_WITH_AS(read_problem(p, domain, "p.pddl"), doctest::Contains("nesting deeper than 500 levels"),
                         ParseError);
  }
  SUBCASE("a problem's metric") {
    const std::string p = "(define (problem p) (:domain k) (:objects a - wp) (:init (at a)) (:goal (at a)) "
                          "(:metric minimize " + nested("(* 2 ", "(total-cost)", ")", kLevels) + "))";
    CHECK_THROWS_WITH_AS(read_problem(p, domain, "p.pddl"), doctest::Contains("nesting deeper than 500 levels"),
                         ParseError);
  }
  SUBCASE("only closing parentheses") {
    CHECK_THROWS_WITH_AS(read_domain(std::string(kLevels, ')'), "d.pddl"),
                         "d.pddl:1:1: unbalanced parentheses: ')' without matching '('", ParseError);
  }
  SUBCASE("only opening parentheses") {
    CHECK_THROWS_WITH_AS(read_domain(std::string(kLevels, '('), "d.pddl"),
                         doctest::Contains("nesting deeper than 500 levels"), ParseError);
  }
}

TEST_CASE("nesting just under the limit is read") {
  // 490 levels of arithmetic inside the effect's own 9 levels: within the limit of 500.
  const std::string d = "(define (domain d) (:functions (f)) (:action a :effect (increase (f) " +
                        nested("(+ 1 ", "1", ")", 490) + ")))";
  const Domain domain = read_domain(d);
  const Expression* e = &domain.actions.at(0).effects.at(0).value;
  int depth = 0;
  while (e->kind == Expression::Kind::Arithmetic) {
    e = &e->operands[1];
    ++depth;
  }
  CHECK(depth == 490);
}

TEST_CASE("a 50 MB problem file parses within a bounded time") {
  // 2,000 waypoints and about a million (link a b) (= (f b) X) lines: the size of a very large generated survey.
  const Domain domain = read_domain(kDomain);
  std::string p = "(define (problem big) (:domain k)\n (:objects";
  constexpr int kWaypoints = 2000;
  for (int i = 0; i < kWaypoints; ++i) p += " wp" + std::to_string(i);
  p += " - wp)\n (:init (at wp0) (= (total-cost) 0)\n";
  constexpr std::size_t kSize = 50'000'000;
  std::size_t links = 0;
  for (int i = 0; i < kWaypoints && p.size() < kSize; ++i) {
    p += "  (= (f wp" + std::to_string(i) + ") 12.5)\n";
    for (int j = 0; j < kWaypoints && p.size() < kSize; ++j, ++links) {
      p += "  (link wp" + std::to_string(i) + " wp" + std::to_string(j) + ")\n";
    }
  }
  p += " )\n (:goal (at wp1999))\n (:metric minimize (total-cost)))\n";
  REQUIRE(p.size() >= kSize);
  const auto start = std::chrono::steady_clock::now();
  const Problem problem = read_problem(p, domain, "big.pddl");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MESSAGE("read a " << p.size() / 1000000 << " MB problem with " << problem.initial_atoms.size() << " atoms in "
                    << seconds << " s");
  CHECK(problem.objects.size() == kWaypoints);
  CHECK(problem.initial_atoms.size() == links + 1);
  // Measured 7 s of CPU in a release build (docs/reliability.md); the bound leaves room for ASan and a busy machine.
  CHECK(seconds < 240.0);
}

TEST_CASE("a 50 MB file that is one unterminated list fails cleanly at its end") {
  std::string p = "(define (problem big) (:domain k) (:objects";
  while (p.size() < 50'000'000) p += " wp";
  // The error is at the end of the file: one past its last byte.
  const std::string expected =
      "big.pddl:1:" + std::to_string(p.size() + 1) + ": unexpected end of file: missing ')' for the '(' at 1:35";
  CHECK_THROWS_WITH_AS(read_problem(p, read_domain(kDomain), "big.pddl"), expected.c_str(), ParseError);
}

TEST_CASE("objects may be named like keywords that are not reserved") {
  const Domain domain = read_domain(kDomain);
  for (const std::string name : {"start", "at", "go", "wp", "k", "total-cost", "over"}) {
    INFO(name);
    const Problem p =
        read_problem(problem_with(name + " b - wp", "(at " + name + ") (= (f " + name + ") 2)", "(at b)"), domain);
    REQUIRE(p.objects.size() == 2);
    CHECK(p.objects[0].name == name);
    CHECK(p.initial_atoms.at(0).arguments.at(0).name == name);
  }
}

TEST_CASE("reserved words as object names are a clean error at the name") {
  const Domain domain = read_domain(kDomain);
  for (const std::string name : {"and", "either", "object", "number", "not", "forall", "define", "problem", "minimize", "domain"}) {
    INFO(name);
    CHECK_THROWS_WITH_AS(read_problem(problem_with(name + " b - wp", "(at b)", "(at b)"), domain, "p.pddl"),
                         std::string("p.pddl:1:43: reserved name '" + name + "' used as a object name").c_str(),
                         ParseError);
  }
  CHECK_THROWS_WITH_AS(read_domain("(define (domain k) (:predicates (and)))", "d.pddl"),
                       "d.pddl:1:34: reserved name 'and' used as a predicate name", ParseError);
}

TEST_CASE("CRLF line ends: positions count lines, not carriage returns") {
  const Domain domain = read_domain(kDomain);
  const std::string ok = "(define (problem p)\r\n (:domain k)\r\n (:objects a b - wp)\r\n (:init (at a))\r\n"
                         " (:goal (at b)))\r\n";
  CHECK(read_problem(ok, domain).objects.size() == 2);
  const std::string bad = "(define (problem p)\r\n (:domain k)\r\n (:objects a b - wp)\r\n (:init (at c))\r\n"
                          " (:goal (at b)))\r\n";
  CHECK_THROWS_WITH_AS(read_problem(bad, domain, "p.pddl"), "p.pddl:4:13: unknown object or constant 'c'",
                       ParseError);
}

TEST_CASE("Unicode: fine in comments, a clean error in names") {
  const Domain domain = read_domain(kDomain);
  const std::string comment = "; h\xc3\xa9llo \xe2\x9c\x93 \xf0\x9f\x8c\x8a\n" + problem_with("a b - wp", "(at b)", "(at b)");
  CHECK(read_problem(comment, domain).objects.size() == 2);
  CHECK_THROWS_WITH_AS(read_problem(problem_with("w\xc3\xa4ypoint b - wp", "(at b)", "(at b)"), domain, "p.pddl"),
                       doctest::Contains("p.pddl:1:44: unexpected character byte 0xC3"), ParseError);
  CHECK_THROWS_WITH_AS(read_problem(problem_with("\xe2\x9c\x93 - wp", "(at b)", "(at b)"), domain, "p.pddl"),
                       doctest::Contains("p.pddl:1:43: unexpected character byte 0xE2"), ParseError);
  // Invalid UTF-8 and NUL bytes are just bytes: a clean error too.
  CHECK_THROWS_AS(read_problem(problem_with(std::string("a\0b", 3) + " - wp", "(at b)", "(at b)"), domain),
                  ParseError);
  CHECK_THROWS_AS(read_problem(problem_with("\xff\xfe - wp", "(at b)", "(at b)"), domain), ParseError);
}

TEST_CASE("duplicate declarations are errors naming both places") {
  const Domain domain = read_domain(kDomain);
  CHECK_THROWS_WITH_AS(read_domain("(define (domain k) (:types a a))", "d"), "d:1:30: duplicate type 'a'",
                       ParseError);
  CHECK_THROWS_WITH_AS(read_domain("(define (domain k) (:functions (f) (f)))", "d"), "d:1:37: duplicate function 'f'",
                       ParseError);
  CHECK_THROWS_WITH_AS(read_domain("(define (domain k) (:constants c c))", "d"), "d:1:34: duplicate constant 'c'",
                       ParseError);
  CHECK_THROWS_WITH_AS(read_domain("(define (domain k) (:predicates (p ?x ?x)))", "d"),
                       "d:1:39: duplicate parameter '?x'", ParseError);
  CHECK_THROWS_WITH_AS(
      read_domain("(define (domain k) (:predicates (p)) (:action a :precondition (p) :precondition (p) :effect (p)))",
                  "d"),
      "d:1:67: duplicate :precondition in action 'a'", ParseError);
  CHECK_THROWS_WITH_AS(read_problem(problem_with("a a - wp", "(at a)", "(at a)"), domain, "p"),
                       "p:1:45: duplicate object 'a'", ParseError);
  CHECK_THROWS_WITH_AS(
      read_problem("(define (problem p) (:domain k) (:objects a - wp) (:objects b - wp) (:init (at a)) (:goal (at a)))",
                   domain, "p"),
      "p:1:51: duplicate section :objects (first at 1:33)", ParseError);
  CHECK_THROWS_WITH_AS(read_problem(problem_with("a b - wp", "(at a) (= (f a) 1) (= (f a) 2)", "(at b)"), domain, "p"),
                       "p:1:79: fluent (f a) is given an initial value twice (first at 1:67)", ParseError);
  // A repeated atom is the same fact, as in every other planner: accepted.
  CHECK(read_problem(problem_with("a b - wp", "(at a) (at a)", "(at b)"), domain).initial_atoms.size() == 2);
}

TEST_CASE("numbers: 1e400, -0, .5, 5. are exact; malformed ones are errors at the number") {
  const Domain domain = read_domain(kDomain);
  auto value_of = [&](const std::string& text) {
    const Problem p = read_problem(problem_with("a b - wp", "(at a) (= (f a) " + text + ")", "(at b)"), domain);
    return p.initial_values.at(0).value;
  };
  const Number huge = value_of("1e400");
  CHECK(huge.digits() == "1");
  CHECK(huge.exponent() == 400);
  CHECK(huge.canonical() == "1" + std::string(400, '0'));
  CHECK(value_of("-0") == Number::parse("0"));
  CHECK(value_of("-0").is_zero());
  CHECK(value_of(".5").canonical() == "0.5");
  CHECK(value_of("5.").canonical() == "5");
  CHECK(value_of("1e-400").canonical() == "0." + std::string(399, '0') + "1");
  for (const std::string bad : {"1e4001", "0x10", "1/2", "1e", "1.5.2"}) {
    INFO(bad);
    CHECK_THROWS_WITH_AS(read_problem(problem_with("a b - wp", "(at a) (= (f a) " + bad + ")", "(at b)"), domain, "p"),
                         std::string("p:1:76: malformed number '" + bad + "'").c_str(), ParseError);
  }
  CHECK_THROWS_WITH_AS(read_problem(problem_with("a b - wp", "(at a) (= (f a) nan)", "(at b)"), domain, "p"),
                       "p:1:76: expected a number as the initial value of (f a), got 'nan'", ParseError);
}
