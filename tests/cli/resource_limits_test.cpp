// Resource bounds (issue 7): --time-limit and --memory-limit honoured within 5 % on problems that exceed them, with
// the best plan so far (validated) and status timeout / memory; and plans from the planner that is out of range
// (numbers beyond a double) rejected cleanly instead of a wrong "unsolvable".
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

#include "tests/cli/run_program.hpp"

using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::temporary_file;

namespace {

// A walk on the integer lattice [-1000, 1000]^3 with unit steps: 8e9 states, grounding is instant.
const char* const kWalkDomain = R"((define (domain walk) (:requirements :fluents)
  (:functions (x) (y) (z) (total-cost))
  (:action xp :precondition (< (x) 1000) :effect (and (increase (x) 1) (increase (total-cost) 1)))
  (:action xm :precondition (> (x) -1000) :effect (and (decrease (x) 1) (increase (total-cost) 1)))
  (:action yp :precondition (< (y) 1000) :effect (and (increase (y) 1) (increase (total-cost) 1)))
  (:action ym :precondition (> (y) -1000) :effect (and (decrease (y) 1) (increase (total-cost) 1)))
  (:action zp :precondition (< (z) 1000) :effect (and (increase (z) 1) (increase (total-cost) 1)))
  (:action zm :precondition (> (z) -1000) :effect (and (decrease (z) 1) (increase (total-cost) 1)))))";

// Greedy search finds a plan at once; proving it optimal means enumerating the 6.4e7 states of the box [0, 400]^3
// (an idle CI machine proved the goal (60, 60, 60) optimal in 1.3 s, so the box must be far larger than 2 s of search).
const char* const kFarProblem = R"((define (problem far) (:domain walk)
  (:init (= (x) 0) (= (y) 0) (= (z) 0) (= (total-cost) 0))
  (:goal (and (= (x) 400) (= (y) 400) (= (z) 400)))
  (:metric minimize (total-cost))))";

// x = y = 1 and x + y = 3 never hold together, but the relaxation cannot tell: the search runs until a limit.
const char* const kImpossibleProblem = R"((define (problem odd) (:domain walk)
  (:init (= (x) 0) (= (y) 0) (= (z) 0) (= (total-cost) 0))
  (:goal (and (= (x) 1) (= (y) 1) (= (z) 1) (= (+ (x) (y)) 3)))
  (:metric minimize (total-cost))))";

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

TEST_CASE("solve --time-limit: the best plan so far, validated, stopped within 5 % of the limit") {
  const std::string d = temporary_file("walk-domain.pddl", kWalkDomain);
  const std::string p = temporary_file("walk-far.pddl", kFarProblem);
  const std::string plan = temporary_file("walk-far.plan", "");
  constexpr double kLimit = 2.0;
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_auvplan({"solve", d, p, "--time-limit", "2", "--plan", plan, "--json"});
  const double wall = seconds_since(start);
  CAPTURE(r.out);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["stopped_by"] == "timeout");
  CHECK(j["optimal"] == false);
  CHECK(j["cost"] == 1200.0);  // 400 steps on each axis: greedy is optimal here, it just cannot prove it in time
  const double t = j["time_s"].get<double>();
  CHECK(t >= 0.95 * kLimit);
  CHECK(t <= 1.05 * kLimit);
  CHECK(wall < kLimit + 2.0);  // process start-up and exit on a busy machine
  const auto v = run_auvplan({"validate", d, p, plan, "--json"});
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["cost_exact"] == "1200");
}

TEST_CASE("solve --time-limit without any plan: status timeout, exit 1, within 5 %") {
  const std::string d = temporary_file("walk-domain.pddl", kWalkDomain);
  const std::string p = temporary_file("walk-odd.pddl", kImpossibleProblem);
  for (const char* limit : {"0.5", "2"}) {
    CAPTURE(std::string(limit));
    const auto r = run_auvplan({"solve", d, p, "--time-limit", limit, "--json"});
    REQUIRE(r.exit_code == 1);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "timeout");
    CHECK(j["plan"].is_null());
    const double t = j["time_s"].get<double>(), l = std::stod(limit);
    CHECK(t >= 0.95 * l);
    CHECK(t <= 1.05 * l);
  }
}

TEST_CASE("solve --memory-limit: status memory, search memory within 5 % of the limit") {
  const std::string d = temporary_file("walk-domain.pddl", kWalkDomain);
  const std::string p = temporary_file("walk-odd.pddl", kImpossibleProblem);
  for (const char* limit : {"8", "24"}) {
    CAPTURE(std::string(limit));
    const auto r = run_auvplan({"solve", d, p, "--memory-limit", limit, "--time-limit", "300", "--json"});
    CAPTURE(r.out);
    REQUIRE(r.exit_code == 1);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "memory");
    const double peak = j["peak_search_mib"].get<double>(), l = std::stod(limit);
    CHECK(peak <= 1.05 * l);
    CHECK(peak >= 0.5 * l);  // it did use the memory it was given (containers grow by doubling)
  }
}

TEST_CASE("solve: a number beyond a double's range is a clean error, not a wrong 'unsolvable'") {
  const std::string d = temporary_file("huge-domain.pddl", R"((define (domain huge) (:requirements :fluents)
  (:predicates (done)) (:functions (c) (total-cost))
  (:action finish :effect (and (done) (increase (total-cost) (c)))))
)");
  const std::string p = temporary_file("huge-problem.pddl", R"((define (problem h) (:domain huge)
  (:init (= (c) 1e400) (= (total-cost) 0)) (:goal (done)) (:metric minimize (total-cost))))");
  const auto r = run_auvplan({"solve", d, p});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("number 1e400 is beyond the planner's double range") != std::string::npos);
  // The validator computes exactly: the one-step plan is valid with metric 10^400.
  const std::string plan = temporary_file("huge.plan", "(finish)\n");
  const auto v = run_auvplan({"validate", d, p, plan, "--json"});
  CHECK(v.exit_code == 0);
  CHECK(nlohmann::json::parse(v.out)["cost_exact"] == "1" + std::string(400, '0'));
}
