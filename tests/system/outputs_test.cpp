// The plan command's outputs in their tools' formats: path.geojson against RFC 7946's structure, the vehicle plan
// against IMC's message definitions (LSTS IMC.xml: PlanSpecification, PlanManeuver, PlanTransition, FollowPath,
// PathPoint, PopUp, Goto; the console map's Map, MapFeature, MapPoint), the IPC plan text and the summary.
#include "planner/system/outputs.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <nlohmann/json.hpp>

#include "generator/geojson.hpp"
#include "generator/imc/json.hpp"
#include "generator/imc_map.hpp"
#include "generator/imc_plan.hpp"
#include "generator/mission.hpp"
#include "planner/system/planning_system.hpp"

using namespace auvplan;
using namespace auvplan::system;
using nlohmann::json;

namespace {

generator::Mission mission(const std::string& file) {
  return generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/" + file);
}

const SystemResult& planned_from_docs() {
  static const SystemResult r = [] {
    SystemOptions o;
    o.time_limit_s = 1.0;
    return plan_mission(mission("from_docs.json"), o);
  }();
  return r;
}

// ---- RFC 7946 -------------------------------------------------------------------------------------------------

struct GeoCheck {
  bool lonlat = true;  // positions must be [lon, lat] within WGS84's ranges
  std::vector<std::string> errors;
  int features = 0, polygons = 0, positions = 0;
  std::map<std::string, int> kinds;
  void fail(const std::string& where, const std::string& what) { errors.push_back(where + ": " + what); }

