#pragma once
// The vehicle limits a plan was checked against, as the JSON `plan` writes beside the plan (vehicle_limits.json) and
// `dispatch` reads back, so the plan is checked again against the same limits before it is sent:
// {"max_depth_m": 30, "home": {"lat_deg": 41.185, "lon_deg": -8.7062, "max_distance_m": 3000}} (home optional).
#include <string>

#include <nlohmann/json.hpp>

#include "generator/imc/plan_check.hpp"

namespace auvplan::imc {

nlohmann::json limits_to_json(const PlanLimits& limits);
// model::InputError naming `source` and the JSON pointer of a missing or bad value.
PlanLimits limits_from_json(const nlohmann::json& json, const std::string& source);

// The issues as one line each, "where: what".
std::string issues_text(const std::vector<PlanIssue>& issues);

}  // namespace auvplan::imc
