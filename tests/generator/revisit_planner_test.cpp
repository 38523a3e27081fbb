#include "generator/revisit_planner.hpp"

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "generator/survey_planner.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Contact contact(double x, double y, double compass_deg, double u) {
  return Contact{"c", {x, y}, u, (90.0 - compass_deg) * kDeg};
}

TEST_CASE("contacts cluster by position and direction") {
  const std::vector<Contact> contacts{
      contact(0, 0, 0, 3),    // 0: seen heading north
      contact(10, 0, 5, 4),   // 1: near 0, similar heading
      contact(0, 30, 10, 2),  // 2: 30 m further along, similar heading
      contact(200, 0, 0, 1),  // 3: far away
      contact(5, 5, 180, 1),  // 4: close, but seen heading south
      contact(0, 120, 0, 1),  // 5: same heading, but 120 m along: too long a cluster with 0
  };
  const auto clusters = cluster_contacts(contacts, 50.0, 20.0 * kDeg, 100.0);
  REQUIRE(clusters.size() == 4);
  CHECK(clusters[0].members == std::vector<std::size_t>{0, 1, 2});
  CHECK(clusters[0].heading_rad == doctest::Approx((90.0 - 5.0) * kDeg));
  CHECK(clusters[1].members == std::vector<std::size_t>{3});
  CHECK(clusters[2].members == std::vector<std::size_t>{4});
  CHECK(clusters[3].members == std::vector<std::size_t>{5});
  // A wider angle allowance does not merge opposite headings; a narrow swath splits 0 and 1 (10 m apart, +-3/4 m).
  CHECK(cluster_contacts(contacts, 50.0, 90.0 * kDeg, 100.0).size() == 4);
  CHECK(cluster_contacts(contacts, 50.0, 20.0 * kDeg, 12.0).size() == 5);
}

TEST_CASE("the fix fuses the contacts by inverse variance, never worse than the best contact") {
  CHECK(fused_uncertainty_m({3.0, 4.0}) == doctest::Approx(2.4));  // (1/9 + 1/16)^(-1/2) = 12/5
  CHECK(fused_uncertainty_m({2.0, 2.0, 2.0, 2.0}) == doctest::Approx(1.0));
  CHECK(fused_uncertainty_m({5.0}) == doctest::Approx(5.0));
  CHECK(fused_uncertainty_m({0.0, 4.0}) == 0.0);
}

TEST_CASE("a revisit area is crossed along its direction with run-ins, and connected to the survey") {
  nlohmann::json j = testing::box_mission();
  j["contacts"] = {{{"position", {100, -100}}, {"uncertainty_m", 3}, {"heading_deg", 90}},
                   {{"position", {130, -100}}, {"uncertainty_m", 4}, {"heading_deg", 90}}};
  j["generator"]["cluster_max_length_m"] = 50;
  const Mission m = parse_mission(j.dump());
  SurveyLayout layout = plan_survey(m);
  plan_revisits(layout, m);
  REQUIRE(layout.revisit_areas.size() == 1);
  const RevisitArea& r = layout.revisit_areas[0];
  CHECK(r.name == "r0");
  CHECK(r.entry.heading_rad == doctest::Approx(0.0).scale(1));  // compass 90 = east
  CHECK(r.entry.x_m == doctest::Approx(100.0 - 14.0));          // run-in: 4 m + 10 m turning radius
  CHECK(r.exit.x_m == doctest::Approx(130.0 + 14.0));
  CHECK(r.entry.y_m == doctest::Approx(-100.0));
  CHECK(r.length_m == doctest::Approx(58.0));
  CHECK(r.fix_uncertainty_m == doctest::Approx(2.4));
  CHECK(layout.revisits.size() == 11 * 4);  // k = 4 targets from each of the 11 waypoints
  for (const Move& move : layout.revisits) {
    CHECK(move.via == "r0");
    CHECK(move.uncertainty_m >= 2.4 + 0.04 * 14.0 - 1e-9);  // fix + growth over the run-out
    CHECK(move.time_s > r.length_m / 1.0);
  }
}

TEST_CASE("a revisit whose track would enter a no-go zone is not a move (issue 16)") {
  // The contacts 100 m south of the box; a zone wall between them and the box (y -70 .. -40, x -200 .. 500) cuts every
  // track to them; the same wall beside them (east, x 400 .. 450) leaves the moves.
  const auto revisits = [](const nlohmann::json& wall) {
    nlohmann::json j = testing::box_mission();
    j["start"]["position"] = {30, -20};  // between the wall and the box
    j["contacts"] = {{{"position", {100, -100}}, {"uncertainty_m", 3}, {"heading_deg", 90}},
                     {{"position", {130, -100}}, {"uncertainty_m", 4}, {"heading_deg", 90}}};
    j["generator"]["cluster_max_length_m"] = 50;
    j["generator"]["decomposition"] = "cells";
    j["no_go"] = {{{"name", "wall"}, {"polygon", wall}}};
    const Mission m = parse_mission(j.dump());
    SurveyLayout layout = plan_survey(m);
    plan_revisits(layout, m);
    REQUIRE(layout.revisit_areas.size() == 1);
    return layout.revisits.size();
  };
  CHECK(revisits({{-200, -70}, {500, -70}, {500, -40}, {-200, -40}}) == 0);
  CHECK(revisits({{400, -300}, {450, -300}, {450, 500}, {400, 500}}) > 0);
}

}  // namespace
}  // namespace auvplan::generator