  void position(const json& p, const std::string& where) {
    if (!p.is_array() || p.size() < 2 || p.size() > 3) return fail(where, "a position is an array of 2 or 3 numbers");
    for (const json& c : p) {
      if (!c.is_number()) return fail(where, "a position holds numbers only");
    }
    ++positions;
    if (lonlat && (std::abs(p[0].get<double>()) > 180.0 || std::abs(p[1].get<double>()) > 90.0))
      fail(where, "longitude within [-180, 180], latitude within [-90, 90]");
  }
  void line(const json& c, const std::string& where) {
    if (!c.is_array() || c.size() < 2) return fail(where, "a LineString has two or more positions");
    for (std::size_t i = 0; i < c.size(); ++i) position(c[i], where + "/" + std::to_string(i));
  }
  // Twice the signed area (shoelace) of a ring in its own coordinates: > 0 counter-clockwise.
  static double signed_area2(const json& ring) {
    double a = 0.0;
    for (std::size_t i = 0; i + 1 < ring.size(); ++i)
      a += ring[i][0].get<double>() * ring[i + 1][1].get<double>() - ring[i + 1][0].get<double>() * ring[i][1].get<double>();
    return a;
  }
  void polygon(const json& c, const std::string& where) {
    if (!c.is_array() || c.empty()) return fail(where, "a Polygon is an array of linear rings");
    ++polygons;
    for (std::size_t r = 0; r < c.size(); ++r) {
      const json& ring = c[r];
      const std::string w = where + "/" + std::to_string(r);
      if (!ring.is_array() || ring.size() < 4) return fail(w, "a linear ring has four or more positions");
      for (std::size_t i = 0; i < ring.size(); ++i) position(ring[i], w + "/" + std::to_string(i));
      if (ring.front() != ring.back()) fail(w, "a linear ring is closed (first and last positions equal)");
      const double a = signed_area2(ring);
      if (r == 0 && !(a > 0.0)) fail(w, "the exterior ring is counter-clockwise (right-hand rule)");
      if (r > 0 && !(a < 0.0)) fail(w, "holes are clockwise (right-hand rule)");
    }
  }
  void geometry(const json& g, const std::string& where) {
    if (g.is_null()) return;
    if (!g.is_object() || !g.contains("type") || !g["type"].is_string()) return fail(where, "a geometry object with a type");
    const std::string t = g["type"];
    if (!g.contains("coordinates")) return fail(where, "a geometry has coordinates");
    const json& c = g["coordinates"];
    if (t == "Point") return position(c, where);
    if (t == "LineString") return line(c, where);
    if (t == "Polygon") return polygon(c, where);
    fail(where, "unexpected geometry type " + t);
  }
  void collection(const json& d) {
    if (!d.is_object() || d.value("type", "") != "FeatureCollection") return fail("/", "a FeatureCollection");
    if (d.contains("crs")) fail("/crs", "RFC 7946 removed the crs member");
    if (!d.contains("features") || !d["features"].is_array()) return fail("/features", "an array");
    for (std::size_t i = 0; i < d["features"].size(); ++i) {
      const json& f = d["features"][i];
      const std::string w = "/features/" + std::to_string(i);
      if (!f.is_object() || f.value("type", "") != "Feature") {
        fail(w, "a Feature");
        continue;
      }
      ++features;
      if (!f.contains("geometry")) fail(w, "a Feature has a geometry member");
      if (!f.contains("properties") || !(f["properties"].is_object() || f["properties"].is_null()))
        fail(w, "a Feature has a properties member (object or null)");
      if (f.contains("crs")) fail(w + "/crs", "RFC 7946 removed the crs member");
      if (f.contains("geometry")) geometry(f["geometry"], w + "/geometry");
      const json properties = f.contains("properties") ? f["properties"] : json();
      if (properties.is_object() && properties.contains("kind")) ++kinds[properties["kind"].get<std::string>()];
    }
  }
};

// ---- IMC (field names and types of IMC.xml) -------------------------------------------------------------------

enum class T { Text, Fp, U8, U8Enum, U8Bits, U16, Message, MessageList };
using Schema = std::map<std::string, std::map<std::string, T>>;

const Schema& imc_schema() {
  static const Schema s = {
      {"PlanSpecification",
       {{"plan_id", T::Text}, {"description", T::Text}, {"vnamespace", T::Text}, {"variables", T::MessageList},
        {"start_man_id", T::Text}, {"maneuvers", T::MessageList}, {"transitions", T::MessageList},
        {"start_actions", T::MessageList}, {"end_actions", T::MessageList}}},
      {"PlanManeuver",
       {{"maneuver_id", T::Text}, {"data", T::Message}, {"start_actions", T::MessageList}, {"end_actions", T::MessageList}}},
      {"PlanTransition",
       {{"source_man", T::Text}, {"dest_man", T::Text}, {"conditions", T::Text}, {"actions", T::MessageList}}},
      {"FollowPath",
       {{"timeout", T::U16}, {"lat", T::Fp}, {"lon", T::Fp}, {"z", T::Fp}, {"z_units", T::U8Enum}, {"speed", T::Fp},
        {"speed_units", T::U8Enum}, {"points", T::MessageList}, {"custom", T::Text}}},
      {"PathPoint", {{"x", T::Fp}, {"y", T::Fp}, {"z", T::Fp}}},
      {"PopUp",
       {{"timeout", T::U16}, {"lat", T::Fp}, {"lon", T::Fp}, {"z", T::Fp}, {"z_units", T::U8Enum}, {"speed", T::Fp},
        {"speed_units", T::U8Enum}, {"duration", T::U16}, {"radius", T::Fp}, {"flags", T::U8Bits}, {"custom", T::Text}}},
      {"Goto",
       {{"timeout", T::U16}, {"lat", T::Fp}, {"lon", T::Fp}, {"z", T::Fp}, {"z_units", T::U8Enum}, {"speed", T::Fp},
        {"speed_units", T::U8Enum}, {"roll", T::Fp}, {"pitch", T::Fp}, {"yaw", T::Fp}, {"custom", T::Text}}},
      {"Map", {{"id", T::Text}, {"features", T::MessageList}}},
      {"MapFeature",
       {{"id", T::Text}, {"feature_type", T::U8Enum}, {"rgb_red", T::U8}, {"rgb_green", T::U8}, {"rgb_blue", T::U8},
        {"feature", T::MessageList}}},
      {"MapPoint", {{"lat", T::Fp}, {"lon", T::Fp}, {"alt", T::Fp}}},
  };
  return s;
}

struct ImcCheck {
  std::vector<std::string> errors;
  std::map<std::string, int> messages;
  void fail(const std::string& where, const std::string& what) { errors.push_back(where + ": " + what); }

