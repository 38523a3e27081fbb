// The dispatcher's low-level actions (section 2-2, table 3-1) of planned missions: time order, sonar only on survey
// legs and revisit crossings, one surface fix per GPS transit, hold and communicate for the whole hand-over.
#include "planner/system/dispatcher.hpp"

#include <doctest/doctest.h>

#include <string>

#include "generator/mission.hpp"
#include "planner/system/planning_system.hpp"

using namespace auvplan;
using namespace auvplan::system;
using nlohmann::json;

namespace {

struct Planned {
  generator::Mission mission;
  SystemResult result;
  json actions;
};

Planned planned(const std::string& file) {
  Planned p{generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/" + file), {}, {}};
  SystemOptions o;
  o.time_limit_s = 1.0;
  p.result = plan_mission(p.mission, o);
  REQUIRE(p.result.final.has_value());
  p.actions = dispatcher_actions(p.mission, p.result.final->path);
  return p;
}

// Seconds of sonar-on time by the actions, and by the path (survey legs and revisit crossings).
double sonar_on_s(const json& actions) {
  double on = 0.0, since = -1.0;
  for (const json& a : actions["actions"]) {
    if (a["type"] == "sensor_on") since = a["t_start_s"].get<double>();
    if (a["type"] == "sensor_off") {
      REQUIRE(since >= 0.0);
      on += a["t_start_s"].get<double>() - since;
      since = -1.0;
    }
  }
  CHECK(since < 0.0);  // switched off at the end
  return on;
}

double sonar_on_s(const generator::Path& path) {
  double on = 0.0;
  for (const auto& s : path.segments) on += s.sonar_on() ? s.duration_s : 0.0;
  return on;
}

int count_type(const json& actions, const std::string& type) {
  int n = 0;
  for (const json& a : actions["actions"]) n += a["type"] == type ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("dispatcher: a GPS plan starts with goto, runs in time order, surfaces once per fix, sonar on legs only") {
  const Planned p = planned("thesis_gps40.json");
  const json& a = p.actions["actions"];
  REQUIRE(a.size() > 3);
  CHECK(a[0]["type"] == "goto");
  CHECK(a[0]["to"]["depth_m"] == 40.0);
  double t = 0.0;
  for (const json& x : a) {
    CHECK(x["t_start_s"].get<double>() >= t - 1e-9);
    CHECK(x["t_end_s"].get<double>() >= x["t_start_s"].get<double>());
    t = x["t_start_s"].get<double>();
  }
  CHECK(p.actions["duration_s"].get<double>() == doctest::Approx(p.result.final->path.duration_s()));
  CHECK(count_type(p.actions, "surface_gps_fix") == count(p.result.plan).gps_fixes);
  CHECK(count_type(p.actions, "sensor_on") == count(p.result.plan).legs);  // one per leg, off in between
  CHECK(sonar_on_s(p.actions) == doctest::Approx(sonar_on_s(p.result.final->path)));
  // At the surface from reaching it to leaving it: at least the hold (10 s) and d_gps (20 m at 1.2 m/s).
  for (const json& x : a) {
    if (x["type"] != "surface_gps_fix") continue;
    CHECK(x["from"]["depth_m"] == 0.0);
    CHECK(x["to"]["depth_m"] == 0.0);
    CHECK(x["t_end_s"].get<double>() - x["t_start_s"].get<double>() >= 10.0 + 20.0 / 1.2 - 1e-6);
  }
}

TEST_CASE("dispatcher: a revisit crossing has the sonar on; a communication holds position while sending") {
  const Planned r = planned("revisit_near_gps40.json");
  CHECK(count_type(r.actions, "sensor_on") == count(r.result.plan).legs + count(r.result.plan).revisits);
  CHECK(sonar_on_s(r.actions) == doctest::Approx(sonar_on_s(r.result.final->path)));

  const Planned c = planned("comm_threshold.json");
  CHECK(count_type(c.actions, "communicate") == 2);
  CHECK(count_type(c.actions, "hold_position") == 2);
  CHECK(count_type(c.actions, "surface_gps_fix") == 0);
  double sent = 0.0;
  for (const json& x : c.actions["actions"]) {
    if (x["type"] == "communicate") sent += (x["t_end_s"].get<double>() - x["t_start_s"].get<double>()) * 10.0;
  }
  CHECK(sent == doctest::Approx(4 * 31.08));  // every leg's data handed over, at 10 bytes/s
}
