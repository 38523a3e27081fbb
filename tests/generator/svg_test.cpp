#include "generator/svg.hpp"

#include <doctest/doctest.h>

#include "generator/lawnmower.hpp"
#include "generator/problem_generator.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("the SVG drawing has the area, legs, path, scale bar, north arrow and legend") {
  nlohmann::json j = testing::box_mission();
  j["contacts"] = {{{"position", {100, -100}}, {"uncertainty_m", 3}, {"heading_deg", 90}}};
  const Mission m = parse_mission(j.dump());
  const GeneratedProblem g = generate_problem(m);
  const Path path = lawnmower_path(m);
  const std::string svg = to_svg(m, g.layout, &path);
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find(">wp9<") != std::string::npos);
  CHECK(svg.find(">r0<") != std::string::npos);
  CHECK(svg.find("100.0 m</text>") != std::string::npos);  // scale bar: a round length near 1/5 of the ~500 m span
  CHECK(svg.find(">N</text>") != std::string::npos);
  CHECK(svg.find("path, sonar on") != std::string::npos);
  CHECK(svg.find("<polyline") != std::string::npos);
}

TEST_CASE("the SVG drawing shows holes unfilled, no-go zones with their clearance, and cells (issue 16)") {
  nlohmann::json j = testing::box_mission();
  j["area"]["polygon"] = {{0, 0}, {600, 0}, {600, 400}, {0, 400}};
  j["area"]["holes"] = {{{80, 80}, {120, 80}, {120, 120}, {80, 120}}};
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["no_go"] = {
      {{"name", "wreck"}, {"polygon", {{250, 150}, {350, 150}, {350, 250}, {250, 250}}}, {"clearance_m", 20}}};
  const Mission m = parse_mission(j.dump(), "m.json");
  const GeneratedProblem g = generate_problem(m);
  const std::string svg = to_svg(m, g.layout);
  // The area and its hole in one even-odd path: two rings.
  const auto area = svg.find("<path fill-rule=\"evenodd\"");
  REQUIRE(area != std::string::npos);
  const std::string d = svg.substr(area, svg.find("/>", area) - area);
  std::size_t rings = 0;
  for (std::size_t at = d.find('M'); at != std::string::npos; at = d.find('M', at + 1)) ++rings;
  CHECK(rings == 2);
  CHECK(svg.find(">wreck</text>") != std::string::npos);
  CHECK(svg.find("no-go zone</text>") != std::string::npos);
  CHECK(svg.find("no-go clearance</text>") != std::string::npos);
  CHECK(svg.find(">cell " + std::to_string(g.layout.cells.size() - 1) + "</text>") != std::string::npos);
  CHECK(svg.find(">cell " + std::to_string(g.layout.cells.size()) + "</text>") == std::string::npos);
  // A plain rectangle mission draws none of these.
  const Mission box = parse_mission(testing::box_mission().dump());
  const std::string plain = to_svg(box, generate_problem(box).layout);
  CHECK(plain.find("no-go") == std::string::npos);
  CHECK(plain.find(">cell ") == std::string::npos);
}

}  // namespace
}  // namespace auvplan::generator
