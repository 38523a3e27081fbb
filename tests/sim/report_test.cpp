// Monte Carlo reports: a summary with no completed run has no figures, rather than a measured-looking 0 %.
#include "sim/report.hpp"

#include <doctest/doctest.h>

using namespace auvplan::sim;

TEST_CASE("a path none of whose runs completed reports no figures, in the JSON and in the table") {
  const MonteCarloSummary none = summarize("planned", {});
  RunResult run;
  run.coverage = 0.999;
  run.estimated_coverage = 1.0;
  run.operation_time_s = 100.0;
  run.completed = true;
  const MonteCarloSummary one = summarize("lawnmower", {run});
  const nlohmann::json j = summaries_json({none, one}, false);
  CHECK(j["planned"]["coverage_mean"].is_null());
  CHECK(j["planned"]["operation_time_mean_s"].is_null());
  CHECK(j["planned"]["runs_full"] == 0);
  CHECK(j["lawnmower"]["coverage_mean"].get<double>() == doctest::Approx(99.9));
  CHECK(j["lawnmower"]["runs_full"] == 1);
  const std::string table = format_table({none, one});
  CHECK(table.find("planned          0  (no run completed: no figures)") != std::string::npos);
  CHECK(table.find("lawnmower        1") != std::string::npos);
}
