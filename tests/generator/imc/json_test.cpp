#include "generator/imc/json.hpp"

#include <doctest/doctest.h>

#include "sample_messages.hpp"

namespace auvplan::imc {
namespace {

TEST_CASE("the JSON form: abbrev, IMC field names, enumerations by name, floats at float precision") {
  const nlohmann::json j = to_json(testing::sample_follow_path());
  CHECK(j["abbrev"] == "FollowPath");
  CHECK(j["timeout"] == 1260);
  CHECK(j["lat"].get<double>() == 41.185 * testing::kRad);  // fp64_t: exact
  CHECK(j["z_units"] == "DEPTH");
  CHECK(j["speed_units"] == "METERS_PS");
  CHECK(j["speed"].dump() == "1.5");
  CHECK(j["points"].size() == 3);
  CHECK(j["points"][1]["abbrev"] == "PathPoint");
  CHECK(j["points"][1]["x"].dump() == "120.25");
  CHECK(j["points"][2]["z"].dump() == "-2.5");
  CHECK(j["custom"] == "");
  CHECK(j.size() == 10);  // abbrev and the nine fields
  PathPoint tenth{0.1f, 0.0f, 0.0f};
  CHECK(to_json(tenth)["x"].dump() == "0.1");  // not 0.10000000149011612
}

TEST_CASE("the JSON form of nested messages, bitfields and values outside IMC's tables") {
  PlanControl pc;
  pc.flags = PlanControlFlags::Calibrate | PlanControlFlags::IgnoreErrors;
  CHECK(to_json(pc)["arg"].is_null());
  CHECK(to_json(pc)["flags"] == "FLG_CALIBRATE|FLG_IGNORE_ERRORS");
  pc.arg = Message(testing::sample_plan());
  const nlohmann::json j = to_json(pc);
  CHECK(j["type"] == "REQUEST");
  CHECK(j["arg"]["abbrev"] == "PlanSpecification");
  CHECK(j["arg"]["maneuvers"][1]["data"]["flags"] == "FLG_WAIT_AT_SURFACE");
  CHECK(j["arg"]["maneuvers"][1]["start_actions"][0]["abbrev"] == "SetEntityParameters");
  CHECK(j["arg"]["maneuvers"][1]["start_actions"][0]["params"][0]["value"] == "false");
  CHECK(j["arg"]["transitions"][0]["conditions"] == "ManeuverIsDone");
  PopUp odd;
  odd.z_units = static_cast<ZUnits>(9);
  odd.flags = static_cast<PopUpFlags>(0x0A);
  CHECK(to_json(odd)["z_units"] == 9);
  CHECK(to_json(odd)["flags"] == "FLG_WAIT_AT_SURFACE|8");
  CHECK(to_json(PopUp{})["flags"] == "");
}

}  // namespace
}  // namespace auvplan::imc
