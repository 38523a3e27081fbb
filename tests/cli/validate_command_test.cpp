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

TEST_CASE("the horizon rule: a plan that flies past the navigation model's horizon without a fix is invalid") {
  // Issue 14: the mission names its grade; the generator propagates its growth (0.0596 per m) and the horizon it
  // holds for (690 m after a fix), which the domain enforces as total_uncertainty <= max_uncertainty (42.23 m). Two
  // 600 m legs without a fix fly past it: the validator rejects the U-turn that would start the second.
  const std::string mission = temporary_file("horizon.json", R"({"name": "horizon",
    "area": {"polygon": [[0, 0], [350, 0], [350, 600], [0, 600]], "depth_m": 10},
    "start": {"position": [30, -40], "heading_deg": 0, "uncertainty_m": 3},
    "vehicle": {"survey_speed_mps": 1.2, "min_turn_radius_m": 10, "max_pitch_deg": 20,
                "navigation_grade": "mems_ahrs_dvl"},
    "sonar": {"range_per_side_m": 50}, "gps": {"allowed": true, "surface_distance_m": 20, "surface_time_s": 5},
    "generator": {"legs_along": "longest_edge"}})");
  const std::string dir = mission + ".out";
  const auto g = run_auvplan({"generate", mission, "-o", dir, "--json"});
  CAPTURE(g.err);
  REQUIRE(g.exit_code == 0);
  const auto navigation = nlohmann::json::parse(g.out)["navigation"];
  CHECK(navigation["source"] == "propagated");
  CHECK(navigation["horizon_m"].get<double>() == doctest::Approx(690.3).epsilon(0.01));
  const std::string plan = temporary_file("horizon.plan", "(transit start wp0)\n(survey wp0 wp1)\n(transit wp1 wp3)\n");
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", plan});
  CHECK(v.exit_code == 1);
  CHECK(v.out.find("invalid: step 3 (transit wp1 wp3): (<= (+ (total_uncertainty) (uncertainty_transit wp1 wp3)) "
                   "(max_uncertainty)) is false") != std::string::npos);
  // The first leg alone stays within it.
  const std::string one_leg = temporary_file("horizon-one.plan", "(transit start wp0)\n(survey wp0 wp1)\n");
  const auto w = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", one_leg});
  CHECK(w.out.find("max_uncertainty") == std::string::npos);
}
