// The optimality certificate checker (verify/optimality_certificate_check.hpp) on certificates the planner writes:
// accepted where the claim holds, and every kind of mutation rejected with the failing item named.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "tests/bench/survey_bench_problems.hpp"
#include "tests/cli/small_domains.hpp"
#include "tests/verify/certificate_helpers.hpp"

using namespace auvplan;
using verify::CertificateVerdict;
using verify_test::certificate_of;
using verify_test::check_text;
using verify_test::fields;
using verify_test::joined;
using verify_test::lines_of;
using verify_test::state_line;
using verify_test::text_of;

namespace {

// An n x n grid of places with roads right and up (lengths 1 + (i + 2j) mod 3), from the corner p0_0 to `goal`.
std::string grid_problem(int n, const std::string& goal) {
  std::string objects, init = "(at p0_0) (= (total-cost) 0)";
  auto name = [](int i, int j) { return "p" + std::to_string(i) + "_" + std::to_string(j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      objects += " " + name(i, j);
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (i + di >= n || j + dj >= n) continue;
        init += " (road " + name(i, j) + " " + name(i + di, j + dj) + ") (= (length " + name(i, j) + " " +
                name(i + di, j + dj) + ") " + std::to_string(1 + (i + 2 * j) % 3) + ")";
      }
    }
  }
  return "(define (problem grid) (:domain roads) (:objects" + objects + " - place extra - place) (:init " + init +
         ") (:goal (at " + goal + ")) (:metric minimize (total-cost)))";
}

struct Task {
  model::Domain domain;
  model::Problem problem;
};

Task roads(int n, const std::string& goal) {
  Task t{model::read_domain(cli_test::kRoadDomain), {}};
  t.problem = model::read_problem(grid_problem(n, goal), t.domain);
  return t;
}

Task gps40() {
  const std::string dir = std::string(AUVPLAN_SOURCE_DIR) + "/tests/planner/data/";
  Task t{model::read_domain_file(dir + "survey_gps40_domain.pddl"), {}};
  t.problem = model::read_problem_file(dir + "survey_gps40_problem.pddl", t.domain);
  return t;
}

}  // namespace

TEST_CASE("a grid route's certificate is certified, with the exact optimum as its bound") {
  const Task t = roads(5, "p4_4");
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.text.empty());
  CHECK(c.optimum == "12");  // 8 roads of lengths 1-3: Dijkstra by hand (a Python one-liner) gives 12
  const CertificateVerdict v = check_text(t.domain, t.problem, c.text);
  INFO(v.summary());
  CHECK(v.kind == CertificateVerdict::Kind::Certified);
  CHECK(v.claim == "optimal");
  CHECK(v.expanded > 10);
  CHECK(v.dominance == "none");  // no numeric state besides the cost
}

TEST_CASE("an unsolvable task is certified: every reachable state expanded, no goal among them") {
  // Three hops of 2 fuel each with 5 in the tank: the grounder's relaxation reaches q3, the search does not.
  const model::Domain domain = model::read_domain(cli_test::kHopDomain);
  const model::Problem problem = model::read_problem(
      "(define (problem line) (:domain hops) (:objects q0 q1 q2 q3 - place) (:init (at q0) (= (fuel) 5) "
      "(link q0 q1) (link q1 q2) (link q2 q3) (= (cost q0 q1) 2) (= (cost q1 q2) 2) (= (cost q2 q3) 2)) "
      "(:goal (at q3)))",
      domain);
  const auto c = certificate_of(domain, problem);
  REQUIRE_FALSE(c.text.empty());
  CHECK(c.text.find("claim unsolvable") != std::string::npos);
  const CertificateVerdict v = check_text(domain, problem, c.text);
  INFO(v.summary());
  CHECK(v.kind == CertificateVerdict::Kind::Certified);
  CHECK(v.states == 3);  // q0 with 5 fuel, q1 with 3, q2 with 1
  CHECK(v.dominance == "fuel more");
  SUBCASE("the last state dropped from C") {
    // q2 (1 fuel) has no applicable hop; dropping it from C leaves q1's hop to it unjustified.
    std::string text = c.text;
    const auto at = text.find(" e ", text.find("\n2 1"));
    REQUIRE(at != std::string::npos);
    text.replace(at, 3, " r ");
    const CertificateVerdict w = check_text(domain, problem, text);
    CHECK(w.kind == CertificateVerdict::Kind::Rejected);
    CHECK(w.state == 1);
  }
}

