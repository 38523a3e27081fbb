// Plans users really feed the validator (issue 7): division by zero in an effect, undefined fluents read by a
// precondition, unknown actions and objects, wrong arities, odd plan files (CRLF, Unicode, deep parentheses, huge
// plans). Each is a clean verdict naming the step, or a ParseError naming the line.
#include <doctest/doctest.h>

#include <chrono>
#include <string>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using verify::ValidationFailure;

namespace {

const char* const kDomain = R"((define (domain divz) (:requirements :typing :fluents)
  (:types place)
  (:predicates (done) (ready) (at ?p - place))
  (:functions (f) (g) (total-cost))
  (:action prep :precondition (and (not (ready)) (> (g) -1)) :effect (and (ready) (increase (total-cost) 1)))
  (:action divide :precondition (ready) :effect (and (done) (assign (f) (/ 1 (g))) (increase (total-cost) 1)))
  (:action go :parameters (?a ?b - place) :precondition (at ?a)
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 1))))
)";

model::Problem problem(const model::Domain& d, const std::string& init) {
  return model::read_problem("(define (problem p) (:domain divz) (:objects a b - place) (:init " + init +
                                 ") (:goal (done)) (:metric minimize (total-cost)))",
                             d);
}

verify::ValidationResult run(const model::Domain& d, const model::Problem& p, const std::string& plan) {
  return verify::validate(d, p, verify::parse_plan(plan, "p.plan"));
}

}  // namespace

TEST_CASE("division by zero in an effect at plan time: a clear failure naming the step") {
  const model::Domain d = model::read_domain(kDomain);
  const auto r = run(d, problem(d, "(= (g) 0) (= (f) 0) (= (total-cost) 0) (at a)"), "(go a b)\n(prep)\n(divide)\n");
  REQUIRE_FALSE(r.valid);
  CHECK(r.failure->kind == ValidationFailure::Kind::DivisionByZero);
  CHECK(r.failure->step == 3);
  CHECK(r.failure->line == 3);
  CHECK(r.failure->message() ==
        "step 3 (divide): division by zero in (/ 1 (g)): (g) = 0 in the effect (assign (f) (/ 1 (g)))");
  CHECK(r.trace.size() == 3);  // the initial state and the states after steps 1 and 2
  // With (g) = 4 the same plan is valid.
  CHECK(run(d, problem(d, "(= (g) 4) (= (f) 0) (= (total-cost) 0) (at a)"), "(go a b)\n(prep)\n(divide)\n").summary() ==
        "valid, metric = 3");
}

TEST_CASE("an undefined fluent read by a precondition is a failure naming the step and the fluent") {
  const model::Domain d = model::read_domain(kDomain);
  const auto r = run(d, problem(d, "(= (f) 0) (= (total-cost) 0)"), "(prep)\n(divide)\n");
  REQUIRE_FALSE(r.valid);
  CHECK(r.failure->kind == ValidationFailure::Kind::UndefinedFluent);
  CHECK(r.failure->step == 1);
  CHECK(r.failure->message() == "step 1 (prep): undefined fluent (g) in the precondition (> (g) -1)");
}

TEST_CASE("plans naming unknown actions or objects, or with a wrong arity, fail at that step") {
  const model::Domain d = model::read_domain(kDomain);
  const model::Problem p = problem(d, "(= (g) 1) (= (f) 0) (= (total-cost) 0) (at a)");
  struct Case {
    const char* plan;
    ValidationFailure::Kind kind;
    std::size_t step;
  };
  const Case cases[] = {
      {"(go a b)\n(fly b a)\n", ValidationFailure::Kind::UnknownAction, 2},
      {"(go a c)\n", ValidationFailure::Kind::UnknownObject, 1},
      {"(prep)\n(go a)\n", ValidationFailure::Kind::WrongArity, 2},
      {"(prep x)\n", ValidationFailure::Kind::WrongArity, 1},
      // Keyword-like names are just names: 'and' and 'at' are not objects of this problem.
      {"(go and at)\n", ValidationFailure::Kind::UnknownObject, 1},
      {"(go b a)\n", ValidationFailure::Kind::PreconditionFalse, 1},
      {"(prep)\n(prep)\n", ValidationFailure::Kind::PreconditionFalse, 2},
      {"(prep)\n", ValidationFailure::Kind::GoalFalse, 0},
      {"", ValidationFailure::Kind::GoalFalse, 0},
  };
  for (const Case& c : cases) {
    CAPTURE(std::string(c.plan));
    const auto r = run(d, p, c.plan);
    CAPTURE(r.summary());
    REQUIRE_FALSE(r.valid);
    CHECK(r.failure->kind == c.kind);
    CHECK(r.failure->step == c.step);
  }
}