  void message(const json& m, const std::string& where) {
    if (!m.is_object() || !m.contains("abbrev") || !m["abbrev"].is_string()) return fail(where, "a message with abbrev");
    const std::string abbrev = m["abbrev"];
    const auto it = imc_schema().find(abbrev);
    if (it == imc_schema().end()) return fail(where, "unexpected message " + abbrev);
    ++messages[abbrev];
    for (const auto& [key, value] : m.items()) {
      if (key != "abbrev" && !it->second.contains(key)) fail(where + "/" + key, "not a field of " + abbrev);
    }
    for (const auto& [field, type] : it->second) {
      const std::string w = where + "/" + field;
      if (!m.contains(field)) {
        fail(w, "missing field of " + abbrev);
        continue;
      }
      const json& v = m[field];
      switch (type) {
        case T::Text:
          if (!v.is_string()) fail(w, "plaintext");
          break;
        case T::Fp:
          if (!v.is_number() || !std::isfinite(v.get<double>())) fail(w, "a finite number");
          break;
        case T::U16:
          if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 65535) fail(w, "uint16_t");
          break;
        case T::U8:
          if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 255) fail(w, "uint8_t");
          break;
        case T::U8Enum: {
          static const std::set<std::string> names = {
              "NONE",       "DEPTH",       "ALTITUDE", "HEIGHT",      "METERS_PS", "RPM",     "PERCENTAGE", "POI",
              "FILLEDPOLY", "CONTOUREDPOLY", "LINE",   "TRANSPONDER", "STARTLOC",  "HOMEREF"};
          if (!(v.is_string() && names.contains(v.get<std::string>())) && !v.is_number_unsigned()) fail(w, "an enum value");
          break;
        }
        case T::U8Bits:
          if (!v.is_string() && !v.is_number_unsigned()) fail(w, "a bitfield");
          break;
        case T::Message: message(v, w); break;
        case T::MessageList:
          if (!v.is_array()) {
            fail(w, "a message list");
            break;
          }
          for (std::size_t i = 0; i < v.size(); ++i) message(v[i], w + "/" + std::to_string(i));
          break;
      }
    }
    if (m.contains("lat") && m["lat"].is_number() && std::abs(m["lat"].get<double>()) > std::numbers::pi / 2)
      fail(where + "/lat", "radians within [-pi/2, pi/2]");
    if (m.contains("lon") && m["lon"].is_number() && std::abs(m["lon"].get<double>()) > std::numbers::pi)
      fail(where + "/lon", "radians within [-pi, pi]");
  }
};

}  // namespace

TEST_CASE("path.geojson of a georeferenced local mission is RFC 7946: [lon, lat] near the origin, CCW rings, no crs") {
  const generator::Mission m = mission("from_docs.json");
  REQUIRE(m.origin.has_value());
  const SystemResult& r = planned_from_docs();
  REQUIRE(r.final.has_value());
  const json d = json::parse(generator::to_geojson(m, r.final->layout, &r.final->path));
  GeoCheck check;
  check.collection(d);
  CHECK(check.errors.empty());
  for (const auto& e : check.errors) MESSAGE(e);
  CHECK(check.kinds["survey_area"] == 1);
  CHECK(check.kinds["path"] == 1);
  CHECK(check.kinds["communication_area"] == 1);
  CHECK(check.kinds["leg"] == static_cast<int>(r.final->layout.legs.size()));
  CHECK(check.polygons == 3);  // area, bounding rectangle, communication area
  // [lon, lat] order: the first vertex of the area is the mission's (0, 0), the origin itself.
  const json& first = d["features"][0]["geometry"]["coordinates"][0][0];
  CHECK(first[0].get<double>() == doctest::Approx(m.origin->lon_deg).epsilon(1e-7));
  CHECK(first[1].get<double>() == doctest::Approx(m.origin->lat_deg).epsilon(1e-7));
  // The path: altitude = -depth as the third coordinate, within the survey depth.
  const json& path = d["features"].back();
  REQUIRE(path["properties"]["kind"] == "path");
  for (const json& p : path["geometry"]["coordinates"]) {
    REQUIRE(p.size() == 3);
    CHECK(p[2].get<double>() <= 0.0);
    CHECK(p[2].get<double>() >= -m.depth_m - 1e-9);
  }
}

