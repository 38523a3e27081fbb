#pragma once
// One IMC message of the kinds auvplan knows (a value type). kind<T>() and id/name give its identity.
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "generator/imc/maneuvers.hpp"
#include "generator/imc/map_messages.hpp"
#include "generator/imc/plan_messages.hpp"
#include "generator/imc/vehicle_messages.hpp"

namespace auvplan::imc {

using MessageVariant =
    std::variant<Heartbeat, Announce, EstimatedState, Goto, PopUp, Loiter, FollowPath, PathPoint, StationKeeping,
                 PlanSpecification, PlanManeuver, PlanTransition, PlanControl, PlanControlState, PlanStatistics,
                 PlanVariable, EntityParameter, SetEntityParameters, Map, MapFeature, MapPoint>;

struct Message {
  MessageVariant value;

  Message() = default;
  template <class T>
  requires std::is_constructible_v<MessageVariant, T&&> &&
      (!std::is_same_v<std::remove_cvref_t<T>, Message>)Message(T&& m)
      : value(std::forward<T>(m)) {}  // NOLINT(google-explicit-constructor)

  std::uint16_t id() const;
  std::string_view name() const;
  template <class T>
  const T* get_if() const {
    return std::get_if<T>(&value);
  }
  bool operator==(const Message&) const;
};

// The name of a known message id ("FollowPath"), or an empty view for an id auvplan does not know.
std::string_view message_name(std::uint16_t id);

}  // namespace auvplan::imc