TEST_CASE("plan files: CRLF, Unicode in comments, malformed lines and deep parentheses") {
  const model::Domain d = model::read_domain(kDomain);
  const model::Problem p = problem(d, "(= (g) 2) (= (f) 0) (= (total-cost) 0) (at a)");
  CHECK(run(d, p, "; pl\xc3\xa4n \xe2\x9c\x93\r\n(PREP)\r\n0.5: (divide) [1]\r\n").summary() == "valid, metric = 2");
  // Non-ASCII bytes in a name are read as a name, which no action has.
  const auto unicode = run(d, p, "(prep)\n(div\xc3\xa9)\n");
  REQUIRE_FALSE(unicode.valid);
  CHECK(unicode.failure->kind == ValidationFailure::Kind::UnknownAction);
  CHECK(unicode.failure->step == 2);
  CHECK_THROWS_AS(verify::parse_plan("(prep\n", "p.plan"), model::ParseError);
  CHECK_THROWS_AS(verify::parse_plan(std::string(100000, '(') + std::string(100000, ')'), "p.plan"),
                  model::ParseError);
  CHECK_THROWS_AS(verify::parse_plan("1e400: (prep) [1e9999999]\n", "p.plan"), model::ParseError);
}

TEST_CASE("a 200,000-step plan is validated in bounded time") {
  const model::Domain d = model::read_domain(kDomain);
  const model::Problem p = problem(d, "(= (g) 2) (= (f) 0) (= (total-cost) 0) (at a)");
  std::string plan;
  for (int i = 0; i < 100000; ++i) plan += "(go a b)\n(go b a)\n";
  plan += "(prep)\n(divide)\n";
  const auto start = std::chrono::steady_clock::now();
  const auto r = run(d, p, plan);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MESSAGE("validated 200,002 steps in " << seconds << " s");
  CHECK(r.summary() == "valid, metric = 200002");
  CHECK(seconds < 120.0);
}

TEST_CASE("exact numbers have a size bound: repeated squaring fails at the step that passes 10,000 digits") {
  const model::Domain d = model::read_domain(R"((define (domain sq) (:requirements :fluents)
  (:functions (f) (g))
  (:action square :effect (scale-up (f) (f)))
  (:action square-assign :effect (assign (g) (* (g) (g))))
  (:action halve :effect (scale-down (f) 2))))");
  const model::Problem p = model::read_problem(
      "(define (problem sq1) (:domain sq) (:init (= (f) 10) (= (g) 3)) (:goal (> (f) 0)))", d);
  std::string plan;
  for (int i = 0; i < 40; ++i) plan += "(square)\n";
  // 10^(2^13) has 8,193 digits: accepted; step 14 would give 10^16384.
  const auto r = verify::validate(d, p, verify::parse_plan(plan, "sq.plan"));
  REQUIRE_FALSE(r.valid);
  CHECK(r.failure->kind == ValidationFailure::Kind::NumberTooLarge);
  CHECK(r.failure->step == 14);
  CHECK(r.failure->line == 14);
  CHECK(r.failure->message() ==
        "step 14 (square): (f) would get a value of 54427 bits (about 16384 decimal digits), beyond the validator's "
        "limit of 10000 decimal digits, in the effect (scale-up (f) (f))");
  CHECK(r.trace.size() == 14);  // the initial state and the 13 accepted steps
  CHECK(r.trace.back().value(verify::GroundName{"f", {}})->bits() == 27214);  // 10^8192

  std::string thirteen;
  for (int i = 0; i < 13; ++i) thirteen += "(square)\n";
  CHECK(verify::validate(d, p, verify::parse_plan(thirteen, "sq13.plan")).valid);

  // The same through an assign, and a denominator that grows: 3^(2^14) has 7,818 digits, 3^(2^15) 15,635.
  std::string assigns;
  for (int i = 0; i < 16; ++i) assigns += "(square-assign)\n";
  const auto a = verify::validate(d, p, verify::parse_plan(assigns, "sqa.plan"));
  REQUIRE_FALSE(a.valid);
  CHECK(a.failure->kind == ValidationFailure::Kind::NumberTooLarge);
  CHECK(a.failure->step == 15);
  std::string halves;
  for (int i = 0; i < 33300; ++i) halves += "(halve)\n";
  const auto h = verify::validate(d, p, verify::parse_plan(halves, "half.plan"));
  REQUIRE_FALSE(h.valid);
  CHECK(h.failure->kind == ValidationFailure::Kind::NumberTooLarge);
  CHECK(h.failure->step == 33221);  // 10 / 2^k = 5 / 2^(k-1): a denominator of k bits, over 33,220 at k = 33,221
}
