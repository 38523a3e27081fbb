#pragma once
// One message of every kind the codec knows, with values as a survey near DUNE's simulated home (Porto, 41.1850 N
// 8.7062 W) would have them. Shared by the codec and JSON tests.
#include <numbers>
#include <utility>
#include <vector>

#include "generator/imc/message.hpp"

namespace auvplan::imc::testing {

inline constexpr double kRad = std::numbers::pi / 180.0;

inline FollowPath sample_follow_path() {
  FollowPath f;
  f.timeout = 1260;
  f.lat = 41.185 * kRad;
  f.lon = -8.7062 * kRad;
  f.z = 10.0f;
  f.z_units = ZUnits::Depth;
  f.speed = 1.5f;
  f.speed_units = SpeedUnits::MetersPerSecond;
  f.points = {{0.0f, 0.0f, 0.0f}, {120.25f, 0.0f, 0.0f}, {120.25f, 60.0f, -2.5f}};
  return f;
}

inline PopUp sample_popup() {
  PopUp p;
  p.timeout = 360;
  p.lat = 41.186 * kRad;
  p.lon = -8.705 * kRad;
  p.z = 10.0f;
  p.z_units = ZUnits::Depth;
  p.speed = 2.0f;
  p.duration = 40;
  p.radius = 10.0f;
  p.flags = PopUpFlags::WaitAtSurface;
  return p;
}

inline PlanSpecification sample_plan() {
  PlanSpecification s;
  s.plan_id = "harbour_approach";
  s.description = "auvplan: harbour_approach";
  s.variables = {{"depth_limit", "50", VariableType::Number, VariableAccess::Input}};
  s.start_man_id = "1";
  s.maneuvers.push_back({"1", Message(sample_follow_path()), {}, {}});
  PlanManeuver popup{"2", Message(sample_popup()), {}, {}};
  popup.start_actions.push_back(SetEntityParameters{"Sidescan", {{"Active", "false"}}});
  popup.end_actions.push_back(SetEntityParameters{"Sidescan", {{"Active", "true"}, {"Range", "50"}}});
  s.maneuvers.push_back(popup);
  s.transitions.push_back({"1", "2", "ManeuverIsDone", {}});
  return s;
}

// A map: a zone as a filled polygon and the start.
inline Map sample_map() {
  MapFeature zone{"no_go_wreck", MapFeatureType::FilledPolygon, 220, 0, 0, {}};
  for (const auto& [lat, lon] : {std::pair{41.1850, -8.7062}, {41.1852, -8.7062}, {41.1852, -8.7059}})
    zone.feature.push_back(MapPoint{lat * kRad, lon * kRad, 0.0f});
  MapFeature start{"start", MapFeatureType::StartLocation, 0, 0, 0, {MapPoint{41.1849 * kRad, -8.7063 * kRad, 0.0f}}};
  return Map{"harbour_approach", {zone, start}};
}

inline std::vector<Message> sample_messages() {
  Goto go;
  go.timeout = 600;
  go.lat = 41.1852 * kRad;
  go.lon = -8.7061 * kRad;
  go.z = 2.0f;
  go.z_units = ZUnits::Depth;
  go.speed = 1.2f;
  go.roll = go.pitch = go.yaw = -1.0;
  go.custom = "key=value";
  Loiter loiter;
  loiter.timeout = 1000;
  loiter.lat = 41.185 * kRad;
  loiter.lon = -8.7062 * kRad;
  loiter.z_units = ZUnits::Depth;
  loiter.duration = 300;
  loiter.speed = 1.0f;
  loiter.type = LoiterType::Circular;
  loiter.radius = 20.0f;
  loiter.length = 1.0f;
  loiter.bearing = 0.5;
  loiter.direction = LoiterDirection::Clockwise;
  StationKeeping keep;
  keep.lat = 41.185 * kRad;
  keep.lon = -8.7062 * kRad;
  keep.z_units = ZUnits::Depth;
  keep.radius = 15.0f;
  keep.duration = 120;
  keep.speed = 1.0f;
  PlanControl start;
  start.type = PlanControlType::Request;
  start.op = PlanControlOp::Start;
  start.request_id = 7;
  start.plan_id = "harbour_approach";
  start.flags = PlanControlFlags::IgnoreErrors;
  start.arg = Message(sample_plan());
  PlanControlState state;
  state.state = PlanState::Executing;
  state.plan_id = "harbour_approach";
  state.plan_eta = 1520;
  state.plan_progress = 12.5f;
  state.man_id = "1";
  state.man_type = FollowPath::kId;
  state.man_eta = 130;
  state.last_outcome = PlanOutcome::Success;
  Announce announce{
      "auvplan", SystemType::Ccu, 0xFFFF, 41.185 * kRad, -8.7062 * kRad, 0.0f, "imc+udp://127.0.0.1:6030/"};
  EstimatedState es;
  es.lat = 41.185 * kRad;
  es.lon = -8.7062 * kRad;
  es.x = 12.5f;
  es.y = -3.25f;
  es.z = 10.0f;
  es.psi = 1.5f;
  es.u = 1.5f;
  es.vx = 0.1f;
  es.vy = 1.49f;
  es.depth = 10.0f;
  es.alt = -1.0f;
  return {Heartbeat{},
          announce,
          es,
          go,
          sample_popup(),
          loiter,
          sample_follow_path(),
          PathPoint{1.0f, -2.0f, 0.5f},
          keep,
          sample_plan(),
          sample_plan().maneuvers[1],
          sample_plan().transitions[0],
          start,
          state,
          PlanStatistics{"harbour_approach", StatisticsType::PrePlan, PlanProperties::Basic, "Total=1520;1=1380",
                         "Total=2130", "", "Total=12.5"},
          PlanVariable{"n", "1", VariableType::Number, VariableAccess::Local},
          EntityParameter{"Active", "true"},
          SetEntityParameters{"Sidescan", {{"Active", "true"}}},
          sample_map(),
          sample_map().features[0],
          MapPoint{41.185 * kRad, -8.7062 * kRad, -2.5f}};
}

}  // namespace auvplan::imc::testing