TEST_CASE("claiming the wrong bound or unsolvability is rejected") {
  const Task t = roads(5, "p4_4");
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.text.empty());
  SUBCASE("a bound above the optimum") {
    std::string text = c.text;
    text.replace(text.find("claim optimal 12"), 16, "claim optimal 13");
    const CertificateVerdict v = check_text(t.domain, t.problem, text);
    CHECK(v.kind == CertificateVerdict::Kind::Rejected);
    CHECK(v.condition.find("bound") != std::string::npos);
  }
  SUBCASE("a bound just above the optimum, as a fraction") {
    std::string text = c.text;
    text.replace(text.find("claim optimal 12"), 16, "claim optimal 1201/100");
    CHECK(check_text(t.domain, t.problem, text).kind == CertificateVerdict::Kind::Rejected);
  }
  SUBCASE("unsolvable") {
    std::string text = c.text;
    text.replace(text.find("claim optimal 12"), 16, "claim unsolvable");
    const CertificateVerdict v = check_text(t.domain, t.problem, text);
    CHECK(v.kind == CertificateVerdict::Kind::Rejected);
  }
  SUBCASE("a bound below the optimum is a weaker claim, and holds") {
    std::string text = c.text;
    text.replace(text.find("claim optimal 12"), 16, "claim optimal 11");
    CHECK(check_text(t.domain, t.problem, text).kind == CertificateVerdict::Kind::Certified);
  }
  SUBCASE("the certificate of another problem") {
    std::string text = c.text;
    text.replace(text.find("problem grid"), 12, "problem other");
    const CertificateVerdict v = check_text(t.domain, t.problem, text);
    CHECK(v.kind == CertificateVerdict::Kind::Rejected);
    CHECK(v.condition == "task");
  }
}

TEST_CASE("expanded states with g >= the bound: their successors are justified without being computed") {
  // g + cost >= g >= c for every successor (costs >= 0 by the sign analysis): condition 2 holds without them.
  const Task t = roads(5, "p4_4");
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.text.empty());
  const CertificateVerdict full = check_text(t.domain, t.problem, c.text);
  REQUIRE(full.kind == CertificateVerdict::Kind::Certified);
  std::string text = c.text;
  text.replace(text.find("claim optimal 12"), 16, "claim optimal 5");
  const CertificateVerdict five = check_text(t.domain, t.problem, text);
  INFO(five.summary());
  CHECK(five.kind == CertificateVerdict::Kind::Certified);
  CHECK(five.beyond_bound > 0);
  CHECK(five.beyond_bound < five.expanded);
  CHECK(five.successors < full.successors);
  text.replace(text.find("claim optimal 5"), 15, "claim optimal 0");
  const CertificateVerdict zero = check_text(t.domain, t.problem, text);
  CHECK(zero.kind == CertificateVerdict::Kind::Certified);
  CHECK(zero.beyond_bound == zero.expanded);  // every g >= 0
  CHECK(zero.successors == 0);
  SUBCASE("a listed g below the exact one is still rejected") {
    // The replay's cross-check comes before any successor: state 1's g lowered by 0.5.
    const auto line = text.find("\n1 0 e ");
    REQUIRE(line != std::string::npos);
    const auto g_at = line + 7;
    const auto g_end = text.find(' ', g_at);
    const double g = std::stod(text.substr(g_at, g_end - g_at));
    text.replace(g_at, g_end - g_at, std::to_string(g - 0.5));
    const CertificateVerdict lowered = check_text(t.domain, t.problem, text);
    CHECK(lowered.kind == CertificateVerdict::Kind::Rejected);
    CHECK(lowered.condition == "listed g");
  }
}

