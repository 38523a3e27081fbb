#include "generator/imc/plan_check.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <vector>

#include "generator/imc/codec.hpp"
#include "generator/imc/message.hpp"
#include "refused_plans.hpp"
#include "sample_messages.hpp"

namespace auvplan::imc {
namespace {

// DUNE's LAUV (../shared/dune/README.md): 105 m, home 41.1850 N 8.7062 W; 5 km around it.
PlanLimits lauv() {
  PlanLimits l;
  l.max_depth_m = 105.0;
  l.home = PlanLimits::Home{41.185 * testing::kRad, -8.7062 * testing::kRad, 5000.0};
  return l;
}

FollowPath& path_of(PlanSpecification& p, std::size_t i = 0) {
  return const_cast<FollowPath&>(*p.maneuvers.at(i).data->get_if<FollowPath>());
}

// The one issue found, as "where: what" (or all of them joined, when there is not exactly one).
std::string only_issue(const PlanSpecification& p, const PlanLimits& l = lauv()) {
  std::string text;
  for (const PlanIssue& i : check_plan(p, l)) text += (text.empty() ? "" : " | ") + i.where + ": " + i.what;
  return text;
}

TEST_CASE("the sample plan passes, and so does it without a home to measure from") {
  CHECK(check_plan(testing::sample_plan(), lauv()).empty());
  PlanLimits no_home = lauv();
  no_home.home.reset();
  CHECK(check_plan(testing::sample_plan(), no_home).empty());
}

TEST_CASE("what DUNE rejects at start is found first: no maneuvers, bad start, duplicate ids, no incoming transition") {
  PlanSpecification none;
  none.plan_id = "empty";
  CHECK(only_issue(none) == "plan: has no maneuvers");
  PlanSpecification bad_start = testing::sample_plan();
  bad_start.start_man_id = "7";
  CHECK(only_issue(bad_start) ==
        "plan: start_man_id \"7\" names no maneuver | maneuver 1: has no incoming transition and is not the start "
        "maneuver");
  PlanSpecification twice = testing::sample_plan();
  twice.maneuvers[1].maneuver_id = "1";
  twice.transitions.clear();
  CHECK(only_issue(twice) == "maneuver 1: the id is used by 2 maneuvers");
  PlanSpecification orphan = testing::sample_plan();
  orphan.transitions.clear();
  CHECK(only_issue(orphan) == "maneuver 2: has no incoming transition and is not the start maneuver");
  PlanSpecification dangling = testing::sample_plan();
  dangling.transitions[0].dest_man = "3";
  CHECK(only_issue(dangling) ==
        "transition 0: dest_man \"3\" names no maneuver | maneuver 2: has no incoming transition and is not the "
        "start maneuver");
}

TEST_CASE("unsupported maneuvers and missing data") {
  PlanSpecification p = testing::sample_plan();
  p.maneuvers[1].data = Message(PathPoint{});
  CHECK(only_issue(p) ==
        "maneuver 2 (PathPoint): is not a maneuver auvplan sends (FollowPath, PopUp, Goto, Loiter, StationKeeping)");
  p.maneuvers[1].data = InlineMessage();
  CHECK(only_issue(p) == "maneuver 2: has no maneuver data");
}

TEST_CASE("Goto, Loiter and StationKeeping: their place, depth and speed are checked like a path's") {
  PlanSpecification sample = testing::sample_plan();
  const FollowPath& path = path_of(sample);
  const auto with = [&](auto m) {
    m.lat = path.lat;
    m.lon = path.lon;
    m.z = 200.0f;  // beyond the LAUV's 105 m
    m.z_units = ZUnits::Depth;
    m.speed = 1.2f;
    m.speed_units = SpeedUnits::MetersPerSecond;
    PlanSpecification p = testing::sample_plan();
    p.maneuvers[1].data = Message(m);
    return only_issue(p);
  };
  CHECK(with(Goto{}) == "maneuver 2 (Goto): depth 200 m is beyond the vehicle's limit of 105 m");
  CHECK(with(Loiter{}) == "maneuver 2 (Loiter): depth 200 m is beyond the vehicle's limit of 105 m");
  CHECK(with(StationKeeping{}) == "maneuver 2 (StationKeeping): depth 200 m is beyond the vehicle's limit of 105 m");
}

TEST_CASE("what DUNE accepts and then flies wrongly: degrees, depths of points, z_units NONE, empty paths, far away") {
  PlanSpecification degrees = testing::sample_plan();
  path_of(degrees).lat = 41.185;  // degrees where radians belong
  CHECK(only_issue(degrees) ==
        "maneuver 1 (FollowPath): lat/lon 41.185, -0.151952 are not radians within [-pi/2, pi/2] x [-pi, pi] "
        "(degrees given as radians?)");
  PlanSpecification small_degrees = testing::sample_plan();
  path_of(small_degrees).lat = 0.5;  // within radians' range but 3000 km from home
  CHECK(only_issue(small_degrees).find("m from home, beyond the 5000 m allowed") != std::string::npos);
  PlanSpecification deep = testing::sample_plan();
  path_of(deep).points[2].z = 500.0f;  // DUNE dives to its clamp
  CHECK(only_issue(deep) == "maneuver 1 (FollowPath) point 2: depth 510 m is beyond the vehicle's limit of 105 m");
  PlanSpecification deep_maneuver = testing::sample_plan();
  path_of(deep_maneuver).z = 110.0f;
  CHECK(check_plan(deep_maneuver, lauv()).size() == 4);  // the maneuver and its 3 points
  PlanSpecification no_units = testing::sample_plan();
  path_of(no_units).z_units = ZUnits::None;
  CHECK(only_issue(no_units) ==
        "maneuver 1 (FollowPath): z_units must be DEPTH or ALTITUDE (with NONE DUNE times out waiting for a vertical "
        "control mode)");
  PlanSpecification empty = testing::sample_plan();
  path_of(empty).points.clear();
  CHECK(only_issue(empty) == "maneuver 1 (FollowPath): has no path points");
  PlanSpecification far = testing::sample_plan();
  path_of(far).lat += 35000.0 / 6371008.8;  // 35 km north
  const std::string issues = only_issue(far);
  CHECK(issues.find("maneuver 1 (FollowPath): is 35000 m from home") == 0);
  CHECK(check_plan(far, lauv()).size() == 4);  // the maneuver and its 3 points
  PlanSpecification above = testing::sample_plan();
  path_of(above).points[1].z = -11.0f;
  CHECK(only_issue(above) == "maneuver 1 (FollowPath) point 1: depth -1 m is above the surface");
  PlanSpecification slow = testing::sample_plan();
  path_of(slow).speed = 0.0f;
  path_of(slow).speed_units = SpeedUnits::Rpm;
  CHECK(only_issue(slow) ==
        "maneuver 1 (FollowPath): speed 0 is not positive | maneuver 1 (FollowPath): speed_units must be METERS_PS "
        "(auvplan plans in m/s)");
}

TEST_CASE("a PopUp at the current position has no place to check; one at lat/lon has") {
  PlanSpecification p = testing::sample_plan();
  PopUp& up = const_cast<PopUp&>(*p.maneuvers[1].data->get_if<PopUp>());
  up.lat = up.lon = 2.0;  // lon 2 rad is far away
  CHECK(check_plan(p, lauv()).size() == 1);
  up.flags = PopUpFlags::CurrentPosition | PopUpFlags::WaitAtSurface;
  CHECK(check_plan(p, lauv()).empty());
}

std::vector<std::uint8_t> data(const std::string& name) {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/tests/generator/imc/data/" + name, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_CASE(
    "every plan DUNE refused (its own FAILURE replies, tests/generator/imc/data) is refused by auvplan's checks "
    "first") {
  // The plan DUNE accepted and flew; the variants are the plans sent to DUNE, one change each.
  const Packet sent = decode(data("auvplan-start-lonlat-pentagon.imc"));
  const PlanSpecification& good = *sent.message.get_if<PlanControl>()->arg->get_if<PlanSpecification>();
  CHECK(check_plan(good, lauv()).empty());
  const std::vector<std::pair<std::string, std::string>> dune_says = {
      {"no_maneuvers", "parse error: lonlat_pentagon_no_maneuvers: no maneuvers"},
      {"bad_start", "parse error: 1: maneuver has no incoming transition and it's not the initial maneuver"},
      {"duplicate_id", "parse error: invalid maneuver id '2'"},
      {"no_incoming", "parse error: 2: maneuver has no incoming transition and it's not the initial maneuver"},
      {"too_deep", "parse error: 2: maneuver depth beyond limits"},
  };
  const auto variants = testing::refused_plans(good);
  REQUIRE(variants.size() == dune_says.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const std::string name = variants[i].first;
    CAPTURE(name);
    REQUIRE(name == dune_says[i].first);
    const Packet reply = decode(data("dune-refused-" + name + ".imc"));
    const auto* pc = reply.message.get_if<PlanControl>();
    REQUIRE(pc != nullptr);
    CHECK(pc->type == PlanControlType::Failure);
    CHECK(pc->plan_id == variants[i].second.plan_id);
    CHECK(pc->info == dune_says[i].second);
    CHECK_FALSE(check_plan(variants[i].second, lauv()).empty());
  }
  // What auvplan says of the deep one, where DUNE names only the maneuver.
  CHECK(only_issue(variants[4].second)
            .find("maneuver 2 (FollowPath): depth 200 m is beyond the vehicle's limit of 105 m") == 0);
}

}  // namespace
}  // namespace auvplan::imc
