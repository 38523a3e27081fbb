// Monte Carlo: summaries as in table 6-1, and the same numbers bit for bit on any thread count.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include "model/error.hpp"
#include "sim/monte_carlo.hpp"
#include "tests/sim/test_paths.hpp"
#include "tests/sim/thread_ranks.hpp"

namespace {

using namespace auvplan::sim;

RunResult result(double coverage, double time) {
  RunResult r;
  r.coverage = coverage;
  r.estimated_coverage = 1.0;
  r.operation_time_s = time;
  r.completed = true;
  return r;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

SurveyScenario small_scenario() {
  SurveyScenario s;
  s.area = {{0, 0}, {200, 0}, {200, 150}, {0, 150}};
  s.swath.range_m = 25.0;
  return s;
}

}  // namespace

TEST_CASE("the summary counts full and poor runs, the minimum and the nearest-rank 5th percentile") {
  std::vector<RunResult> runs;
  for (int i = 0; i < 20; ++i) runs.push_back(result(0.90 + 0.005 * i, 100.0 + i));  // 0.900 ... 0.995
  const MonteCarloSummary s = summarize("x", runs);
  CHECK(s.coverage_min == doctest::Approx(0.90));
  CHECK(s.coverage_p5 == doctest::Approx(0.90));  // rank ceil(0.05 * 20) = 1
  CHECK(s.coverage_mean == doctest::Approx(0.9475));
  CHECK(s.operation_time_mean_s == doctest::Approx(109.5));
  CHECK(s.runs_full == 1);       // only 0.995
  CHECK(s.runs_below_96 == 12);  // 0.900 ... 0.955
  CHECK(s.runs_incomplete == 0);
  // Sample standard deviation of 0.900, 0.905, ... 0.995: 0.005 x sqrt(20 x 21 / 12) = 0.0295804; over sqrt(20).
  CHECK(s.coverage_mean_stderr == doctest::Approx(0.005 * std::sqrt(35.0) / std::sqrt(20.0)));
  CHECK(s.full_probability_low == doctest::Approx(0.00126509).epsilon(1e-4));  // 1 of 20, Clopper-Pearson
  CHECK(s.full_probability_high == doctest::Approx(0.248733).epsilon(1e-4));
  runs.push_back(result(0.0, 1.0));
  CHECK(summarize("y", runs).coverage_p5 == doctest::Approx(0.90));  // rank ceil(1.05) = 2
}

TEST_CASE("run i uses seed base + i, and the results are identical bit for bit on 1, 2 and 3 threads") {
  const SurveyScenario scenario = small_scenario();
  const std::vector<MonteCarloCase> cases{{"lawnmower", testing::lawnmower(200.0, 150.0, 25.0, 10.0, 1.5)},
                                          {"dense", testing::lawnmower(200.0, 150.0, 20.0, 10.0, 1.5)}};
  MonteCarloConfig config{6, 100, 1, false};
  const auto one = run_monte_carlo(cases, scenario, config);
  config.threads = 2;
  const auto two = run_monte_carlo(cases, scenario, config);
  config.threads = 3;
  const auto three = run_monte_carlo(cases, scenario, config);
  REQUIRE(one.size() == 2);
  for (std::size_t c = 0; c < 2; ++c) {
    REQUIRE(one[c].runs.size() == 6);
    for (std::size_t i = 0; i < 6; ++i) {
      CHECK(one[c].runs[i].seed == 100 + i);
      CHECK(same_bits(one[c].runs[i].coverage, two[c].runs[i].coverage));
      CHECK(same_bits(one[c].runs[i].coverage, three[c].runs[i].coverage));
      CHECK(same_bits(one[c].runs[i].operation_time_s, three[c].runs[i].operation_time_s));
      CHECK(same_bits(one[c].runs[i].estimated_coverage, three[c].runs[i].estimated_coverage));
    }
    CHECK(same_bits(one[c].coverage_mean, three[c].coverage_mean));
    // The runs differ from each other (the seeds matter) and a run equals a lone evaluation of its seed.
    CHECK(one[c].runs[0].coverage != one[c].runs[1].coverage);
  }
  CHECK(same_bits(evaluate_run(cases[0].path, scenario, 103).coverage, one[0].runs[3].coverage));
  // Legs 40 m apart under a 25 m range overlap by 10 m: they absorb drift that gaps the 50 m spacing.
  CHECK(one[1].coverage_mean > one[0].coverage_mean);
}

TEST_CASE("no runs is bad input") {
  CHECK_THROWS_AS(run_monte_carlo({}, small_scenario(), MonteCarloConfig{0, 1, 1, false}), auvplan::model::InputError);
}

TEST_CASE("bounded Monte Carlo: no limits gives the unbounded numbers; the runs completed before a limit, paired") {
  const SurveyScenario scenario = small_scenario();
  const std::vector<MonteCarloCase> cases{{"lawnmower", testing::lawnmower(200.0, 150.0, 25.0, 10.0, 1.5)},
                                          {"dense", testing::lawnmower(200.0, 150.0, 20.0, 10.0, 1.5)}};
  MonteCarloConfig config{4, 100, 2, false};
  const BoundedMonteCarlo all = run_monte_carlo_bounded(cases, scenario, config);
  CHECK(all.stopped == BoundedMonteCarlo::Stop::None);
  CHECK(all.runs_completed == 4);
  REQUIRE(all.summaries.size() == 2);
  for (std::size_t c = 0; c < 2; ++c) {
    REQUIRE(all.summaries[c].runs.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {  // run i of case c is seed 100 + i, whatever the order they ran in
      const RunResult alone = evaluate_run(cases[c].path, scenario, 100 + i);
      CHECK(same_bits(all.summaries[c].runs[i].coverage, alone.coverage));
      CHECK(all.summaries[c].runs[i].seed == 100 + i);
    }
  }

  SUBCASE("a deadline already passed: no run, status timeout") {
    config.deadline = std::chrono::steady_clock::now();
    const BoundedMonteCarlo r = run_monte_carlo_bounded(cases, scenario, config);
    CHECK(r.stopped == BoundedMonteCarlo::Stop::Timeout);
    CHECK(r.runs_completed == 0);
    CHECK(r.summaries[0].runs.empty());
    CHECK(r.summaries[1].runs.empty());
  }
  SUBCASE("the results array beyond the memory limit: no run, status memory") {
    config.memory_limit_bytes = 8 * sizeof(RunResult) - 1;  // 2 cases x 4 runs do not fit
    const BoundedMonteCarlo r = run_monte_carlo_bounded(cases, scenario, config);
    CHECK(r.stopped == BoundedMonteCarlo::Stop::Memory);
    CHECK(r.runs_completed == 0);
  }
  SUBCASE("room for the results but not for a trace in flight: status memory, accounted memory within the limit") {
    const std::size_t trace = all.summaries[0].runs[0].trace_bytes;
    REQUIRE(trace > 10000);  // hundreds of samples of ~112 bytes
    config.memory_limit_bytes = 8 * sizeof(RunResult) + trace / 2;
    const BoundedMonteCarlo r = run_monte_carlo_bounded(cases, scenario, config);
    CHECK(r.stopped == BoundedMonteCarlo::Stop::Memory);
    CHECK(r.runs_completed == 0);
    CHECK(r.peak_accounted_bytes <= config.memory_limit_bytes);
  }
  SUBCASE("room for one trace at a time: every run completes, one after another, within the limit") {
    std::size_t largest = 0;
    for (const auto& s : all.summaries)
      for (const auto& run : s.runs) largest = std::max(largest, run.trace_bytes);
    config.threads = 1;
    config.memory_limit_bytes = 8 * sizeof(RunResult) + 4 * largest;  // the first estimate is twice the duration's
    const BoundedMonteCarlo r = run_monte_carlo_bounded(cases, scenario, config);
    CHECK(r.stopped == BoundedMonteCarlo::Stop::None);
    CHECK(r.runs_completed == 4);
    CHECK(r.peak_accounted_bytes <= config.memory_limit_bytes);
    CHECK(same_bits(r.summaries[1].coverage_mean, all.summaries[1].coverage_mean));
  }
}

TEST_CASE("the run inspector sees every completed run's trajectory once, at its case and run index") {
  const SurveyScenario scenario = small_scenario();
  const std::vector<MonteCarloCase> cases{{"a", testing::lawnmower(200, 150, 25, 5, 1.5)},
                                          {"b", testing::lawnmower(200, 150, 25, 5, 2.0)}};
  MonteCarloConfig config{3, 7, 2, false};
  std::vector<double> seen(6, -1.0);  // the trajectory's operation time, per case and run
  config.inspect = [&](std::size_t c, std::size_t run, const Trajectory& t) { seen[c * 3 + run] = t.operation_time_s; };
  const auto summaries = run_monte_carlo(cases, scenario, config);
  for (std::size_t c = 0; c < 2; ++c) {
    for (std::size_t i = 0; i < 3; ++i) CHECK(seen[c * 3 + i] == summaries[c].runs[i].operation_time_s);
  }
}

TEST_CASE("spread over 2 and 3 ranks (threads here, MPI ranks in auvplan), every rank returns one process's numbers") {
  const SurveyScenario scenario = small_scenario();
  const std::vector<MonteCarloCase> cases{{"lawnmower", testing::lawnmower(200.0, 150.0, 25.0, 10.0, 1.5)},
                                          {"dense", testing::lawnmower(200.0, 150.0, 20.0, 10.0, 1.5)}};
  const MonteCarloConfig config{7, 100, 1, false};
  const BoundedMonteCarlo one = run_monte_carlo_bounded(cases, scenario, config);
  for (const int size : {2, 3}) {
    CAPTURE(size);
    std::vector<BoundedMonteCarlo> got(static_cast<std::size_t>(size));
    testing::ThreadRanks(size).run([&](RankGroup& group) {
      MonteCarloConfig spread = config;
      spread.ranks = &group;
      got[static_cast<std::size_t>(group.rank())] = run_monte_carlo_bounded(cases, scenario, spread);
    });
    for (const auto& g : got) {
      CHECK(g.stopped == BoundedMonteCarlo::Stop::None);
      CHECK(g.runs_completed == 7);
      REQUIRE(g.exchange);
      CHECK(g.exchange->ranks == size);
      CHECK(g.peak_accounted_bytes == one.peak_accounted_bytes);
      for (std::size_t c = 0; c < 2; ++c) {
        REQUIRE(g.summaries[c].runs.size() == 7);
        for (std::size_t i = 0; i < 7; ++i) {
          CHECK(g.summaries[c].runs[i].seed == 100 + i);
          CHECK(same_bits(g.summaries[c].runs[i].coverage, one.summaries[c].runs[i].coverage));
          CHECK(same_bits(g.summaries[c].runs[i].estimated_coverage, one.summaries[c].runs[i].estimated_coverage));
          CHECK(same_bits(g.summaries[c].runs[i].operation_time_s, one.summaries[c].runs[i].operation_time_s));
        }
        CHECK(same_bits(g.summaries[c].coverage_mean, one.summaries[c].coverage_mean));
        CHECK(same_bits(g.summaries[c].coverage_mean_stderr, one.summaries[c].coverage_mean_stderr));
        CHECK(same_bits(g.summaries[c].coverage_p5, one.summaries[c].coverage_p5));
      }
    }
  }
}

TEST_CASE("ranks that fly different Monte Carlos are told so, on every rank, instead of mixing their runs") {
  const SurveyScenario scenario = small_scenario();
  std::vector<int> refused(2, 0);
  testing::ThreadRanks(2).run([&](RankGroup& group) {
    MonteCarloConfig config{3, group.rank() == 0 ? 100u : 200u, 1, false};  // rank 1 planned other seeds
    config.ranks = &group;
    try {
      run_monte_carlo_bounded({{"lawnmower", testing::lawnmower(200.0, 150.0, 25.0, 10.0, 1.5)}}, scenario, config);
    } catch (const std::runtime_error& e) {
      refused[static_cast<std::size_t>(group.rank())] = std::string(e.what()).find("flew other") != std::string::npos;
    }
  });
  CHECK(refused == std::vector<int>{1, 1});
}

TEST_CASE("a run that fails on one rank fails the Monte Carlo on every rank, an input error staying one") {
  std::vector<std::string> errors(2);
  testing::ThreadRanks(2).run([&](RankGroup& group) {
    MonteCarloConfig config{1, 100, 1, false};  // one run: rank 0 flies it, rank 1 flies none
    config.ranks = &group;
    try {
      run_monte_carlo_bounded({{"empty", auvplan::generator::Path{}}}, small_scenario(), config);
    } catch (const auvplan::model::InputError& e) {
      errors[static_cast<std::size_t>(group.rank())] = e.what();
    }
  });
  CHECK(errors[0] == "simulate: the path has no segments");
  CHECK(errors[1] == errors[0]);  // learnt from rank 0's share
}
