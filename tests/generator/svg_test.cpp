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

}  // namespace
}  // namespace auvplan::generator
