// Proof logging of the optimal search (planner/proof_log.hpp, best_first_search.hpp, planner.hpp): which searches
// log, what the log holds, and the certificate text it writes.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "planner/best_first_search.hpp"
#include "planner/compiled_task.hpp"
#include "planner/planner.hpp"
#include "planner/proof_log.hpp"
#include "tests/planner/test_tasks.hpp"

using namespace auvplan::planner;

namespace {

ProofLog blind_log(const CompiledTask& task, std::uint64_t max_expansions = ~std::uint64_t{0}) {
  BlindHeuristic h;
  BestFirstOptions o;
  o.prune_with_h = true;
  o.max_expansions = max_expansions;
  ProofLog log;
  o.proof_log = &log;
  Budget budget({});
  best_first_search(task, h, o, budget, {});
  return log;
}

}  // namespace

TEST_CASE("an exhausted blind A* logs its expanded states, parents first, with their g") {
  const auto ground = test::road_task();
  const CompiledTask task(ground);
  const ProofLog log = blind_log(task);
  REQUIRE(log.complete);
  REQUIRE_FALSE(log.entries.empty());
  CHECK(log.entries[0].parent == -1);
  CHECK(log.entries[0].action == -1);
  CHECK(log.entries[0].expanded);
  for (std::size_t i = 1; i < log.entries.size(); ++i) {
    CHECK(log.entries[i].parent >= 0);
    CHECK(static_cast<std::size_t>(log.entries[i].parent) < i);
    // g = the parent's g + the road's length (roads of 1, 2, 5 and 10)
    const double step = log.entries[i].g - log.entries[static_cast<std::size_t>(log.entries[i].parent)].g;
    CHECK(std::set<double>{1.0, 2.0, 5.0, 10.0}.contains(step));
  }
  // Without a plan to prune by at the start, every state with g < 4 (the optimum a-c-d) is expanded: a (0), b (1)
  // and c (2); d is a goal and never expanded.
  std::size_t expanded = 0;
  for (const auto& e : log.entries) expanded += e.expanded ? 1 : 0;
  CHECK(expanded == 3);
}

TEST_CASE("a search stopped by a limit, or exhausted under another heuristic's pruning, logs a lower bound only") {
  const auto ground = test::road_task();
  const CompiledTask task(ground);
  const ProofLog cut = blind_log(task, 1);
  CHECK_FALSE(cut.complete);
  // Only a (g 0) expanded; its successors b (1) and c (2) are open, d (10) too: the least open g is 1.
  REQUIRE(cut.stopped_bound_g.has_value());
  CHECK(*cut.stopped_bound_g == 1.0);
  REQUIRE(cut.entries.size() == 1);
  CHECK(cut.entries[0].expanded);
  const std::string text = write_optimality_certificate(task, cut, "bound", stopped_bound_text(task, 1.0));
  CHECK(text.find("\nclaim bound 0.99999999\n") != std::string::npos);
  auto h = make_heuristic("hmax", task);
  BestFirstOptions o;
  o.prune_with_h = true;
  ProofLog log;
  o.proof_log = &log;
  Budget budget({});
  best_first_search(task, *h, o, budget, {});
  // Exhausted, but pruned by g + h-max: no complete proof for a checker of h = 0; the claim "bound" at the least
  // pruned g or the incumbent's (a-c-d, 4), whichever is smaller.
  CHECK_FALSE(log.complete);
  REQUIRE(log.stopped_bound_g.has_value());
  CHECK(*log.stopped_bound_g <= 4.0);
  CHECK(*log.stopped_bound_g > 0.0);
  CHECK_FALSE(log.entries.empty());
}

TEST_CASE("solve --optimal with a proof log: the certifying search after oc, or the blind A* itself") {
  const auto ground = test::mini_survey_task();
  const CompiledTask task(ground);
  for (const std::string heuristic : {"oc", "blind"}) {
    CAPTURE(heuristic);
    ProofLog log;
    PlannerOptions o;
    o.algorithm = Algorithm::AStar;
    o.heuristic = heuristic;
    o.proof_log = &log;
    const SearchResult r = solve(task, o);
    REQUIRE(r.plan);
    CHECK(r.optimal);
    CHECK(r.plan->cost == doctest::Approx(23.0));
    CHECK(log.complete);
    CHECK(log.certifying_search == (heuristic == "oc"));
  }
}

TEST_CASE("the certificate text: header, value names, one line per state") {
  const auto ground = test::parity_task();  // unsolvable: states x = 0, 2, 4, 6, 8
  const CompiledTask task(ground);
  ProofLog log;
  PlannerOptions o;
  o.algorithm = Algorithm::AStar;
  o.heuristic = "blind";
  o.proof_log = &log;
  const SearchResult r = solve(task, o);
  CHECK_FALSE(r.plan);
  REQUIRE(log.complete);
  CHECK(log.entries.size() == 5);
  const std::string text = write_optimality_certificate(task, log, "unsolvable", "");
  CHECK(text.starts_with("auvplan-optimality-certificate 1\n"));
  CHECK(text.find("\nclaim unsolvable\n") != std::string::npos);
  CHECK(text.find("\nvalues (x)\nstates 5\n0 - e 0 0 -\n") != std::string::npos);
  CHECK(text.ends_with("\nend\n"));
}

TEST_CASE("a limit that stops the certifying search leaves the proven optimum and only drops the certificate") {
  const auto ground = test::mini_survey_task();
  const CompiledTask task(ground);
  PlannerOptions o;
  o.algorithm = Algorithm::AStar;
  o.heuristic = "oc";
  const SearchResult proving = solve(task, o);  // oc alone
  REQUIRE(proving.optimal);
  ProofLog log;
  o.proof_log = &log;
  const SearchResult both = solve(task, o);
  REQUIRE(log.complete);
  REQUIRE(both.expanded > proving.expanded + 1);  // the certifying search expands states of its own
  o.limits.max_expansions = proving.expanded + 1;
  const SearchResult cut = solve(task, o);
  CHECK(cut.optimal);
  CHECK(cut.status == SearchStatus::Solved);
  CHECK(cut.plan->cost == doctest::Approx(23.0));
  CHECK_FALSE(log.complete);
  CHECK(log.stopped_by == "node_limit");
}
