// The validator on PDDL text: the thesis's survey domain (appendix B) with a hand-written two-leg problem whose
// total_time is computed by hand, the thesis's own (partial) appendix B problem, and failures reported in the
// thesis's terms.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "model/pddl_reader.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using auvplan::model::Domain;
using auvplan::model::Problem;
using auvplan::model::read_domain_file;
using auvplan::model::read_problem;
using auvplan::model::read_problem_file;
using auvplan::verify::GroundName;
using auvplan::verify::parse_plan;
using auvplan::verify::plan_from_action_strings;
using auvplan::verify::Rational;
using auvplan::verify::validate;
using auvplan::verify::ValidationFailure;

namespace {

const std::string kData = std::string(AUVPLAN_SOURCE_DIR) + "/tests/model/data/";

Domain appendix_b_domain() {
  return read_domain_file(kData + "appendix_b_domain.pddl");
}

// Two legs (wp0-wp1, wp2-wp3), a start, a revisit area r0 and a communication area c0. `initial_uncertainty` and
// `transit_growth` (uncertainty_transit start wp0) let a test push the uncertainty past the sonar range.
std::string two_leg_problem(const std::string& initial_uncertainty = "0", const std::string& transit_growth = "1.2") {
  return R"((define (problem two_legs) (:domain auv_survey)
  (:objects start wp0 wp1 wp2 wp3 - waypoint r0 c0 - area)
  (:init (auv_at start) (can_transit)
    (is_survey wp0 wp1) (is_survey wp1 wp0) (is_survey wp2 wp3) (is_survey wp3 wp2)
    (is_transit start wp0) (is_transit wp1 wp2) (is_gps wp1 wp2)
    (is_revisit wp1 wp2 r0) (is_comm wp3 start c0)
    (= (total_time) 0) (= (total_uncertainty) )" +
         initial_uncertainty + R"() (= (total_data) 0) (= (total_width) 0)
    (= (sonar_range) 100) (= (survey_speed) 1.2) (= (area_width) 180) (= (leg_length) 356.27)
    (= (bit_rate c0) 10) (= (survey_data) 31.08) (= (data_threshold) 100)
    (= (time_transit start wp0) 47.22) (= (uncertainty_transit start wp0) )" +
         transit_growth + R"()
    (= (time_transit wp1 wp2) 60) (= (uncertainty_transit wp1 wp2) 1.5)
    (= (time_gps wp1 wp2) 150.25) (= (uncertainty_gps wp1 wp2) 0.34)
    (= (time_revisit wp1 wp2 r0) 120.5) (= (uncertainty_revisit wp1 wp2 r0) 3.68)
    (= (time_comm wp3 start c0) 200) (= (uncertainty_comm wp3 start c0) 5.54)
    (= (uncertainty_survey) 6.31))
  (:goal (and (>= (total_width) (area_width)) (<= (total_data) 0)))
  (:metric minimize (total_time))))";
}

const char* kTwoLegPlan =
    "; all five action types but the GPS fix\r\n"
    "0.000: (transit start wp0) [47.22]\r\n"
    "47.221: (survey wp0 wp1) [298.891]\r\n"
    "346.113: (TRANSIT_REVISIT wp1 wp2 r0) [120.5]\r\n"
    "466.614: (survey wp2 wp3) [303.025]\r\n"
    "769.640: (transit_comm wp3 start c0) [206.216]\r\n";

}  // namespace

TEST_CASE("appendix B domain, two legs: valid, with total_time computed by hand") {
  const Domain domain = appendix_b_domain();
  const Problem problem = read_problem(two_leg_problem(), domain, "two_legs.pddl");
  const auto r = validate(domain, problem, parse_plan(kTwoLegPlan, "two_legs.plan"));
  REQUIRE(r.summary() == "valid, metric = 1463779/1500 (~975.852667)");
  // By hand: transit 47.22 (u = 1.2); survey (356.27 + 2 * 1.2) / 1.2 = 298.891666...; revisit 120.5 (u := 3.68);
  // survey (356.27 + 2 * 3.68) / 1.2 = 303.025; comm 200 + 62.16 / 10 = 206.216. Sum: 975.852666... = 1463779/1500.
  CHECK(*r.metric == Rational::fraction("1463779", "1500"));
  CHECK(*r.metric_value() == doctest::Approx(975.8526666666667).epsilon(1e-15));
  REQUIRE(r.trace.size() == 6);
  const auto value = [&](std::size_t i, const char* fluent) {
    return r.trace[i].value(GroundName{fluent, {}})->to_string();
  };
  CHECK(value(2, "total_uncertainty") == "7.51");
  CHECK(value(2, "total_width") == "98.8");
  CHECK(value(3, "total_uncertainty") == "3.68");
  CHECK(value(4, "total_data") == "62.16");
  CHECK(value(4, "total_width") == "195.12");
  CHECK(value(5, "total_data") == "0");
  CHECK(value(5, "total_uncertainty") == "15.53");
  CHECK(r.trace[5].holds(GroundName{"auv_at", {"start"}}));
  CHECK_FALSE(r.trace[5].holds(GroundName{"is_survey", {"wp3", "wp2"}}));
}

TEST_CASE("appendix B domain: the survey guard fails with the thesis's numbers") {
  const Domain domain = appendix_b_domain();
  const Problem problem = read_problem(two_leg_problem("98", "6.2"), domain);
  const auto r = validate(domain, problem, parse_plan(kTwoLegPlan));
  REQUIRE(r.failure);
  CHECK(r.failure->step == 2);
  CHECK(r.failure->line == 3);
  CHECK(r.failure->message() == "step 2 (survey wp0 wp1): (> (sonar_range) (total_uncertainty)) is false: 100 > 104.2");
}