TEST_CASE("every state of a grid certificate with a lowered g or dropped from C is rejected (mutants)") {
  const Task t = roads(7, "p6_6");
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.text.empty());
  const auto lines = lines_of(c.text);
  int mutants = 0, rejected = 0;
  for (std::size_t id = 0; id < c.states; ++id) {
    auto f = fields(lines[state_line(lines, id)]);
    if (f[2] != "e") continue;
    {  // g lowered by 0.5: the exact path cost is above the listed one
      auto m = lines;
      auto g = f;
      g[3] = std::to_string(std::stod(g[3]) - 0.5);
      m[state_line(lines, id)] = joined(g);
      const CertificateVerdict v = check_text(t.domain, t.problem, text_of(m));
      ++mutants;
      if (v.kind == CertificateVerdict::Kind::Rejected && v.state == static_cast<long long>(id) &&
          v.condition == "listed g")
        ++rejected;
    }
    {  // dropped from C: its parent's step to it (g < the bound) is then unjustified
      auto m = lines;
      auto r = f;
      r[2] = "r";
      m[state_line(lines, id)] = joined(r);
      const CertificateVerdict v = check_text(t.domain, t.problem, text_of(m));
      ++mutants;
      if (v.kind == CertificateVerdict::Kind::Rejected) ++rejected;
    }
  }
  CHECK(mutants > 60);
  CHECK(rejected == mutants);
}

TEST_CASE("a search stopped by its node limit: its lower bound certified, just above it and every mutant rejected") {
  const Task t = roads(7, "p6_6");
  const auto full = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(full.text.empty());
  const double optimum = std::stod(full.optimum);
  for (const std::uint64_t cap : {1, 2, 5, 12, 20}) {
    CAPTURE(cap);
    double bound_g = 0.0;
    const auto c = verify_test::bound_certificate_of(t.domain, t.problem, cap, &bound_g);
    REQUIRE_FALSE(c.text.empty());
    CHECK(c.text.find("\nclaim bound " + c.optimum + "\n") != std::string::npos);
    // The least g of the open list, lowered by the relative 1e-8 (proof_log.hpp): integer road lengths, so the
    // frontier's least g is the next integer up.
    const double frontier = std::round(bound_g);
    CHECK(bound_g == frontier);
    CHECK(std::stod(c.optimum) < frontier);
    CHECK(std::stod(c.optimum) > frontier - 1e-6);
    CHECK(frontier < optimum);  // cut off before the proof
    for (const std::string& certificate : {c.text, c.binary}) {
      const CertificateVerdict v = check_text(t.domain, t.problem, certificate);
      INFO(v.summary());
      CHECK(v.kind == CertificateVerdict::Kind::Certified);
      CHECK(v.claim == "bound");
      CHECK(v.summary().find("(a lower bound; with h the frontier establishes") != std::string::npos);
      // No numeric goal: h = 0, and the frontier's least g is what the certificate establishes.
      CHECK(v.goal_bound == "none");
      CHECK(v.derived_bound_value == frontier);
    }
    // The frontier's least g itself is certified too; anything above it is not: the claim is tight for h = 0.
    auto claimed = [&](const std::string& bound) {
      std::string m = c.text;
      m.replace(m.find("\nclaim bound " + c.optimum), 13 + c.optimum.size(), "\nclaim bound " + bound);
      return check_text(t.domain, t.problem, m);
    };
    const std::string at = std::to_string(static_cast<int>(frontier));
    CHECK(claimed(at).kind == CertificateVerdict::Kind::Certified);
    const CertificateVerdict above = claimed(at + ".001");
    CHECK(above.kind == CertificateVerdict::Kind::Rejected);
    CHECK(above.detail.find("< bound") != std::string::npos);
    CHECK(claimed(full.optimum).kind == CertificateVerdict::Kind::Rejected);
    // Each expanded state with a lowered g, or dropped from C (below the bound: its parent's step to it is then a
    // frontier step below the bound), rejected.
    const auto lines = lines_of(c.text);
    int mutants = 0, rejected = 0;
    for (std::size_t id = 0; id < c.states; ++id) {
      const auto f = fields(lines[state_line(lines, id)]);
      if (f[2] != "e") continue;
      auto lowered = lines;
      auto g = f;
      g[3] = std::to_string(std::stod(g[3]) - 0.5);
      lowered[state_line(lines, id)] = joined(g);
      const CertificateVerdict vl = check_text(t.domain, t.problem, text_of(lowered));
      ++mutants;
      if (vl.kind == CertificateVerdict::Kind::Rejected && vl.condition == "listed g") ++rejected;
      if (std::stod(f[3]) >= frontier) continue;
      auto dropped = lines;
      auto r = f;
      r[2] = "r";
      dropped[state_line(lines, id)] = joined(r);
      ++mutants;
      if (check_text(t.domain, t.problem, text_of(dropped)).kind == CertificateVerdict::Kind::Rejected) ++rejected;
    }
    CHECK(mutants >= static_cast<int>(std::min<std::uint64_t>(cap, 12)));
    CHECK(rejected == mutants);
  }
}

