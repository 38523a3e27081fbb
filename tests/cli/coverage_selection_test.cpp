// The statistical check of a mission's coverage requirement (planner/cli/coverage_selection.cpp): the arithmetic of
// the verdict on hand-set runs, which candidates a mission admits, and the selection flown in the simulator (the
// cheapest that meets it, in order, reproducible, honest when a limit stops it).
#include "planner/cli/coverage_selection.hpp"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "generator/lawnmower.hpp"
#include "generator/mission.hpp"
#include "planner/cli/lane_candidate.hpp"
#include "planner/cli/sim_scenario.hpp"
#include "tests/cli/small_mission.hpp"

namespace auvplan::cli {
namespace {

// 350 m legs over a 300 m wide area, swath 100 m, GPS fixes allowed: a lawnmower of 3 legs.
generator::Mission small_mission(bool gps = true, double data_per_leg = 0.0, bool fix_edge = true) {
  nlohmann::json j = cli_test::small_mission_json();
  j["gps"]["allowed"] = gps;
  if (data_per_leg > 0.0) j["data"] = {{"per_leg_bytes", data_per_leg}};
  if (fix_edge) j["generator"] = {{"legs_along", "longest_edge"}};  // else the other edge's pattern is a candidate too
  return generator::parse_mission(j.dump(), "small.json");
}

std::vector<sim::RunResult> runs_of(const std::vector<double>& coverages) {
  std::vector<sim::RunResult> runs;
  for (double c : coverages) runs.push_back({.coverage = c});
  return runs;
}

generator::CoverageRequirement requirement(double mean, double full, int runs = 8) {
  generator::CoverageRequirement q;
  q.mean_percent = mean;
  q.full_runs_percent = full;
  q.runs = runs;
  q.seed = 11;
  return q;
}

TEST_CASE("the verdict: the mean and the share of full runs, each at least what is required") {
  std::vector<double> c(97, 0.996);
  c.insert(c.end(), 3, 0.99);  // mean 99.582 %, 97 of 100 at >= 99.5 %
  const auto runs = runs_of(c);
  std::string why;
  CHECK(meets_requirement(runs, requirement(99.5, 97.0), &why));
  CHECK(why.empty());
  CHECK_FALSE(meets_requirement(runs, requirement(99.5, 98.0), &why));
  CHECK(why == "97 of 100 runs at >= 99.500 % < the 98 required (98.000 %)");
  CHECK_FALSE(meets_requirement(runs, requirement(99.6, 97.0), &why));
  CHECK(why == "mean 99.582 % < 99.600 %");
  CHECK_FALSE(meets_requirement(runs, requirement(99.6, 98.0), &why));
  CHECK(why == "mean 99.582 % < 99.600 %; 97 of 100 runs at >= 99.500 % < the 98 required (98.000 %)");
  // Decimal requirements meet binary fractions that print as the same number.
  CHECK(meets_requirement(runs_of(std::vector<double>(10, 0.999)), requirement(99.9, 0.0)));
  generator::CoverageRequirement at_99 = requirement(0.0, 100.0);
  at_99.full_threshold_percent = 99.0;
  CHECK(meets_requirement(runs, at_99));  // 0.99 is full at 99 %
  CHECK_FALSE(meets_requirement(runs_of({0.98, 1.0}), at_99, &why));
  CHECK(why == "1 of 2 runs at >= 99.000 % < the 2 required (100.000 %)");
  // A shortfall that rounds away at 3 digits is printed with as many as tell the two apart.
  CHECK_FALSE(meets_requirement(runs_of({0.999997}), requirement(100.0, 0.0), &why));
  CHECK(why == "mean 99.9997 % < 100.0000 %");
  CHECK_FALSE(meets_requirement({}, requirement(0.0, 0.0), &why));
  CHECK(why == "no runs");
}

TEST_CASE("the candidates are the certified plans, each with what vouches for it") {
  const generator::Mission m = small_mission();
  const generator::Path path = generator::lawnmower_path(m);  // any path stands for the plan's here
  const auto all = coverage_candidates({{"certified_plan", path, ""}, {"lane_plan", path, "the lane model's"}});
  REQUIRE(all.size() == 2);
  CHECK(all[0].name == "certified_plan");
  CHECK(all[0].path.duration_s() == path.duration_s());
  CHECK(all[0].basis.find("validated and certified under the thesis's model") != std::string::npos);
  CHECK(all[1].name == "lane_plan");
  CHECK(all[1].basis == "the lane model's");
  CHECK(coverage_candidates({}).empty());
  CHECK(with_other_orientation(small_mission(true, 0.0, false)).parameters.legs_along ==
        generator::GeneratorParameters::LegsAlong::ShortestEdge);
}

TEST_CASE("selection flies the cheapest first and stops at the first that meets the requirement") {
  const generator::Mission m = small_mission();
  const sim::SurveyScenario scenario = scenario_of(m);
  sim::MonteCarloConfig config{0, 0, 2, false};
  // Two real candidates: a plain lawnmower (no compensation: cheap, lanes open) and the lane model's plan.
  const generator::Path lawnmower = generator::lawnmower_path(m);
  std::vector<CertifiedPath> certified{{"certified_plan", lawnmower, ""}};
  std::vector<CandidateNotApplicable> lane_skipped;
  REQUIRE(add_lane_candidate(m, 2.0, certified, lane_skipped));
  REQUIRE(lane_skipped.empty());
  REQUIRE(certified.size() == 2);
  CHECK(certified[1].basis == kLanePlanBasis);
  REQUIRE(lawnmower.duration_s() < certified[1].path.duration_s());
  const auto select = [&](const generator::CoverageRequirement& q, unsigned threads = 2) {
    sim::MonteCarloConfig c = config;
    c.threads = threads;
    return select_for_coverage(coverage_candidates(certified), {}, q, scenario, c);
  };

  const CoverageSelection easy = select(requirement(0.0, 0.0));
  REQUIRE(easy.selected());
  CHECK(easy.selected()->name == "certified_plan");  // the lawnmower is the cheaper path here
  CHECK(easy.evaluated.size() == 1);
  CHECK(easy.evaluated[0].summary.runs.size() == 8);
  CHECK(easy.evaluated[0].summary.runs.front().seed == 11);
  CHECK(selection_json(easy)["verdict"] == "met");
  CHECK(selection_json(easy)["selected"] == "certified_plan");
  CHECK(selection_json(easy)["admitted"].get<std::string>().find("certified plans only") == 0);
  CHECK(selection_json(easy)["why"].get<std::string>().find("certified_plan: the cheapest certified candidate") == 0);

  // More than any path can reach (a mission file cannot say it; the check does not care).
  const generator::CoverageRequirement impossible = requirement(100.001, 0.0);
  const CoverageSelection none = select(impossible);
  CHECK_FALSE(none.selected());
  REQUIRE(none.evaluated.size() == 2);
  CHECK(none.evaluated[0].planned_operation_time_s < none.evaluated[1].planned_operation_time_s);
  CHECK(none.evaluated[1].name == "lane_plan");
  for (const auto& v : none.evaluated) {
    CHECK_FALSE(v.meets);
    CHECK(v.runs_full <= 8);
    CHECK(v.shortfall.find("mean ") == 0);
    CHECK(v.full_low <= v.full_high);
  }
  const nlohmann::json j = selection_json(none);
  CHECK(j["verdict"] == "not met");
  CHECK(j["selected"].is_null());
  CHECK(j["why"] == "no certified candidate flown meets the requirement");
  CHECK(j["candidates"].size() == 2);
  CHECK(j["requirement"]["seed"] == 11);

  // The requirement the lane plan meets and the lawnmower does not (its lanes open by the growth it does not
  // compensate): a mean between the two.
  const double lawnmower_mean = 100.0 * none.evaluated[0].summary.coverage_mean;
  const double lane_mean = 100.0 * none.evaluated[1].summary.coverage_mean;
  REQUIRE(lawnmower_mean < lane_mean);
  const CoverageSelection between = select(requirement(0.5 * (lawnmower_mean + lane_mean), 0.0));
  REQUIRE(between.selected());
  CHECK(between.selected()->name == "lane_plan");
  CHECK(between.evaluated.size() == 2);
  CHECK_FALSE(between.evaluated[0].meets);

  // A time bound below the lane plan's planned time: it is not flown, and says why.
  generator::CoverageRequirement bounded = requirement(0.5 * (lawnmower_mean + lane_mean), 0.0);
  bounded.max_operation_time_s =
      0.5 * (none.evaluated[0].planned_operation_time_s + none.evaluated[1].planned_operation_time_s);
  const CoverageSelection capped = select(bounded);
  CHECK_FALSE(capped.selected());
  CHECK(capped.evaluated.size() == 1);
  REQUIRE(capped.not_applicable.size() == 1);
  CHECK(capped.not_applicable[0].name == "lane_plan");
  CHECK(capped.not_applicable[0].reason.find(" s > max_operation_time_s ") != std::string::npos);
  CHECK(selection_json(capped)["requirement"]["max_operation_time_s"] == *bounded.max_operation_time_s);
  REQUIRE(capped.cheapest_over_time_bound_s);
  CHECK(*capped.cheapest_over_time_bound_s == none.evaluated[1].planned_operation_time_s);
  CHECK(selection_json(capped)["why"].get<std::string>().find(
            "no certified candidate flown meets the requirement; the cheapest above max_operation_time_s ") == 0);

  // The same seeds give the same numbers on any thread count.
  const CoverageSelection one_thread = select(requirement(0.5 * (lawnmower_mean + lane_mean), 0.0), 1);
  REQUIRE(one_thread.evaluated.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(one_thread.evaluated[i].summary.coverage_mean == between.evaluated[i].summary.coverage_mean);
  }
}

TEST_CASE("a limit that stops the runs claims nothing about the requirement") {
  const generator::Mission m = small_mission();
  sim::MonteCarloConfig config{0, 0, 1, false};
  config.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  std::vector<CandidateNotApplicable> skipped;
  const CoverageSelection s =
      select_for_coverage(coverage_candidates({{"certified_plan", generator::lawnmower_path(m), ""}}), skipped,
                          requirement(0.0, 0.0), scenario_of(m), config);
  CHECK(s.stopped_by_limit);
  CHECK_FALSE(s.selected());
  CHECK(s.evaluated.empty());
  CHECK(selection_json(s)["verdict"] == "stopped");
}

}  // namespace
}  // namespace auvplan::cli
