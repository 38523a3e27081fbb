// certificate.json's optimality summary (proven / bounded / gap with a number) and report.svg's parts.
#include "planner/system/certificate_report.hpp"

#include <doctest/doctest.h>

#include "generator/mission.hpp"

using namespace auvplan;
using namespace auvplan::system;
using nlohmann::json;

namespace {

json task(const std::string& label, bool chosen, bool optimal, double cost, json bound) {
  return json{{"label", label},
              {"chosen", chosen},
              {"planner_optimal", optimal},
              {"planner_cost", cost},
              {"planner_lower_bound", std::move(bound)}};
}

SystemOptions one_second() {
  SystemOptions o;
  o.time_limit_s = 1.0;
  return o;
}

// thesis_gps40 planned (one GPS fix), its coverage checked, and the certificate without Z3 (tests/verify has those).
struct PlannedThesisGps40 {
  generator::Mission mission =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/thesis_gps40.json");
  SystemResult result = plan_mission(mission, one_second());
  CoverageCheck coverage = check_coverage(mission.area, result.final.value());
  json certificate() const { return certificate_json(result, coverage, CertifyOptions{.z3 = false}); }
};

}  // namespace

TEST_CASE("optimality: proven when every chosen task plan was proven by search; unchosen ones do not count") {
  const json c{{"task_plans", {task("initial", true, true, 100.0, 100.0), task("other", false, false, 90.0, 10.0)}}};
  const json o = optimality_summary(c);
  CHECK(o["kind"] == "proven");
  CHECK(o["gap"] == 0.0);
}

TEST_CASE("optimality: a numeric gap (cost - h-max bound) / cost, the largest over the chosen task plans") {
  const json c{{"task_plans",
                {task("initial", true, false, 200.0, 150.0), task("iteration 1", true, false, 100.0, 80.0),
                 task("iteration 2", true, true, 50.0, 50.0)}}};
  const json o = optimality_summary(c);
  CHECK(o["kind"] == "gap");
  CHECK(o["gap"].get<double>() == doctest::Approx(0.25));
  REQUIRE(o["task_plans"].size() == 3);
  CHECK(o["task_plans"][1]["gap"].get<double>() == doctest::Approx(0.2));
  CHECK(o["task_plans"][2]["gap"] == 0.0);
}

TEST_CASE("optimality: no bound, no number; a Z3 proof within the step bound makes it bounded") {
  const json none{{"task_plans", {task("initial", true, false, 200.0, nullptr)}}};
  CHECK(optimality_summary(none)["kind"] == "gap");
  CHECK(optimality_summary(none)["gap"].is_null());
  json z3 = task("initial", true, false, 200.0, 120.0);
  z3["z3_certificate"] = {{"optimality", {{"result", "proven"}}}};
  const json o = optimality_summary(json{{"task_plans", {z3}}});
  CHECK(o["kind"] == "bounded");
  CHECK(o["gap"].get<double>() == doctest::Approx(0.4));
}

TEST_CASE("the certificate and report of a planned mission: lower bounds, verdict, scale bar, north arrow, legend") {
  const PlannedThesisGps40 planned;
  const auto& [m, r, coverage] = planned;
  const json c = planned.certificate();
  CHECK(c["verdict"] == "certified");
  for (const json& t : c["task_plans"]) {
    if (t["status"] != "solved") continue;
    REQUIRE(t["planner_lower_bound"].is_number());
    CHECK(t["planner_lower_bound"].get<double>() <= t["planner_cost"].get<double>() + 1e-9);
    CHECK(t["planner_lower_bound"].get<double>() > 0.0);
  }
  const std::string svg = report_svg(m, r, coverage, c);
  CHECK(svg.find("id=\"legend\"") != std::string::npos);
  CHECK(svg.find(">N</text>") != std::string::npos);
  CHECK(svg.find(">50 m</text>") !=
        std::string::npos);  // a fifth of the ~400 m drawing, rounded down to 1, 2, 5 x 10^k
  CHECK(svg.find("operation time: ") != std::string::npos);
  CHECK(svg.find("GPS fixes: 1") != std::string::npos);
  CHECK(svg.find("certificate: certified") != std::string::npos);
}