TEST_CASE("path.geojson of a local mission without origin: the same structure, metres flagged as not WGS84") {
  const generator::Mission m = mission("revisit_near_gps40.json");
  REQUIRE_FALSE(m.origin.has_value());
  SystemOptions o;
  o.time_limit_s = 1.0;
  const SystemResult r = plan_mission(m, o);
  REQUIRE(r.final.has_value());
  const json d = json::parse(generator::to_geojson(m, r.final->layout, &r.final->path));
  GeoCheck check;
  check.lonlat = false;
  check.collection(d);
  CHECK(check.errors.empty());
  for (const auto& e : check.errors) MESSAGE(e);
  CHECK(d.contains("auvplan:coordinates"));
  CHECK(check.kinds["revisit_area"] == 1);
  CHECK(check.kinds["contact"] == 2);
  CHECK(check.polygons == 3);  // area, bounding rectangle, revisit area
}

TEST_CASE("the structure check rejects what RFC 7946 forbids") {
  GeoCheck check;
  check.collection(json::parse(R"({"type": "FeatureCollection", "crs": {}, "features": [
      {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [0, 1], [1, 1], [0, 0]]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [200, 10]}}]})"));
  // crs, missing properties, a clockwise exterior ring, a longitude out of range.
  CHECK(check.errors.size() == 4);
}

TEST_CASE("the vehicle plan is an IMC PlanSpecification: IMC.xml field names and types, radians, chained maneuvers") {
  const generator::Mission m = mission("from_docs.json");
  const SystemResult& r = planned_from_docs();
  REQUIRE(r.final.has_value());
  const json plan = json::parse(generator::to_imc_plan(m, r.final->path, m.name));
  ImcCheck check;
  check.message(plan, "");
  CHECK(check.errors.empty());
  for (const auto& e : check.errors) MESSAGE(e);
  REQUIRE(plan["abbrev"] == "PlanSpecification");
  CHECK(plan["plan_id"] == "harbour_approach");
  const json& maneuvers = plan["maneuvers"];
  REQUIRE(maneuvers.size() >= 2);
  CHECK(plan["start_man_id"] == maneuvers[0]["maneuver_id"]);
  // One FollowPath per plan step run, one PopUp per GPS fix; the chain visits every maneuver once, in order.
  CHECK(check.messages["PopUp"] == count(r.plan).gps_fixes);
  CHECK(check.messages["PlanTransition"] == static_cast<int>(maneuvers.size()) - 1);
  std::set<std::string> ids;
  for (const json& pm : maneuvers) ids.insert(pm["maneuver_id"].get<std::string>());
  CHECK(ids.size() == maneuvers.size());
  for (std::size_t i = 0; i + 1 < maneuvers.size(); ++i) {
    CHECK(plan["transitions"][i]["source_man"] == maneuvers[i]["maneuver_id"]);
    CHECK(plan["transitions"][i]["dest_man"] == maneuvers[i + 1]["maneuver_id"]);
  }
  // lat/lon in radians at the mission's place (within a kilometre of the origin).
  const double lat0 = m.origin->lat_deg * std::numbers::pi / 180.0, lon0 = m.origin->lon_deg * std::numbers::pi / 180.0;
  for (const json& pm : maneuvers) {
    CHECK(std::abs(pm["data"]["lat"].get<double>() - lat0) < 1e-3 / 6.371);
    CHECK(std::abs(pm["data"]["lon"].get<double>() - lon0) < 1e-3 / 6.371 / std::cos(lat0));
  }
}

