#pragma once
// The enumerations and bitfields of the IMC 5.4 messages auvplan uses, with their wire values (IMC.xml 5.4.31,
// written here by hand). EnumInfo<E> names the values for the JSON form: enumerations by their abbreviation
// ("DEPTH"), bitfields by prefix and abbreviation ("FLG_WAIT_AT_SURFACE"). A decoded value outside the table is
// kept as it came (every enumeration has a fixed underlying type).
#include <array>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <utility>

namespace auvplan::imc {

// ZUnits: what a maneuver's z means.
enum class ZUnits : std::uint8_t { None = 0, Depth = 1, Altitude = 2, Height = 3 };
// SpeedUnits.
enum class SpeedUnits : std::uint8_t { MetersPerSecond = 0, Rpm = 1, Percentage = 2 };
// SystemType (Announce).
enum class SystemType : std::uint8_t {
  Ccu = 0,
  HumanSensor = 1,
  Uuv = 2,
  Usv = 3,
  Uav = 4,
  Ugv = 5,
  StaticSensor = 6,
  MobileSensor = 7,
  Wsn = 8
};
// PopUp flags (bitfield, prefix FLG).
enum class PopUpFlags : std::uint8_t { None = 0, CurrentPosition = 0x01, WaitAtSurface = 0x02, StationKeep = 0x04 };
// Loiter type (prefix LT) and direction (prefix LD).
enum class LoiterType : std::uint8_t { Default = 0, Circular = 1, Racetrack = 2, Eight = 3, Hover = 4 };
enum class LoiterDirection : std::uint8_t { VehicleDependent = 0, Clockwise = 1, CounterClockwise = 2, IntoWind = 3 };
// PlanControl type and operation (prefix PC), flags (bitfield, prefix FLG).
enum class PlanControlType : std::uint8_t { Request = 0, Success = 1, Failure = 2, InProgress = 3 };
enum class PlanControlOp : std::uint8_t { Start = 0, Stop = 1, Load = 2, Get = 3 };
enum class PlanControlFlags : std::uint16_t { None = 0, Calibrate = 0x0001, IgnoreErrors = 0x0002 };
// PlanControlState state (prefix PCS) and last outcome (prefix LPO).
enum class PlanState : std::uint8_t { Blocked = 0, Ready = 1, Initializing = 2, Executing = 3 };
enum class PlanOutcome : std::uint8_t { None = 0, Success = 1, Failure = 2 };
// PlanStatistics type (prefix TP) and properties (bitfield, prefix PRP).
enum class StatisticsType : std::uint8_t { PrePlan = 0, InPlan = 1, PostPlan = 2 };
enum class PlanProperties : std::uint8_t { Basic = 0, Nonlinear = 0x01, Infinite = 0x02, Cyclical = 0x04 };
// PlanVariable type (prefix PVT) and access (prefix PVA).
enum class VariableType : std::uint8_t { Boolean = 0, Number = 1, Text = 2, Message = 3 };
enum class VariableAccess : std::uint8_t { Input = 0, Output = 1, Local = 2 };
// MapFeature type (prefix FTYPE).
enum class MapFeatureType : std::uint8_t {
  PointOfInterest = 0,
  FilledPolygon = 1,
  ContouredPolygon = 2,
  Line = 3,
  Transponder = 4,
  StartLocation = 5,
  HomeReference = 6
};

template <class E>
struct EnumInfo;

#define AUVPLAN_IMC_ENUM(E, BITFIELD, ...)                                                            \
  template <>                                                                                         \
  struct EnumInfo<E> {                                                                                \
    static constexpr bool bitfield = BITFIELD;                                                        \
    static constexpr std::array names = std::to_array<std::pair<E, std::string_view>>({__VA_ARGS__}); \
  };

AUVPLAN_IMC_ENUM(ZUnits, false, {ZUnits::None, "NONE"}, {ZUnits::Depth, "DEPTH"}, {ZUnits::Altitude, "ALTITUDE"},
                 {ZUnits::Height, "HEIGHT"})
AUVPLAN_IMC_ENUM(SpeedUnits, false, {SpeedUnits::MetersPerSecond, "METERS_PS"}, {SpeedUnits::Rpm, "RPM"},
                 {SpeedUnits::Percentage, "PERCENTAGE"})
AUVPLAN_IMC_ENUM(SystemType, false, {SystemType::Ccu, "CCU"}, {SystemType::HumanSensor, "HUMANSENSOR"},
                 {SystemType::Uuv, "UUV"}, {SystemType::Usv, "USV"}, {SystemType::Uav, "UAV"}, {SystemType::Ugv, "UGV"},
                 {SystemType::StaticSensor, "STATICSENSOR"}, {SystemType::MobileSensor, "MOBILESENSOR"},
                 {SystemType::Wsn, "WSN"})
AUVPLAN_IMC_ENUM(PopUpFlags, true, {PopUpFlags::CurrentPosition, "FLG_CURR_POS"},
                 {PopUpFlags::WaitAtSurface, "FLG_WAIT_AT_SURFACE"}, {PopUpFlags::StationKeep, "FLG_STATION_KEEP"})
AUVPLAN_IMC_ENUM(LoiterType, false, {LoiterType::Default, "DEFAULT"}, {LoiterType::Circular, "CIRCULAR"},
                 {LoiterType::Racetrack, "RACETRACK"}, {LoiterType::Eight, "EIGHT"}, {LoiterType::Hover, "HOVER"})
AUVPLAN_IMC_ENUM(LoiterDirection, false, {LoiterDirection::VehicleDependent, "VDEP"},
                 {LoiterDirection::Clockwise, "CLOCKW"}, {LoiterDirection::CounterClockwise, "CCLOCKW"},
                 {LoiterDirection::IntoWind, "IWINDCURR"})
AUVPLAN_IMC_ENUM(PlanControlType, false, {PlanControlType::Request, "REQUEST"}, {PlanControlType::Success, "SUCCESS"},
                 {PlanControlType::Failure, "FAILURE"}, {PlanControlType::InProgress, "IN_PROGRESS"})
AUVPLAN_IMC_ENUM(PlanControlOp, false, {PlanControlOp::Start, "START"}, {PlanControlOp::Stop, "STOP"},
                 {PlanControlOp::Load, "LOAD"}, {PlanControlOp::Get, "GET"})
AUVPLAN_IMC_ENUM(PlanControlFlags, true, {PlanControlFlags::Calibrate, "FLG_CALIBRATE"},
                 {PlanControlFlags::IgnoreErrors, "FLG_IGNORE_ERRORS"})
AUVPLAN_IMC_ENUM(PlanState, false, {PlanState::Blocked, "BLOCKED"}, {PlanState::Ready, "READY"},
                 {PlanState::Initializing, "INITIALIZING"}, {PlanState::Executing, "EXECUTING"})
AUVPLAN_IMC_ENUM(PlanOutcome, false, {PlanOutcome::None, "NONE"}, {PlanOutcome::Success, "SUCCESS"},
                 {PlanOutcome::Failure, "FAILURE"})
AUVPLAN_IMC_ENUM(StatisticsType, false, {StatisticsType::PrePlan, "PREPLAN"}, {StatisticsType::InPlan, "INPLAN"},
                 {StatisticsType::PostPlan, "POSTPLAN"})
AUVPLAN_IMC_ENUM(PlanProperties, true, {PlanProperties::Nonlinear, "PRP_NONLINEAR"},
                 {PlanProperties::Infinite, "PRP_INFINITE"}, {PlanProperties::Cyclical, "PRP_CYCLICAL"})
AUVPLAN_IMC_ENUM(VariableType, false, {VariableType::Boolean, "BOOLEAN"}, {VariableType::Number, "NUMBER"},
                 {VariableType::Text, "TEXT"}, {VariableType::Message, "MESSAGE"})
AUVPLAN_IMC_ENUM(VariableAccess, false, {VariableAccess::Input, "INPUT"}, {VariableAccess::Output, "OUTPUT"},
                 {VariableAccess::Local, "LOCAL"})
AUVPLAN_IMC_ENUM(MapFeatureType, false, {MapFeatureType::PointOfInterest, "POI"},
                 {MapFeatureType::FilledPolygon, "FILLEDPOLY"}, {MapFeatureType::ContouredPolygon, "CONTOUREDPOLY"},
                 {MapFeatureType::Line, "LINE"}, {MapFeatureType::Transponder, "TRANSPONDER"},
                 {MapFeatureType::StartLocation, "STARTLOC"}, {MapFeatureType::HomeReference, "HOMEREF"})

#undef AUVPLAN_IMC_ENUM

// Bitfield combination: PopUpFlags::CurrentPosition | PopUpFlags::WaitAtSurface.
template <class E>
requires EnumInfo<E>::bitfield constexpr E operator|(E a, E b) {
  using U = std::underlying_type_t<E>;
  return static_cast<E>(static_cast<U>(static_cast<U>(a) | static_cast<U>(b)));
}

template <class E>
requires EnumInfo<E>::bitfield constexpr bool has_flag(E value, E flag) {
  using U = std::underlying_type_t<E>;
  return (static_cast<U>(value) & static_cast<U>(flag)) != 0;
}

}  // namespace auvplan::imc
