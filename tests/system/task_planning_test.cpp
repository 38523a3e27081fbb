// The Task Planner call: plan, optimality flag and the h-max lower bound at the initial state.
#include "planner/system/task_planning.hpp"

#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "planner/system/mission_plan.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using namespace auvplan::system;

TEST_CASE("plan_task: an optimal plan's lower bound is its cost; h-max alone bounds it from below") {
  const auto m = generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/thesis_nofix.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  const model::Domain domain = model::survey_domain(g.options);
  const TaskPlanResult r = plan_task(domain, g.problem, 2.0);
  REQUIRE(r.status == TaskPlanResult::Status::Solved);
  REQUIRE(r.optimal);
  REQUIRE(r.lower_bound.has_value());
  CHECK(*r.lower_bound == r.cost);
  CHECK(r.steps.size() == 10);  // five legs, each a move and a survey
  // h-max at the initial state: a positive bound below the optimum (it ignores all but the costliest subgoal chain).
  REQUIRE(r.hmax_bound.has_value());
  CHECK(*r.hmax_bound > 0.0);
  CHECK(*r.hmax_bound < r.cost);
}

TEST_CASE("plan_task with check_certificate: the optimal claim's certificate is checked by the independent checker") {
  const auto m = generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/thesis_nofix.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  const model::Domain domain = model::survey_domain(g.options);
  const TaskPlanResult plain = plan_task(domain, g.problem, 2.0);
  CHECK_FALSE(plain.certificate.has_value());  // off by default
  const TaskPlanResult r = plan_task(domain, g.problem, 2.0, {}, true);
  REQUIRE(r.status == TaskPlanResult::Status::Solved);
  REQUIRE(r.optimal);
  CHECK(r.cost == doctest::Approx(plain.cost));
  REQUIRE(r.certificate.has_value());
  INFO(r.certificate->detail);
  CHECK(r.certificate->result == "certified");
  CHECK(r.certificate->states > 0);
}

TEST_CASE("plan_task: a disjunctive goal's auxiliary goal actions are no plan steps; the steps validate") {
  const model::Domain domain = model::read_domain(R"((define (domain roads)
  (:requirements :strips :typing :fluents :disjunctive-preconditions)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:functions (length ?a ?b - place) (total-cost))
  (:action drive
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (length ?a ?b))))))");
  const model::Problem problem = model::read_problem(R"((define (problem to-d-or-e)
  (:domain roads)
  (:objects a c d e - place)
  (:init (at a) (road a c) (road c d) (road a d) (road a e)
         (= (length a c) 2) (= (length c d) 2) (= (length a d) 10) (= (length a e) 7) (= (total-cost) 0))
  (:goal (or (at d) (at e)))
  (:metric minimize (total-cost))))",
                                                     domain);
  const TaskPlanResult r = plan_task(domain, problem, 5.0);
  REQUIRE(r.status == TaskPlanResult::Status::Solved);
  CHECK(r.optimal);
  CHECK(r.cost == 4.0);
  REQUIRE(r.steps.size() == 2);  // (drive a c) (drive c d), without the goal action that closes the search's plan
  CHECK(r.steps[0].to_string() == "(drive a c)");
  CHECK(r.steps[1].to_string() == "(drive c d)");
  const verify::ValidationResult v = verify::validate(domain, problem, r.steps);
  CHECK(v.summary() == "valid, metric = 4");
}

TEST_CASE(
    "plan_task: sums of decimals decide as exactly; a plan the exact validator rejects is Invalid (random missions)") {
  // Found by tests/bench/random_missions.py: ten legs of 31.08 bytes against a threshold of 310.8. Summed in doubles,
  // nine legs are 279.7199999999999 and 279.7199999999999 + 31.08 < 310.8 holds; exactly, 310.8 < 310.8 does not.
  const auto data_domain = [](const char* comparison) {
    return model::read_domain(std::string(R"((define (domain data)
  (:requirements :strips :fluents)
  (:predicates (done))
  (:functions (data) (per_leg) (threshold) (legs))
  (:action leg
    :parameters ()
    :precondition ()") + comparison +
                              R"( (+ (data) (per_leg)) (threshold))
    :effect (and (increase (data) (per_leg)) (increase (legs) 1)))
  (:action finish
    :parameters ()
    :precondition (>= (legs) 10)
    :effect (done))))");
  };
  const auto problem_with = [](const model::Domain& domain, const char* threshold) {
    return model::read_problem(std::string(R"((define (problem ten) (:domain data)
  (:init (= (data) 0) (= (per_leg) 31.08) (= (threshold) )") +
                                   threshold + R"() (= (legs) 0))
  (:goal (done))))",
                               domain);
  };
  const model::Domain strict = data_domain("<");
  // 310.9: ten legs fit exactly (310.8 < 310.9), the plan is valid.
  const TaskPlanResult ok = plan_task(strict, problem_with(strict, "310.9"), 2.0);
  REQUIRE(ok.status == TaskPlanResult::Status::Solved);
  CHECK(ok.steps.size() == 11);
  // 310.8: the tenth leg does not fit exactly, and the search (sides within 1e-9 equal) agrees: no plan.
  const TaskPlanResult tight = plan_task(strict, problem_with(strict, "310.8"), 2.0);
  CHECK(tight.status == TaskPlanResult::Status::Unsolvable);
  CHECK(tight.steps.empty());
  // 310.7999999999 with <=: 1e-10 below the sum, inside the search's tolerance, so the search takes the tenth leg;
  // the exact validator does not, and the result says so instead of a plan.
  const model::Domain loose = data_domain("<=");
  const TaskPlanResult r = plan_task(loose, problem_with(loose, "310.7999999999"), 2.0);
  CHECK(r.status == TaskPlanResult::Status::Invalid);
  CHECK(r.steps.empty());
  CHECK(to_string(r.status) == "invalid");
  CHECK(r.reason.find("fails the exact validator: step 10 (leg): (<= (+ (data) (per_leg)) (threshold)) is false: "
                      "310.8 <= 310.7999999999") != std::string::npos);
}