TEST_CASE("a survey cut off: h (the width short of the goal) lifts the bound; a claim above it is rejected") {
  const Task t = gps40();
  const auto full = certificate_of(t.domain, t.problem, "blind");
  REQUIRE_FALSE(full.text.empty());
  const double optimum = verify::Rational::fraction("254299", "150").to_double();  // 1695.33
  const auto c = verify_test::bound_certificate_of(t.domain, t.problem, 40);
  REQUIRE_FALSE(c.text.empty());
  const CertificateVerdict v = check_text(t.domain, t.problem, c.binary);
  INFO(v.summary());
  REQUIRE(v.kind == CertificateVerdict::Kind::Certified);
  CHECK(v.goal_bound.find("per unit of 1 * (total_width)") != std::string::npos);
  CHECK(v.goal_bound.find("taking turns with (can_survey)") != std::string::npos);
  // The blind frontier's least g alone, and the bound with h: higher, and still below the optimum.
  CHECK(v.derived_bound_value > std::stod(c.optimum) + 100.0);
  CHECK(v.derived_bound_value <= optimum);
  auto claimed = [&](const std::string& bound) {
    std::string m = c.text;
    m.replace(m.find("\nclaim bound " + c.optimum), 13 + c.optimum.size(), "\nclaim bound " + bound);
    return check_text(t.domain, t.problem, m);
  };
  const CertificateVerdict at = claimed(v.derived_bound);
  CHECK(at.kind == CertificateVerdict::Kind::Certified);
  CHECK(at.derived_bound == v.derived_bound);
  const verify::Rational above = verify_test::parse_rational(v.derived_bound) + verify::Rational::fraction("1", "1000");
  const CertificateVerdict v_above = claimed(above.exact_string());
  CHECK(v_above.kind == CertificateVerdict::Kind::Rejected);
  CHECK(v_above.detail.find("< bound") != std::string::npos);
  CHECK(claimed(full.optimum).kind == CertificateVerdict::Kind::Rejected);
}

TEST_CASE("1000 random mutants of a grid certificate: every false claim and every lowered g is rejected") {
  const Task t = roads(7, "p6_6");  // optimum 18 (Dijkstra by hand)
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE(c.optimum == "18");
  const auto lines = lines_of(c.text);
  std::size_t claim = 0;
  while (!lines[claim].starts_with("claim ")) ++claim;
  std::mt19937 random(17);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(random() % n); };
  const std::vector<std::string> false_claims = {"claim optimal 1801/100", "claim optimal 19", "claim optimal 37/2",
                                                 "claim unsolvable"};
  int rejected = 0;
  for (int k = 0; k < 1000; ++k) {
    auto m = lines;
    const std::size_t id = pick(c.states);
    auto f = fields(m[state_line(lines, id)]);
    const int kind = k % 5;
    if (kind == 4) {
      f[3] = std::to_string(std::stod(f[3]) - 0.25 - static_cast<double>(pick(4)));  // the true claim, a g too low
    } else {
      m[claim] = false_claims[pick(false_claims.size())];
      if (kind == 1) f[3] = std::to_string(std::stod(f[3]) + 1.0 + static_cast<double>(pick(5)));  // g raised
      if (kind == 2) f[2] = f[2] == "e" ? "r" : "e";                                               // in or out of C
      if (kind == 3 && id > 0) f[1] = std::to_string(pick(id));  // another parent, if its action applies there
    }
    m[state_line(lines, id)] = joined(f);
    const CertificateVerdict v = check_text(t.domain, t.problem, text_of(m));
    if (v.kind == CertificateVerdict::Kind::Rejected) ++rejected;
  }
  CHECK(rejected == 1000);
}