TEST_CASE("appendix B domain: the data threshold, the alternation of transits and surveys, and the goal") {
  const Domain domain = appendix_b_domain();
  const Problem problem = read_problem(two_leg_problem(), domain);
  // Two transits in a row: (can_transit) was deleted by the first.
  const auto r = validate(domain, problem, plan_from_action_strings({"(transit start wp0)", "(transit wp1 wp2)"}));
  CHECK(r.failure->message() == "step 2 (transit wp1 wp2): (auv_at wp1) is false");
  const auto s = validate(domain, problem,
                          plan_from_action_strings({"(transit start wp0)", "(survey wp0 wp1)", "(transit wp1 wp2)"}));
  CHECK(s.failure->message() == "goal not satisfied: (>= (total_width) (area_width)) is false: 98.8 >= 180");
  const auto u = validate(domain, problem,
                          plan_from_action_strings({"(transit start wp0)", "(survey wp0 wp1)", "(survey wp1 wp0)"}));
  CHECK(u.failure->message() == "step 3 (survey wp1 wp0): (can_survey) is false");
  // Without the hand-over, the data goal fails.
  const auto v = validate(domain, problem,
                          plan_from_action_strings({"(transit start wp0)", "(survey wp0 wp1)", "(transit_gps wp1 wp2)",
                                                    "(survey wp2 wp3)"}));
  CHECK(v.failure->message() == "goal not satisfied: (<= (total_data) 0) is false: 31.08 <= 0");
  const auto w = validate(domain, problem,
                          plan_from_action_strings({"(transit start wp0)", "(survey wp0 wp1)", "(transit_gps wp1 wp2)",
                                                    "(survey wp2 wp3)", "(transit_comm wp3 start wp0)"}));
  CHECK(w.failure->message() ==
        "step 5 (transit_comm wp3 start wp0): argument 3 'wp0' has type waypoint, but ?via of transit_comm needs area");
}

TEST_CASE("appendix B domain: a data threshold that a second leg would exceed") {
  const Domain domain = appendix_b_domain();
  std::string text = two_leg_problem();
  text.replace(text.find("(= (data_threshold) 100)"), 24, "(= (data_threshold) 62.16)");
  const Problem problem = read_problem(text, domain);
  const auto r = validate(domain, problem, parse_plan(kTwoLegPlan));
  CHECK(r.failure->message() ==
        "step 4 (survey wp2 wp3): (< (+ (total_data) (survey_data)) (data_threshold)) is false: 62.16 < 62.16 where "
        "(total_data) = 31.08, (survey_data) = 31.08, (data_threshold) = 62.16");
}

TEST_CASE("the thesis's partial appendix B problem: a missing value is an undefined fluent") {
  const Domain domain = appendix_b_domain();
  const Problem problem = read_problem_file(kData + "appendix_b_problem.pddl", domain);
  // The listing gives (is_comm start wp0 c0) but no (time_comm start wp0 c0): it is one of its "et cetera".
  const auto r = validate(domain, problem, plan_from_action_strings({"(transit_comm start wp0 c0)"}));
  REQUIRE(r.failure);
  CHECK(r.failure->kind == ValidationFailure::Kind::UndefinedFluent);
  CHECK(r.failure->message() ==
        "step 1 (transit_comm start wp0 c0): undefined fluent (time_comm start wp0 c0) in the effect (increase "
        "(total_time) (+ (time_comm start wp0 c0) (/ (total_data) (bit_rate c0))))");
  CHECK(r.trace.size() == 1);
  // (is_transit start wp0) is not in the listing either.
  const auto s = validate(domain, problem, plan_from_action_strings({"(transit start wp0)"}));
  CHECK(s.failure->message() == "step 1 (transit start wp0): (is_transit start wp0) is false");
}

TEST_CASE("IPC 2023 counters, pfile1: a hand-written plan without a metric, and one step short of the goal") {
  const std::string folder = std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/counters/";
  const Domain domain = read_domain_file(folder + "domain.pddl");
  const Problem problem = read_problem_file(folder + "instances/pfile1.pddl", domain);
  // c0: 6 -> 0, c1: 4 -> 1, c2 stays 2, c3: 0 -> 3.
  std::vector<std::string> plan(6, "(decrement c0)");
  plan.insert(plan.end(), 3, "(decrement c1)");
  plan.insert(plan.end(), 3, "(increment c3)");
  const auto r = validate(domain, problem, plan_from_action_strings(plan));
  CHECK(r.summary() == "valid");
  CHECK_FALSE(r.metric);
  CHECK(r.trace.size() == 13);
  CHECK(r.trace.back().value(GroundName{"value", {"c3"}})->to_string() == "3");
  plan.pop_back();
  const auto s = validate(domain, problem, plan_from_action_strings(plan));
  CHECK(s.failure->message() ==
        "goal not satisfied: (<= (+ (value c2) 1) (value c3)) is false: 3 <= 2 where (value c2) = 2, (value c3) = 2");
  const auto u = validate(domain, problem, plan_from_action_strings({"(decrement c3)"}));
  CHECK(u.failure->message() == "step 1 (decrement c3): (>= (value c3) 1) is false: 0 >= 1");
}