TEST_CASE("plan_task with check_certificate, cut off unproven: the bounding search's lower bound checked") {
  // The 2000 x 1200 m area with GPS (13 legs, 1004 ground actions): no proof within 3 s (the bounding search, 0.9 s
  // of them, would prove it in about 3: then the same bound certificate reaches the cost).
  const auto m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/bench/data/issue19/wide-2000x1200-grc.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  const model::Domain domain = model::survey_domain(g.options);
  const TaskPlanResult r = plan_task(domain, g.problem, 3.0, {}, true);
  REQUIRE(r.certificate.has_value());
  INFO(r.certificate->detail);
  CHECK(r.certificate->claim == "bound");
  REQUIRE(r.certificate->result == "certified");
  CHECK(r.certificate->states > 1);
  REQUIRE(r.checked_bound.has_value());
  CHECK(*r.checked_bound > 0.0);
  // The claim is the least g the search left unexpanded; with its goal bound h (the width still to cover) the
  // checker derives a higher one.
  REQUIRE_FALSE(r.certificate->derived_bound.empty());
  CHECK(*r.checked_bound > std::stod(r.certificate->bound));
  CHECK(r.certificate->detail.find("(total_width)") != std::string::npos);
  if (r.status == TaskPlanResult::Status::Solved) {
    CHECK(*r.checked_bound <= r.cost * (1.0 + 1e-9));
    if (r.optimal) CHECK(*r.checked_bound >= r.cost * (1.0 - 1e-6));
    REQUIRE(r.lower_bound.has_value());
    CHECK(*r.lower_bound >= *r.checked_bound);  // the best bound, checked or not
  }
}

TEST_CASE("plan_task with a fallback plan: improved from it where the greedy search finds no first plan in time") {
  // Seed 16, mission 25 of tests/bench/random_areas.py (20 legs, a sweep split at two zones, headland passes): the
  // greedy search's first plan comes after 0.91 s and 100,000s of expansions (`auvplan solve` of the generated
  // problem), so within 0.1 s it has none. Mission 12 (30 legs in cells, its first plan after 44 s) was this test's
  // before it was swept.
  const auto m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/bench/data/random_areas/area-025.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  const model::Domain domain = model::survey_domain(g.options);
  const TaskPlanResult alone = plan_task(domain, g.problem, 0.1);
  CHECK(alone.status == TaskPlanResult::Status::Timeout);
  CHECK_FALSE(alone.fallback_valid);
  const std::vector<verify::PlanStep> fallback = every_leg_steps(g.layout);
  const verify::ValidationResult replay = verify::validate(domain, g.problem, fallback);
  REQUIRE(replay.valid);
  REQUIRE(replay.metric_value().has_value());
  const TaskPlanResult r = plan_task(domain, g.problem, 0.1, {}, false, fallback);
  REQUIRE(r.status == TaskPlanResult::Status::Solved);
  CHECK(r.fallback_valid);
  CHECK(r.fallback_used);
  CHECK(r.cost <= *replay.metric_value() + 1e-6);  // the fallback, or better
  CHECK(verify::validate(domain, g.problem, r.steps).valid);
  // A fallback that is no plan of the problem (a leg short) is dropped: the search alone, as without one.
  std::vector<verify::PlanStep> short_one(fallback.begin(), fallback.end() - 2);
  const TaskPlanResult dropped = plan_task(domain, g.problem, 0.1, {}, false, short_one);
  CHECK_FALSE(dropped.fallback_valid);
  CHECK_FALSE(dropped.fallback_used);
  CHECK(dropped.status == TaskPlanResult::Status::Timeout);
}
