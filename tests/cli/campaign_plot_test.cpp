// The campaign's plot (planner/cli/campaign_plot.hpp): two panels per mission, one point with its interval per cell,
// the labels naming only what varies.
#include <doctest/doctest.h>

#include <string>

#include "planner/cli/campaign_plot.hpp"

using namespace auvplan::cli;

namespace {

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

CellRow cell(const std::string& mission, const std::string& grade, double noise, bool planned) {
  CellRow r;
  r.mission = mission;
  r.navigation_grade = grade;
  r.current = "mission";
  r.noise_scale = noise;
  r.runs = 10;
  r.planned = planned;
  r.coverage_mean = 99.2;
  r.coverage_mean_stderr = 0.1;
  r.runs_full = 7;
  r.runs_full_low = 34.8;
  r.runs_full_high = 93.3;
  return r;
}

}  // namespace

TEST_CASE("the plot: per mission a coverage and a full-run panel, a point per cell, 'no plan' where none") {
  const std::string svg = campaign_svg({cell("a", "mems_ahrs_dvl", 1, true), cell("a", "fog_ins_dvl", 2, true),
                                        cell("b", "mems_ahrs_dvl", 1, true), cell("b", "fog_ins_dvl", 2, false)});
  CHECK(svg.find("<svg") == 0);
  CHECK(count(svg, "<circle") == 6);  // 3 flown cells x 2 panels
  CHECK(count(svg, "no plan") == 2);
  CHECK(count(svg, ": mean coverage (%)") == 2);
  CHECK(count(svg, ": full runs (%)") == 2);
  CHECK(count(svg, ">fog_ins_dvl noise x2<") == 4);  // grade and noise vary; seed, runs and current do not
  CHECK(svg.find("seed") == std::string::npos);
  // The coverage axis starts at the whole percent below the lowest interval: 99.2 - 1.96 x 0.1 -> 99.
  CHECK(svg.find(">99.0</text>") != std::string::npos);
}
