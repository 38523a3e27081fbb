#pragma once
// The maneuver messages auvplan writes or may write, with their IMC 5.4 ids and fields in wire order (IMC.xml
// 5.4.31, transcribed by hand). Units as IMC defines them: lat/lon in radians (WGS84), z in metres with its
// z_units reference, speed with speed_units, times in seconds. fp32_t fields are float, fp64_t double.
// visit_fields(message, f) calls f(name, field) for every field in wire order: the one table the codec and the JSON
// writer share.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "generator/imc/enums.hpp"

namespace auvplan::imc {

// PathPoint (458): a point of a FollowPath, metres from the maneuver's lat/lon (x north, y east) and z (added).
struct PathPoint {
  static constexpr std::uint16_t kId = 458;
  static constexpr std::string_view kName = "PathPoint";
  float x = 0.0f, y = 0.0f, z = 0.0f;
  static void visit_fields(auto& m, auto&& f) {
    f("x", m.x);
    f("y", m.y);
    f("z", m.z);
  }
  bool operator==(const PathPoint&) const = default;
};

// FollowPath (457).
struct FollowPath {
  static constexpr std::uint16_t kId = 457;
  static constexpr std::string_view kName = "FollowPath";
  std::uint16_t timeout = 0;    // s
  double lat = 0.0, lon = 0.0;  // rad
  float z = 0.0f;               // m
  ZUnits z_units = ZUnits::None;
  float speed = 0.0f;
  SpeedUnits speed_units = SpeedUnits::MetersPerSecond;
  std::vector<PathPoint> points;
  std::string custom;  // TupleList
  static void visit_fields(auto& m, auto&& f) {
    f("timeout", m.timeout);
    f("lat", m.lat);
    f("lon", m.lon);
    f("z", m.z);
    f("z_units", m.z_units);
    f("speed", m.speed);
    f("speed_units", m.speed_units);
    f("points", m.points);
    f("custom", m.custom);
  }
  bool operator==(const FollowPath&) const = default;
};

// Goto (450).
struct Goto {
  static constexpr std::uint16_t kId = 450;
  static constexpr std::string_view kName = "Goto";
  std::uint16_t timeout = 0;    // s
  double lat = 0.0, lon = 0.0;  // rad
  float z = 0.0f;               // m
  ZUnits z_units = ZUnits::None;
  float speed = 0.0f;
  SpeedUnits speed_units = SpeedUnits::MetersPerSecond;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // rad; -1 for "not imposed"
  std::string custom;
  static void visit_fields(auto& m, auto&& f) {
    f("timeout", m.timeout);
    f("lat", m.lat);
    f("lon", m.lon);
    f("z", m.z);
    f("z_units", m.z_units);
    f("speed", m.speed);
    f("speed_units", m.speed_units);
    f("roll", m.roll);
    f("pitch", m.pitch);
    f("yaw", m.yaw);
    f("custom", m.custom);
  }
  bool operator==(const Goto&) const = default;
};

// PopUp (451): up to the surface (at lat/lon, or where the vehicle is with CurrentPosition), duration s there.
struct PopUp {
  static constexpr std::uint16_t kId = 451;
  static constexpr std::string_view kName = "PopUp";
  std::uint16_t timeout = 0;    // s
  double lat = 0.0, lon = 0.0;  // rad
  float z = 0.0f;               // m
  ZUnits z_units = ZUnits::None;
  float speed = 0.0f;
  SpeedUnits speed_units = SpeedUnits::MetersPerSecond;
  std::uint16_t duration = 0;  // s
  float radius = 0.0f;         // m
  PopUpFlags flags = PopUpFlags::None;
  std::string custom;
  static void visit_fields(auto& m, auto&& f) {
    f("timeout", m.timeout);
    f("lat", m.lat);
    f("lon", m.lon);
    f("z", m.z);
    f("z_units", m.z_units);
    f("speed", m.speed);
    f("speed_units", m.speed_units);
    f("duration", m.duration);
    f("radius", m.radius);
    f("flags", m.flags);
    f("custom", m.custom);
  }
  bool operator==(const PopUp&) const = default;
};

// Loiter (453).
struct Loiter {
  static constexpr std::uint16_t kId = 453;
  static constexpr std::string_view kName = "Loiter";
  std::uint16_t timeout = 0;    // s
  double lat = 0.0, lon = 0.0;  // rad
  float z = 0.0f;               // m
  ZUnits z_units = ZUnits::None;
  std::uint16_t duration = 0;  // s
  float speed = 0.0f;
  SpeedUnits speed_units = SpeedUnits::MetersPerSecond;
  LoiterType type = LoiterType::Default;
  float radius = 0.0f, length = 0.0f;  // m
  double bearing = 0.0;                // rad
  LoiterDirection direction = LoiterDirection::VehicleDependent;
  std::string custom;
  static void visit_fields(auto& m, auto&& f) {
    f("timeout", m.timeout);
    f("lat", m.lat);
    f("lon", m.lon);
    f("z", m.z);
    f("z_units", m.z_units);
    f("duration", m.duration);
    f("speed", m.speed);
    f("speed_units", m.speed_units);
    f("type", m.type);
    f("radius", m.radius);
    f("length", m.length);
    f("bearing", m.bearing);
    f("direction", m.direction);
    f("custom", m.custom);
  }
  bool operator==(const Loiter&) const = default;
};

// StationKeeping (461): hold within radius of lat/lon for duration s (0: until stopped).
struct StationKeeping {
  static constexpr std::uint16_t kId = 461;
  static constexpr std::string_view kName = "StationKeeping";
  double lat = 0.0, lon = 0.0;  // rad
  float z = 0.0f;               // m
  ZUnits z_units = ZUnits::None;
  float radius = 0.0f;         // m
  std::uint16_t duration = 0;  // s
  float speed = 0.0f;
  SpeedUnits speed_units = SpeedUnits::MetersPerSecond;
  std::string custom;
  static void visit_fields(auto& m, auto&& f) {
    f("lat", m.lat);
    f("lon", m.lon);
    f("z", m.z);
    f("z_units", m.z_units);
    f("radius", m.radius);
    f("duration", m.duration);
    f("speed", m.speed);
    f("speed_units", m.speed_units);
    f("custom", m.custom);
  }
  bool operator==(const StationKeeping&) const = default;
};

}  // namespace auvplan::imc
