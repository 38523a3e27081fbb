// The thesis's scenarios of section 6-1-1 as decisions of the planning system (issue 5 item 6).
#include "planner/system/planning_system.hpp"

#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "planner/system/coverage_check.hpp"
#include "planner/system/sub_problem.hpp"

using namespace auvplan;
using namespace auvplan::system;

namespace {

generator::Mission mission(const std::string& file) {
  return generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/" + file);
}

SystemResult plan(const generator::Mission& m, double limit = 1.0) {
  SystemOptions o;
  o.time_limit_s = limit;
  return plan_mission(m, o);
}

int first_visit_of(const MissionPlan& p, MoveKind kind) {
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    if (p.visits[i].move == kind) return static_cast<int>(i);
  }
  return -1;
}

void check_certified(const generator::Mission& m, const SystemResult& r) {
  REQUIRE(r.status == SystemResult::Status::Planned);
  REQUIRE(r.final.has_value());
  REQUIRE(r.final->validation.has_value());
  CHECK(r.final->validation->valid);
  CHECK(r.final->converged);
  const CoverageCheck c = check_coverage(m.area, *r.final);
  CHECK(c.covered);
  CHECK(c.uncovered_m2 < 1e-6);
  CHECK(r.final->credited_width_m >= r.final->area_width_m);
  // The path flies what the final problem counts: its duration matches the validated metric up to rounding.
  CHECK(r.final->path.duration_s() == doctest::Approx(*operation_time_s(*r.final)).epsilon(0.01));
}

}  // namespace

TEST_CASE("(a) no uncertainty-reducing action allowed: compensation alone covers the area") {
  const auto m = mission("thesis_nofix.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  const PlanCounts c = count(r.plan);
  CHECK(c.legs == 5);
  CHECK(c.gps_fixes == 0);
  CHECK(c.revisits == 0);
  CHECK(r.iterations == 0);
}

TEST_CASE("(b) GPS fixes at 40 m: one fix around halfway and one leg fewer than (a)") {
  const auto none = plan(mission("thesis_nofix.json"));
  const auto m = mission("thesis_gps40.json");
  const SystemResult r = plan(m);
  check_certified(m, r);
  const PlanCounts c = count(r.plan);
  CHECK(c.gps_fixes == 1);
  CHECK(c.legs == count(none.plan).legs - 1);
  // Halfway: the fix is the move to the third of four legs.
  CHECK(first_visit_of(r.plan, MoveKind::Gps) == 2);
  CHECK(r.iterations >= 1);
  CHECK(*operation_time_s(*r.final) < *operation_time_s(*none.final));
  // The iteration planned the fix as planned and one transit earlier and later.
  int variants = 0;
  for (const SubPlan& s : r.sub_plans) variants += s.label.rfind("iteration 1:", 0) == 0 ? 1 : 0;
  CHECK(variants == 3);
}

TEST_CASE("(d) GPS fixes cost less near the surface: at 12.5 m the same decision is cheaper than at 40 m") {
  const auto m12 = mission("thesis_gps12.json");
  const auto r12 = plan(m12);
  const auto r40 = plan(mission("thesis_gps40.json"));
  check_certified(m12, r12);
  CHECK(count(r12.plan).gps_fixes >= 1);
  CHECK(*operation_time_s(*r12.final) < *operation_time_s(*r40.final));
}

TEST_CASE("single pass: the initial plan realised in the full model is valid too") {
  const auto m = mission("thesis_gps40.json");
  SystemOptions o;
  o.time_limit_s = 1.0;
  o.iterate = false;
  const SystemResult r = plan_mission(m, o);
  check_certified(m, r);
  CHECK(r.iterations == 0);
  CHECK(r.sub_plans.size() >= 1);
}

TEST_CASE("an infeasible mission: sonar swath exhausted after two legs, no GPS fix allowed") {
  auto m = mission("thesis_nofix.json");
  m.navigation.growth_straight_per_m = 0.15;  // 53 m per leg against a 100 m swath
  const SystemResult r = plan(m);
  CHECK(r.status == SystemResult::Status::Infeasible);
  CHECK(r.explanation.find("cannot be covered") != std::string::npos);
}

TEST_CASE("problem names are made PDDL-safe") {
  CHECK(problem_name("Thesis 12.5m", "_sub") == "thesis_12_5m_sub");
  CHECK(problem_name("12", "") == "p_12");
}
