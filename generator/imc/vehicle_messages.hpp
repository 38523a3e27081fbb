#pragma once
// The vehicle messages auvplan reads or sends besides plans (IMC 5.4, ids and fields in wire order from IMC.xml
// 5.4.31, transcribed by hand). See maneuvers.hpp for visit_fields.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "generator/imc/enums.hpp"

namespace auvplan::imc {

// Heartbeat (150): no fields.
struct Heartbeat {
  static constexpr std::uint16_t kId = 150;
  static constexpr std::string_view kName = "Heartbeat";
  static void visit_fields(auto&, auto&&) {}
  bool operator==(const Heartbeat&) const = default;
};

// Announce (151): a system's name, type, position and services ("imc+udp://HOST:PORT/;...").
struct Announce {
  static constexpr std::uint16_t kId = 151;
  static constexpr std::string_view kName = "Announce";
  std::string sys_name;
  SystemType sys_type = SystemType::Ccu;
  std::uint16_t owner = 0;
  double lat = 0.0, lon = 0.0;  // rad
  float height = 0.0f;          // m
  std::string services;
  static void visit_fields(auto& m, auto&& f) {
    f("sys_name", m.sys_name);
    f("sys_type", m.sys_type);
    f("owner", m.owner);
    f("lat", m.lat);
    f("lon", m.lon);
    f("height", m.height);
    f("services", m.services);
  }
  bool operator==(const Announce&) const = default;
};

// EstimatedState (350): the navigation estimate; the position is lat/lon/height (rad, rad, m) displaced by x north,
// y east, z down (m); depth and altitude (m; -1 when unknown).
struct EstimatedState {
  static constexpr std::uint16_t kId = 350;
  static constexpr std::string_view kName = "EstimatedState";
  double lat = 0.0, lon = 0.0;                 // rad
  float height = 0.0f;                         // m
  float x = 0.0f, y = 0.0f, z = 0.0f;          // m
  float phi = 0.0f, theta = 0.0f, psi = 0.0f;  // rad
  float u = 0.0f, v = 0.0f, w = 0.0f;          // m/s, body frame
  float vx = 0.0f, vy = 0.0f, vz = 0.0f;       // m/s, north-east-down
  float p = 0.0f, q = 0.0f, r = 0.0f;          // rad/s
  float depth = 0.0f, alt = 0.0f;              // m
  static void visit_fields(auto& m, auto&& f) {
    f("lat", m.lat);
    f("lon", m.lon);
    f("height", m.height);
    f("x", m.x);
    f("y", m.y);
    f("z", m.z);
    f("phi", m.phi);
    f("theta", m.theta);
    f("psi", m.psi);
    f("u", m.u);
    f("v", m.v);
    f("w", m.w);
    f("vx", m.vx);
    f("vy", m.vy);
    f("vz", m.vz);
    f("p", m.p);
    f("q", m.q);
    f("r", m.r);
    f("depth", m.depth);
    f("alt", m.alt);
  }
  bool operator==(const EstimatedState&) const = default;
};

// EntityParameter (801): one parameter of an entity, as text.
struct EntityParameter {
  static constexpr std::uint16_t kId = 801;
  static constexpr std::string_view kName = "EntityParameter";
  std::string name, value;
  static void visit_fields(auto& m, auto&& f) {
    f("name", m.name);
    f("value", m.value);
  }
  bool operator==(const EntityParameter&) const = default;
};

// SetEntityParameters (804): parameters of the entity named (e.g. a sidescan's "Active" = "true").
struct SetEntityParameters {
  static constexpr std::uint16_t kId = 804;
  static constexpr std::string_view kName = "SetEntityParameters";
  std::string name;
  std::vector<EntityParameter> params;
  static void visit_fields(auto& m, auto&& f) {
    f("name", m.name);
    f("params", m.params);
  }
  bool operator==(const SetEntityParameters&) const = default;
};

}  // namespace auvplan::imc