TEST_CASE("a model check that does not hold makes the certificate not certified, with its reasons and in the report") {
  const PlannedThesisGps40 planned;
  const auto& [m, r, coverage] = planned;
  json holds = planned.certificate();
  // What planner/cli/model_check.cpp writes (its own tests fly the plan); here only how it is recorded.
  const json figures{{"verdict", "holds"},
                     {"runs", 20},
                     {"runs_completed", 20},
                     {"reasons", json::array()},
                     {"legs", 80},
                     {"legs_within_3sigma", 80},
                     {"legs_within_percent", 100.0},
                     {"coverage_mean_percent", 99.9},
                     {"coverage_min_percent", 99.1},
                     {"planned_operation_time_s", 1720.7},
                     {"flown_operation_time_mean_s", 1730.0},
                     {"time_error_percent", 0.54}};
  record_model_check(holds, figures);
  CHECK(holds["verdict"] == "certified");
  CHECK_FALSE(holds.contains("not_certified_because"));
  const std::string svg = report_svg(m, r, coverage, holds);
  CHECK(svg.find("model check: holds (20 of 20 runs)") != std::string::npos);
  CHECK(svg.find("legs within the planned 3-sigma: 80 of 80 (100.0 %)") != std::string::npos);
  CHECK(svg.find("against planned 1720.7 s (+0.54 %)") != std::string::npos);

  json fails = planned.certificate();
  json bad = figures;
  bad["verdict"] = "does not hold";
  bad["reasons"] = {"3.8 % of the legs kept their true across-track offset within the planned 3-sigma"};
  record_model_check(fails, bad);
  CHECK(fails["verdict"] == "not certified");
  CHECK(fails["final_problem"]["valid"] == true);
  REQUIRE(fails["not_certified_because"].size() == 1);
  CHECK(fails["not_certified_because"][0].get<std::string>().rfind("model check: 3.8 %", 0) == 0);

  json stopped = planned.certificate();  // a check a limit cut claims nothing: the verdict stands
  record_model_check(stopped, json{{"verdict", "stopped"}, {"runs", 20}, {"runs_completed", 3}, {"reasons", {"x"}}});
  CHECK(stopped["verdict"] == "certified");
  CHECK(report_svg(m, r, coverage, stopped).find("model check: stopped (3 of 20 runs)") != std::string::npos);
}

TEST_CASE("with check_optimality_certificates every call proven optimal carries its checked certificate") {
  const generator::Mission mission =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/thesis_gps40.json");
  SystemOptions o = one_second();
  o.check_optimality_certificates = true;
  const SystemResult result = plan_mission(mission, o);
  const CoverageCheck coverage = check_coverage(mission.area, result.final.value());
  const json c = certificate_json(result, coverage, CertifyOptions{.z3 = false});
  int certified = 0;
  for (const json& t : c["task_plans"]) {
    if (!t["planner_optimal"].get<bool>()) continue;
    REQUIRE(t.contains("optimality_certificate"));
    CHECK(t["optimality_certificate"]["result"] == "certified");
    ++certified;
  }
  CHECK(certified > 0);
  const json summary = optimality_summary(c);
  CHECK(summary["kind"] == "proven");
  CHECK(summary["certificate"] == "checked");
  // Off (the default): no such field, and the summary says so.
  const PlannedThesisGps40 plain;
  const json plain_certificate = plain.certificate();  // a range-for over a temporary's member would dangle
  for (const json& t : plain_certificate["task_plans"]) CHECK_FALSE(t.contains("optimality_certificate"));
  CHECK(optimality_summary(plain.certificate())["certificate"] == "not checked");
}

TEST_CASE("the no-go check is recorded; a path inside a grown zone makes the certificate not certified") {
  const PlannedThesisGps40 planned;
  json clear = planned.certificate();
  record_no_go(clear, check_no_go(planned.mission, planned.result.final->path));  // the mission has no zones
  CHECK(clear["verdict"] == "certified");
  CHECK(clear["no_go"]["zones"] == 0);
  CHECK(clear["no_go"]["clear"] == true);
  CHECK_FALSE(clear.contains("not_certified_because"));

  NoGoPathCheck inside;
  inside.zones = 1;
  inside.samples = 12;
  inside.clear = false;
  inside.first_inside = NoGoPathCheck::Inside{3, "(transit wp1 wp2)", {120.0, 50.0}};
  json entered = planned.certificate();
  record_no_go(entered, inside);
  CHECK(entered["verdict"] == "not certified");
  CHECK(entered["no_go"]["clear"] == false);
  CHECK(entered["no_go"]["first_inside"]["segment"] == 3);
  REQUIRE(entered["not_certified_because"].size() == 1);
  CHECK(entered["not_certified_because"][0].get<std::string>().rfind("no-go: the path of (transit wp1 wp2)", 0) == 0);
}

TEST_CASE("the report of a cell mission draws its no-go zone, the clearance and the numbered cells (issue 16)") {
  const generator::Mission m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/wreck-600x400.json");
  const SystemResult r = plan_mission(m, one_second());
  REQUIRE(r.final.has_value());
  REQUIRE(r.final->layout.cells.size() == 4);
  const CoverageCheck coverage = check_coverage(m, *r.final);
  const std::string svg = report_svg(m, r, coverage, certificate_json(r, coverage, CertifyOptions{.z3 = false}));
  const auto count = [&svg](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("class=\"no_go_zone\"") == 1);
  CHECK(count("class=\"no_go_clearance\"") == 1);
  CHECK(count("class=\"cell\"") == 4);
  CHECK(count("class=\"cell_label\"") == 4);
  CHECK(svg.find(">no-go zone</text>") != std::string::npos);
  CHECK(svg.find(">cell (numbered)</text>") != std::string::npos);
  CHECK(svg.find(">hole (not surveyed)</text>") == std::string::npos);  // the wreck's area has no hole
  // A rectangle mission draws none of them.
  const PlannedThesisGps40 plain;
  const std::string plain_svg = report_svg(plain.mission, plain.result, plain.coverage, plain.certificate());
  CHECK(plain_svg.find("class=\"cell\"") == std::string::npos);
  CHECK(plain_svg.find("no-go") == std::string::npos);
}
