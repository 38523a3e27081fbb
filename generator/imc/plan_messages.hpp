#pragma once
// The plan messages (IMC 5.4 "Plan Supervision"), ids and fields in wire order from IMC.xml 5.4.31, transcribed
// by hand. A "message-list" of one named type is a std::vector of that type; an untyped list is a
// std::vector<Message>; a "message" field is an InlineMessage. See maneuvers.hpp for visit_fields.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "generator/imc/enums.hpp"
#include "generator/imc/inline_message.hpp"

namespace auvplan::imc {

// PlanVariable (561).
struct PlanVariable {
  static constexpr std::uint16_t kId = 561;
  static constexpr std::string_view kName = "PlanVariable";
  std::string name, value;
  VariableType type = VariableType::Boolean;
  VariableAccess access = VariableAccess::Input;
  static void visit_fields(auto& m, auto&& f) {
    f("name", m.name);
    f("value", m.value);
    f("type", m.type);
    f("access", m.access);
  }
  bool operator==(const PlanVariable&) const = default;
};

// PlanManeuver (552): a maneuver of a plan, by id, with the actions (messages) at its start and end.
struct PlanManeuver {
  static constexpr std::uint16_t kId = 552;
  static constexpr std::string_view kName = "PlanManeuver";
  std::string maneuver_id;
  InlineMessage data;  // a maneuver
  std::vector<Message> start_actions, end_actions;
  static void visit_fields(auto& m, auto&& f) {
    f("maneuver_id", m.maneuver_id);
    f("data", m.data);
    f("start_actions", m.start_actions);
    f("end_actions", m.end_actions);
  }
  bool operator==(const PlanManeuver&) const;
};

// PlanTransition (553): from source_man to dest_man when conditions hold ("ManeuverIsDone").
struct PlanTransition {
  static constexpr std::uint16_t kId = 553;
  static constexpr std::string_view kName = "PlanTransition";
  std::string source_man, dest_man, conditions;
  std::vector<Message> actions;
  static void visit_fields(auto& m, auto&& f) {
    f("source_man", m.source_man);
    f("dest_man", m.dest_man);
    f("conditions", m.conditions);
    f("actions", m.actions);
  }
  bool operator==(const PlanTransition&) const;
};

// PlanSpecification (551).
struct PlanSpecification {
  static constexpr std::uint16_t kId = 551;
  static constexpr std::string_view kName = "PlanSpecification";
  std::string plan_id, description, vnamespace;
  std::vector<PlanVariable> variables;
  std::string start_man_id;
  std::vector<PlanManeuver> maneuvers;
  std::vector<PlanTransition> transitions;
  std::vector<Message> start_actions, end_actions;
  static void visit_fields(auto& m, auto&& f) {
    f("plan_id", m.plan_id);
    f("description", m.description);
    f("vnamespace", m.vnamespace);
    f("variables", m.variables);
    f("start_man_id", m.start_man_id);
    f("maneuvers", m.maneuvers);
    f("transitions", m.transitions);
    f("start_actions", m.start_actions);
    f("end_actions", m.end_actions);
  }
  bool operator==(const PlanSpecification&) const;
};

// PlanControl (559): a request to a vehicle's plan supervisor (type Request) and its reply (Success, Failure with
// the reason in info, InProgress). arg: the PlanSpecification to start or load.
struct PlanControl {
  static constexpr std::uint16_t kId = 559;
  static constexpr std::string_view kName = "PlanControl";
  PlanControlType type = PlanControlType::Request;
  PlanControlOp op = PlanControlOp::Start;
  std::uint16_t request_id = 0;
  std::string plan_id;
  PlanControlFlags flags = PlanControlFlags::None;
  InlineMessage arg;
  std::string info;
  static void visit_fields(auto& m, auto&& f) {
    f("type", m.type);
    f("op", m.op);
    f("request_id", m.request_id);
    f("plan_id", m.plan_id);
    f("flags", m.flags);
    f("arg", m.arg);
    f("info", m.info);
  }
  bool operator==(const PlanControl&) const = default;
};

// PlanControlState (560): the vehicle's plan state, periodically.
struct PlanControlState {
  static constexpr std::uint16_t kId = 560;
  static constexpr std::string_view kName = "PlanControlState";
  PlanState state = PlanState::Blocked;
  std::string plan_id;
  std::int32_t plan_eta = 0;   // s
  float plan_progress = 0.0f;  // %
  std::string man_id;
  std::uint16_t man_type = 0;  // the maneuver's message id
  std::int32_t man_eta = 0;    // s
  PlanOutcome last_outcome = PlanOutcome::None;
  static void visit_fields(auto& m, auto&& f) {
    f("state", m.state);
    f("plan_id", m.plan_id);
    f("plan_eta", m.plan_eta);
    f("plan_progress", m.plan_progress);
    f("man_id", m.man_id);
    f("man_type", m.man_type);
    f("man_eta", m.man_eta);
    f("last_outcome", m.last_outcome);
  }
  bool operator==(const PlanControlState&) const = default;
};

// PlanStatistics (564): what a vehicle computed of a plan (DUNE puts it in the arg of its PlanControl SUCCESS
// reply to a START): TupleLists of durations (s), distances (m), actions and fuel, "name=value;...".
struct PlanStatistics {
  static constexpr std::uint16_t kId = 564;
  static constexpr std::string_view kName = "PlanStatistics";
  std::string plan_id;
  StatisticsType type = StatisticsType::PrePlan;
  PlanProperties properties = PlanProperties::Basic;
  std::string durations, distances, actions, fuel;
  static void visit_fields(auto& m, auto&& f) {
    f("plan_id", m.plan_id);
    f("type", m.type);
    f("properties", m.properties);
    f("durations", m.durations);
    f("distances", m.distances);
    f("actions", m.actions);
    f("fuel", m.fuel);
  }
  bool operator==(const PlanStatistics&) const = default;
};

}  // namespace auvplan::imc
