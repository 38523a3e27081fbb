// Mission keys of issue 16: holes, no-go zones and several survey areas, and their errors.
#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

using nlohmann::json;

TEST_CASE("a mission without the new keys reads one area without holes or no-go zones") {
  const Mission m = parse_mission(testing::box_mission().dump(), "m.json");
  REQUIRE(m.areas.size() == 1);
  CHECK(m.areas[0].outline == m.area);
  CHECK(m.areas[0].holes.empty());
  CHECK(m.no_go.empty());
}

TEST_CASE("holes and no-go zones are read with their defaults") {
  json j = testing::box_mission();
  j["area"]["holes"] = {{{100, 100}, {150, 100}, {150, 150}, {100, 150}}};
  j["no_go"] = {{{"polygon", {{200, 200}, {250, 200}, {250, 250}}}, {"clearance_m", 15}},
                {{"name", "pier"}, {"polygon", {{210, 210}, {400, 210}, {400, 260}, {210, 260}}}}};  // overlaps zone 0
  const Mission m = parse_mission(j.dump(), "m.json");
  REQUIRE(m.areas[0].holes.size() == 1);
  CHECK(m.areas[0].holes[0][2] == Point2{150, 150});
  REQUIRE(m.no_go.size() == 2);
  CHECK(m.no_go[0].name == "no_go0");
  CHECK(m.no_go[0].clearance_m == 15.0);
  CHECK(m.no_go[1].name == "pier");
  CHECK(m.no_go[1].clearance_m == 0.0);
}

TEST_CASE("an area narrower than one sonar swath is read: one leg covers it") {
  json j = testing::box_mission();
  j["areas"] = {j["area"], {{"polygon", {{500, 0}, {560, 0}, {560, 300}, {500, 300}}}, {"depth_m", 10}}};
  j.erase("area");
  const Mission m = parse_mission(j.dump(), "m.json");
  REQUIRE(m.areas.size() == 2);
  CHECK(m.areas[1].outline[1] == Point2{560, 0});
}

TEST_CASE("several survey areas are read in order at one depth") {
  json j = testing::box_mission();
  j["areas"] = {j["area"], {{"polygon", {{500, 0}, {800, 0}, {800, 300}, {500, 300}}}, {"depth_m", 10}}};
  j.erase("area");
  const Mission m = parse_mission(j.dump(), "m.json");
  REQUIRE(m.areas.size() == 2);
  CHECK(m.area == m.areas[0].outline);
  CHECK(m.areas[1].outline[1] == Point2{800, 0});
  CHECK(m.depth_m == 10.0);
}

TEST_CASE("bad areas, holes and no-go zones are rejected naming the JSON pointer") {
  json j = testing::box_mission();
  SUBCASE("a self-intersecting hole") {
    j["area"]["holes"] = {{{100, 100}, {150, 150}, {150, 100}, {100, 150}}};
    CHECK(testing::mission_error(j).find(
              "m.json: /area/holes/0: expected a simple polygon, but edges 0 and 2 intersect") == 0);
  }
  SUBCASE("a hole outside its area") {
    j["area"]["holes"] = {{{100, 100}, {150, 100}, {150, 150}, {100, 150}}, {{250, 100}, {350, 100}, {350, 150}}};
    CHECK(testing::mission_error(j) ==
          "m.json: /area/holes/1: expected a hole strictly inside its area's polygon (/area/polygon), not touching or "
          "crossing its boundary");
  }
  SUBCASE("a self-intersecting no-go zone") {
    j["no_go"] = {{{"polygon", {{0, 0}, {10, 10}, {10, 0}, {0, 10}}}}};
    CHECK(testing::mission_error(j).find("m.json: /no_go/0/polygon: expected a simple polygon") == 0);
  }
  SUBCASE("a start inside a no-go zone") {
    j["no_go"] = {{{"polygon", {{0, -100}, {100, -100}, {100, -20}, {0, -20}}}}};
    CHECK(testing::mission_error(j) ==
          "m.json: /start/position: expected a start outside no-go zone /no_go/0 (no_go0) and its clearance of 0 m, "
          "but it is inside it");
  }
  SUBCASE("a start within a no-go zone's clearance") {
    j["no_go"] = {{{"name", "wreck"}, {"polygon", {{40, -60}, {60, -60}, {60, -40}}}, {"clearance_m", 5}},
                  {{"name", "cable"}, {"polygon", {{-100, -60}, {20, -60}, {20, -40}}}, {"clearance_m", 20}}};
    CHECK(testing::mission_error(j) ==
          "m.json: /start/position: expected a start outside no-go zone /no_go/1 (cable) and its clearance of 20 m, "
          "but it is 10.000000 m from it");
  }
  SUBCASE("a negative clearance") {
    j["no_go"] = {{{"polygon", {{200, 200}, {250, 200}, {250, 250}}}, {"clearance_m", -1}}};
    CHECK(testing::mission_error(j) == "m.json: /no_go/0/clearance_m: expected a number >= 0, got number -1");
  }
  SUBCASE("area and areas together") {
    j["areas"] = json::array({j["area"]});
    CHECK(testing::mission_error(j) ==
          "m.json: /areas: expected either area (one survey area) or areas (several), not both");
  }
  SUBCASE("areas at different depths") {
    j["areas"] = {j["area"], {{"polygon", {{500, 0}, {800, 0}, {800, 300}, {500, 300}}}, {"depth_m", 20}}};
    j.erase("area");
    CHECK(testing::mission_error(j).find("m.json: /areas/1/depth_m: expected the depth of /areas/0") == 0);
  }
  SUBCASE("an empty areas list") {
    j["areas"] = json::array();
    j.erase("area");
    CHECK(testing::mission_error(j) == "m.json: /areas: expected an array of at least one area, got an array");
  }
}

}  // namespace
}  // namespace auvplan::generator