TEST_CASE("a survey certificate: certified, and a changed value, a changed action or a dropped state rejected") {
  const Task t = gps40();
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.text.empty());
  CHECK(c.optimum == "254299/150");  // 1695.33 (the planner's optimum, validated)
  const CertificateVerdict v = check_text(t.domain, t.problem, c.text);
  INFO(v.summary());
  REQUIRE(v.kind == CertificateVerdict::Kind::Certified);
  CHECK(v.dominance == "total_data less, total_uncertainty less, total_width more");
  const auto lines = lines_of(c.text);
  const std::size_t s5 = state_line(lines, 5);
  SUBCASE("changed state value") {
    auto m = lines;
    auto f = fields(m[s5]);
    f[4] = std::to_string(std::stod(f[4]) + 1.0);  // (total_uncertainty)
    m[s5] = joined(f);
    const CertificateVerdict w = check_text(t.domain, t.problem, text_of(m));
    CHECK(w.kind == CertificateVerdict::Kind::Rejected);
    CHECK(w.state == 5);
    CHECK(w.condition == "listed values");
  }
  SUBCASE("an action not applicable in the parent") {
    auto m = lines;
    auto f = fields(m[s5]);
    f.resize(f.size() - 3);
    f.insert(f.end(), {"(survey", "wp8", "wp9)"});  // the vehicle is not at wp8 after one step
    m[s5] = joined(f);
    const CertificateVerdict w = check_text(t.domain, t.problem, text_of(m));
    CHECK(w.kind == CertificateVerdict::Kind::Rejected);
    CHECK(w.condition == "applicable in the parent");
  }
  SUBCASE("the initial state dropped from C") {
    auto m = lines;
    auto f = fields(m[state_line(lines, 0)]);
    f[2] = "r";
    m[state_line(lines, 0)] = joined(f);
    const CertificateVerdict w = check_text(t.domain, t.problem, text_of(m));
    CHECK(w.kind == CertificateVerdict::Kind::Rejected);
    CHECK(w.condition == "initial state in C");
  }
  SUBCASE("the last state removed") {
    auto m = lines;
    const std::size_t last = state_line(lines, c.states - 1);
    m.erase(m.begin() + static_cast<std::ptrdiff_t>(last));
    for (auto& l : m)
      if (l.starts_with("states ")) l = "states " + std::to_string(c.states - 1);
    const CertificateVerdict w = check_text(t.domain, t.problem, text_of(m));
    CHECK(w.kind == CertificateVerdict::Kind::Rejected);
  }
}

TEST_CASE("with the validator recomputing every listed state too, the same verdicts; no fallback on the survey") {
  const Task t = gps40();
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.text.empty());
  const CertificateVerdict compiled = check_text(t.domain, t.problem, c.text);
  const CertificateVerdict both = check_text(t.domain, t.problem, c.text, {.validator_replay = true});
  INFO(both.summary());
  CHECK(compiled.kind == CertificateVerdict::Kind::Certified);
  CHECK(both.kind == CertificateVerdict::Kind::Certified);
  CHECK(compiled.successors == both.successors);
  CHECK(compiled.successors > 1000);
  CHECK(compiled.fallbacks == 0);  // every step of the survey domain compiles and evaluates without error
  const auto lines = lines_of(c.text);
  for (const std::size_t id : {std::size_t{3}, std::size_t{40}, c.states - 1}) {
    auto m = lines;
    auto f = fields(m[state_line(lines, id)]);
    f[3] = std::to_string(std::stod(f[3]) - 0.5);  // g lowered
    m[state_line(lines, id)] = joined(f);
    const CertificateVerdict a = check_text(t.domain, t.problem, text_of(m));
    const CertificateVerdict b = check_text(t.domain, t.problem, text_of(m), {.validator_replay = true});
    CHECK(a.kind == CertificateVerdict::Kind::Rejected);
    CHECK(a.summary() == b.summary());
  }
}