TEST_CASE("the console's map is an IMC Map: IMC.xml field names and types, radians, the area and the start") {
  const generator::Mission m = mission("from_docs.json");
  const SystemResult& r = planned_from_docs();
  REQUIRE(r.final.has_value());
  const json map = imc::to_json(generator::imc_map(m, r.final->layout, m.name));
  ImcCheck check;
  check.message(map, "");
  CHECK(check.errors.empty());
  for (const auto& e : check.errors) MESSAGE(e);
  CHECK(check.messages["Map"] == 1);
  CHECK(check.messages["MapFeature"] == 2);  // the area and the start (no holes, zones or cells)
  CHECK(map["features"][0]["feature"].size() == m.area.size());
  CHECK(map["features"][1]["feature_type"] == "STARTLOC");
}

TEST_CASE("the IMC check rejects a wrong field name, a missing field and a timeout beyond uint16_t") {
  ImcCheck check;
  check.message(json::parse(R"({"abbrev": "PlanSpecification", "plan_id": "p", "description": "", "vnamespace": "",
      "variables": [], "start_man_id": "1", "transitions": [], "start_actions": [], "end_actions": [],
      "maneuvers": [{"abbrev": "PlanManeuver", "maneuver_id": "1", "start_actions": [], "end_actions": [],
        "data": {"abbrev": "Goto", "timeout": 70000, "lat": 0.5, "lon": 0.1, "z": 2, "z_units": "DEPTH",
                 "speed": 1, "speed_units": "METERS_PS", "roll": -1, "pitch": -1, "yaw": -1}}],
      "start_maneuver": "1"})"),
                "");
  // start_maneuver is not a field, Goto misses custom, timeout overflows.
  CHECK(check.errors.size() == 3);
}

TEST_CASE("a local mission without an origin has no vehicle plan: the IMC writer refuses it") {
  const generator::Mission m = mission("thesis_nofix.json");
  CHECK_FALSE(m.origin.has_value());
  CHECK_THROWS(generator::to_imc_plan(m, generator::Path{}, "p"));
}

TEST_CASE("IPC plan text: one line per step, times from the validator's states, durations summing to the metric") {
  const SystemResult& r = planned_from_docs();
  REQUIRE(r.final.has_value());
  const std::string text = ipc_plan_text(*r.final);
  int lines = 0;
  double last_end = 0.0;
  std::size_t at = text.find('\n') + 1;  // after the comment line
  while (at < text.size()) {
    const std::size_t eol = text.find('\n', at);
    const std::string line = text.substr(at, eol - at);
    double t = 0.0, dur = 0.0;
    const std::size_t open = line.rfind('[');
    REQUIRE(open != std::string::npos);
    t = std::stod(line.substr(0, line.find(':')));
    dur = std::stod(line.substr(open + 1));
    // Start and duration are each printed to 3 decimals: the next start is the sum within three half-units.
    CHECK(std::abs(t - last_end) <= 0.0015 + 1e-9);
    last_end = t + dur;
    ++lines;
    at = eol + 1;
  }
  CHECK(lines == static_cast<int>(r.final->steps.size()));
  CHECK(last_end == doctest::Approx(*operation_time_s(*r.final)).epsilon(1e-5));
  // The times come from the validator's states as it replayed them; it kept only the first and the last.
  CHECK(r.final->step_end_times_s.size() == r.final->steps.size() + 1);
  CHECK(r.final->step_end_times_s.front() == 0.0);
  CHECK(r.final->validation->trace.size() == 2);
}

TEST_CASE("summary: counts per action name, legs, validity") {
  const SystemResult& r = planned_from_docs();
  const json s = summary_json(r);
  CHECK(s["status"] == "planned");
  CHECK(s["valid"] == true);
  CHECK(s["legs"] == count(r.plan).legs);
  int steps = 0;
  for (const auto& [name, n] : s["actions"].items()) steps += n.get<int>();
  CHECK(steps == static_cast<int>(r.final->steps.size()));
  CHECK(s["actions"]["survey"] == count(r.plan).legs);
}
