#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "tests/cli/run_program.hpp"
#include "tests/cli/small_domains.hpp"

using auvplan::cli_test::kRoadDomain;
using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::temporary_file;

namespace {

const char* const kProblem = R"((define (problem to-d)
  (:domain roads)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b d) (road a c) (road c d)
         (= (length a b) 0.1) (= (length b d) 0.2) (= (length a c) 1) (= (length c d) 3) (= (total-cost) 0))
  (:goal (at d))
  (:metric minimize (total-cost)))
)";

struct Files {
  std::string domain = temporary_file("roads.pddl", kRoadDomain);
  std::string problem = temporary_file("to-d.pddl", kProblem);
};

}  // namespace

TEST_CASE("validate: a valid plan prints its exact metric and exits 0") {
  const Files f;
  const std::string plan =
      temporary_file("ok.plan", "0.000: (drive a b) [0.1]\n0.100: (DRIVE b d) [0.2]\n; cost 0.3\n");
  const auto r = run_auvplan({"validate", f.domain, f.problem, plan});
  CHECK(r.exit_code == 0);
  CHECK(r.out == "valid, metric = 0.3\n");  // exact: 0.1 + 0.2, not 0.30000000000000004
  const auto j = run_auvplan({"validate", f.domain, f.problem, plan, "--json"});
  CHECK(j.exit_code == 0);
  const auto json = nlohmann::json::parse(j.out);
  CHECK(json["valid"] == true);
  CHECK(json["cost"].get<double>() == doctest::Approx(0.3));
  CHECK(json["cost_exact"] == "0.3");
  CHECK(json["failure"].is_null());
  CHECK(json["steps"] == 2);
}

TEST_CASE("validate: an invalid plan names the step and exits 1") {
  const Files f;
  const std::string plan = temporary_file("bad.plan", "(drive a b)\n(drive c d)\n");
  const auto r = run_auvplan({"validate", f.domain, f.problem, plan});
  CHECK(r.exit_code == 1);
  CHECK(r.out == "invalid: step 2 (drive c d): (at c) is false\n");
  const auto j = run_auvplan({"validate", f.domain, f.problem, plan, "--json"});
  CHECK(j.exit_code == 1);
  const auto json = nlohmann::json::parse(j.out);
  CHECK(json["valid"] == false);
  CHECK(json["cost"].is_null());
  CHECK(json["failure"]["step"] == 2);
  CHECK(json["failure"]["action"] == "(drive c d)");
  CHECK(json["failure"]["line"] == 2);
  CHECK(json["failure"]["message"] == "step 2 (drive c d): (at c) is false");
  const std::string short_plan = temporary_file("short.plan", "(drive a b)\n");
  const auto s = run_auvplan({"validate", f.domain, f.problem, short_plan});
  CHECK(s.exit_code == 1);
  CHECK(s.out == "invalid: goal not satisfied: (at d) is false\n");
}

TEST_CASE("validate: unreadable input exits 2 with the position") {
  const Files f;
  const std::string plan = temporary_file("broken.plan", "(drive a b)\n(drive b\n");
  const auto r = run_auvplan({"validate", f.domain, f.problem, plan});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("broken.plan:2:9: expected ')' to close the action") != std::string::npos);
  const auto m = run_auvplan({"validate", f.domain, f.problem, plan + ".missing"});
  CHECK(m.exit_code == 2);
  CHECK(m.err.find("cannot read plan file") != std::string::npos);
  const auto d = run_auvplan({"validate", f.problem, f.problem, plan});
  CHECK(d.exit_code == 2);
}