TEST_CASE("version 2 holds the same states as version 1, in half the bytes, and is certified the same") {
  const Task t = gps40();
  const auto c = certificate_of(t.domain, t.problem);
  REQUIRE_FALSE(c.binary.empty());
  std::istringstream in1(c.text), in2(c.binary);
  const auto v1 = verify::read_optimality_certificate(in1, "v1");
  const auto v2 = verify::read_optimality_certificate(in2, "v2");
  CHECK(v1.version == 1);
  CHECK(v2.version == 2);
  REQUIRE(v1.states.size() == v2.states.size());
  CHECK(v1.states.size() == c.states);
  CHECK(v1.value_names == v2.value_names);
  std::size_t same = 0;
  for (std::size_t i = 0; i < v1.states.size(); ++i) {
    const auto &a = v1.states[i], &b = v2.states[i];
    const bool values_same = std::equal(v1.values_of(i).begin(), v1.values_of(i).end(), v2.values_of(i).begin(),
                                        [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); });
    const bool action_same =
        (a.action < 0 && b.action < 0) || (a.action >= 0 && b.action >= 0 &&
                                           v1.actions[static_cast<std::size_t>(a.action)].to_string() ==
                                               v2.actions[static_cast<std::size_t>(b.action)].to_string());
    // Shortest round-trip decimals read back as the same doubles.
    if (a.parent == b.parent && a.expanded == b.expanded && a.g == b.g && values_same && action_same) ++same;
  }
  CHECK(same == v1.states.size());
  CHECK(2 * c.binary.size() < c.text.size() + c.text.size() / 4);  // at most ~62 % of the text
  const CertificateVerdict a = check_text(t.domain, t.problem, c.text);
  const CertificateVerdict b = check_text(t.domain, t.problem, c.binary);
  CHECK(a.kind == CertificateVerdict::Kind::Certified);
  CHECK(b.summary() == a.summary());
}

TEST_CASE("the certifying search and a blind A* logging itself give certified certificates of one task") {
  const Task t = gps40();
  const auto blind = certificate_of(t.domain, t.problem, "blind");
  const auto without_dominance = certificate_of(t.domain, t.problem, "blind", false);
  REQUIRE_FALSE(blind.text.empty());
  REQUIRE_FALSE(without_dominance.text.empty());
  CHECK(blind.optimum == without_dominance.optimum);
  CHECK(without_dominance.states > 2 * blind.states);  // dominance prunes more than half of the states
  CHECK(check_text(t.domain, t.problem, blind.text).kind == CertificateVerdict::Kind::Certified);
  CHECK(check_text(t.domain, t.problem, without_dominance.text).kind == CertificateVerdict::Kind::Certified);
}

// In the release build only (the asan test preset leaves out names with "release build only"): about 3 s to solve
// and 5 s to check there, far more under the sanitizers.
TEST_CASE("the 12-leg survey without GPS is certified unsolvable (release build only)") {
  const auto data = bench::survey_bench_problem({.legs = 12, .gps = false, .revisit = false, .comm = false});
  const model::Domain domain = model::survey_domain();
  const model::Problem problem = model::survey_problem(data);
  const auto start = std::chrono::steady_clock::now();
  const auto c = certificate_of(domain, problem);
  const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE_FALSE(c.text.empty());
  CHECK(c.optimum.empty());
  CHECK(c.states > 10000);
  const CertificateVerdict v = check_text(domain, problem, c.text);
  INFO(v.summary());
  MESSAGE("12 legs: " << c.states << " states, " << c.text.size() << " bytes, solve " << solve_s << " s, check "
                      << v.time_s << " s");
  CHECK(v.kind == CertificateVerdict::Kind::Certified);
  CHECK(v.claim == "unsolvable");
}
