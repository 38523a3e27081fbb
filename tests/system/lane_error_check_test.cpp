// The lane model's plans under the vehicle's error-state model (planner/system/lane_error_check.cpp).
#include "planner/system/lane_error_check.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "generator/lane_problem.hpp"
#include "generator/path_planner.hpp"
#include "planner/system/lane_planning.hpp"

namespace auvplan::system {
namespace {

generator::Mission requirement_example() {
  return generator::load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350-requirement.json");
}

// Every leg in order, each turn a plain transit (or a GPS fix where `gps_turns`), no mid-leg fix.
std::vector<generator::PlanStep> boustrophedon(const generator::GeneratedProblem& g, bool gps_turns) {
  std::vector<generator::PlanStep> steps;
  for (std::size_t i = 0; i < g.layout.legs.size(); ++i) {
    const bool gps = gps_turns && i > 0;
    const auto& move = gps ? g.layout.gps_transits[i] : g.layout.transits[i];
    steps.push_back({gps ? "transit_gps" : "transit", {move.from, move.to}});
    steps.push_back({"survey", {g.layout.legs[i].a, g.layout.legs[i].b}});
  }
  return steps;
}

const LaneErrorSection& section(const LaneErrorCheck& c, LaneErrorSection::Kind kind, const std::string& lane_of,
                                double along) {
  for (const LaneErrorSection& s : c.sections) {
    if (s.kind == kind && s.where.find(lane_of) != std::string::npos && std::abs(s.along_m - along) < 1e-6) return s;
  }
  throw std::logic_error("no section " + lane_of);
}

TEST_CASE("lane errors: four legs without a fix stay together where the turn joins them and open at the far end") {
  // The 600 x 350 m requirement example, 4 legs along the long edge, every turn plain. The simulator measured the
  // same lawnmower's lanes (`simulate ... --diagnose 60`, 180 lanes): 3-sigma opening 1.74 m at the joined end and
  // 48.64 m at the far end; the error model says about 2 m and 53 m for this layout.
  generator::Mission m = requirement_example();
  m.parameters.legs_along = generator::GeneratorParameters::LegsAlong::LongestEdge;
  const generator::GeneratedProblem g = generator::generate_lane_problem(m, {});
  REQUIRE(g.layout.legs.size() == 4);
  const generator::PlannedPath p = generator::plan_path(boustrophedon(g, false), g, m);
  const LaneErrorCheck c = check_lane_errors(m, p.layout, p.path, 9);
  CHECK_FALSE(c.holds);
  CHECK(c.fixes == 0);
  // Legs 0 and 1 are joined at along 600 m (leg 0 flown towards it), their far end is along 0.
  const std::string first_lane = "lane " + g.data.legs[0].a + " -> " + g.data.legs[0].b;
  const LaneErrorSection& joined = section(c, LaneErrorSection::Kind::Lane, first_lane, 600.0);
  const LaneErrorSection& far = section(c, LaneErrorSection::Kind::Lane, first_lane, 0.0);
  CHECK(joined.three_sigma_m > 0.5);
  CHECK(joined.three_sigma_m < 3.0);
  CHECK(far.three_sigma_m > 40.0);
  CHECK(far.three_sigma_m < 60.0);
  CHECK(joined.overlap_m >= joined.three_sigma_m);
  CHECK(far.overlap_m < far.three_sigma_m);
  CHECK(c.violations > 0);
  CHECK(c.least_margin_m < -30.0);
  // 4 legs x 9 places, 3 lanes x 9, the two edges x 9, the ends of 4 legs.
  CHECK(c.sections_checked == 27 + 18 + 8);
}

TEST_CASE("lane errors: a GPS fix in every turn makes the far end's errors independent, not smaller than one leg's") {
  generator::Mission m = requirement_example();
  m.parameters.legs_along = generator::GeneratorParameters::LegsAlong::LongestEdge;
  const generator::GeneratedProblem g = generator::generate_lane_problem(m, {});
  const generator::PlannedPath plain_path = generator::plan_path(boustrophedon(g, false), g, m);
  const generator::PlannedPath fixed_path = generator::plan_path(boustrophedon(g, true), g, m);
  const LaneErrorCheck plain = check_lane_errors(m, plain_path.layout, plain_path.path);
  const LaneErrorCheck fixed = check_lane_errors(m, fixed_path.layout, fixed_path.path);
  CHECK(fixed.fixes >= 3 * 10);  // three fixes of at least ten readings each
  const std::string first_lane = "lane " + g.data.legs[0].a + " -> " + g.data.legs[0].b;
  const LaneErrorSection& joined_plain = section(plain, LaneErrorSection::Kind::Lane, first_lane, 600.0);
  const LaneErrorSection& joined_fixed = section(fixed, LaneErrorSection::Kind::Lane, first_lane, 600.0);
  const LaneErrorSection& far_plain = section(plain, LaneErrorSection::Kind::Lane, first_lane, 0.0);
  const LaneErrorSection& far_fixed = section(fixed, LaneErrorSection::Kind::Lane, first_lane, 0.0);
  // At the joined end the fix breaks the continuity: the leg's own error comes back in.
  CHECK(joined_fixed.three_sigma_m > 5.0 * joined_plain.three_sigma_m);
  // At the far end it removes the track between the two (the second leg starts from the fix).
  CHECK(far_fixed.three_sigma_m < far_plain.three_sigma_m);
  CHECK_FALSE(fixed.holds);
}

TEST_CASE("lane errors: the lane plan of the requirement example holds under the vehicle's error model") {
  const generator::Mission m = requirement_example();
  const LanePlan plan = plan_lanes(m, 10.0);
  REQUIRE(plan.solved);
  CHECK(plan.error_model.holds);
  CHECK(plan.error_model.violations == 0);
  CHECK(plan.error_model.least_margin_m > 0.0);
  CHECK(plan.error_model.sections_checked > 50);
}

TEST_CASE("lane errors: the area is what must be imaged, not its bounding rectangle") {
  // The example with its north-east corner cut (600,300)-(550,350): the same rectangle and layout, but at along
  // 600 m the area ends 50 m short of the far edge, so the last leg's swath reaches 50 m further beyond it.
  generator::Mission rectangle = requirement_example();
  rectangle.parameters.legs_along = generator::GeneratorParameters::LegsAlong::LongestEdge;
  generator::Mission cut = rectangle;
  cut.area = {{0.0, 0.0}, {600.0, 0.0}, {600.0, 300.0}, {550.0, 350.0}, {0.0, 350.0}};
  cut.areas.front().outline = cut.area;
  const generator::GeneratedProblem g = generator::generate_lane_problem(rectangle, {});
  const generator::PlannedPath p = generator::plan_path(boustrophedon(g, false), g, rectangle);
  const LaneErrorCheck r = check_lane_errors(rectangle, p.layout, p.path, 9);
  const LaneErrorCheck c = check_lane_errors(cut, p.layout, p.path, 9);
  const std::string last = "far edge, leg " + g.data.legs[3].a;
  CHECK(section(c, LaneErrorSection::Kind::Edge, last, 600.0).overlap_m ==
        doctest::Approx(section(r, LaneErrorSection::Kind::Edge, last, 600.0).overlap_m + 50.0).epsilon(1e-3));
  CHECK(section(c, LaneErrorSection::Kind::Edge, last, 525.0).overlap_m ==
        doctest::Approx(section(r, LaneErrorSection::Kind::Edge, last, 525.0).overlap_m));
  CHECK(section(c, LaneErrorSection::Kind::Edge, last, 600.0).three_sigma_m ==
        doctest::Approx(section(r, LaneErrorSection::Kind::Edge, last, 600.0).three_sigma_m));
}

TEST_CASE("lane errors: the lanes are the surveyed lines' neighbours across the area, whatever the order flown") {
  // Leg 1 not flown: legs 0 and 2 are neighbours, 2 spacings apart, and their lane does not close.
  generator::Mission m = requirement_example();
  m.parameters.legs_along = generator::GeneratorParameters::LegsAlong::LongestEdge;
  const generator::GeneratedProblem g = generator::generate_lane_problem(m, {});
  generator::PlannedPath p = generator::plan_path(boustrophedon(g, false), g, m);
  const std::string skipped = "(survey " + g.layout.legs[1].a + " " + g.layout.legs[1].b + ")";
  std::erase_if(p.path.segments, [&](const generator::PathSegment& s) { return s.action == skipped; });
  const LaneErrorCheck c = check_lane_errors(m, p.layout, p.path, 9);
  REQUIRE(c.applicable);
  const std::string lane = "lane " + g.data.legs[0].a + " -> " + g.data.legs[0].b + " / " + g.data.legs[2].a;
  const LaneErrorSection& s = section(c, LaneErrorSection::Kind::Lane, lane, 300.0);
  CHECK(s.overlap_m < 0.0);  // 2 r = 100 m of swath for about 180 m across
  CHECK(c.sections_checked == 2 * 9 + 18 + 6);

  // Nothing surveyed: not applicable, and why.
  p.path.segments.clear();
  const LaneErrorCheck none = check_lane_errors(m, p.layout, p.path);
  CHECK_FALSE(none.applicable);
  CHECK(none.not_applicable == "the path surveys no leg");
}

}  // namespace
}  // namespace auvplan::system
