#pragma once
// The files the plan command writes (docs/system.md, "Outputs"): PDDL, the IPC plan, the dispatcher's actions, the
// summary JSON.
#include <string>

#include <nlohmann/json.hpp>

#include "planner/system/planning_system.hpp"

namespace auvplan::system {

// The plan in IPC format: "0.000: (transit start wp0) [47.220]" per step, times from the validator's states
// (Realisation::step_end_times_s).
std::string ipc_plan_text(const Realisation& r);

// The command's --json summary (issue 5 item 5), without "outputs".
nlohmann::json summary_json(const SystemResult& result);

}  // namespace auvplan::system
