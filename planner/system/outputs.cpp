#include "planner/system/outputs.hpp"

#include <cstdio>
#include <map>

namespace auvplan::system {

std::string ipc_plan_text(const Realisation& r) {
  std::string out = "; plan for problem " + r.problem.name + " (" +
                    (r.validation ? r.validation->summary() : std::string("not validated")) + ")\n";
  const auto time_at = [&](std::size_t i) { return i < r.step_end_times_s.size() ? r.step_end_times_s[i] : 0.0; };
  char buffer[64];
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const double t0 = time_at(i), t1 = time_at(i + 1);
    std::snprintf(buffer, sizeof buffer, "%.3f: ", t0);
    out += buffer + r.steps[i].to_string();
    std::snprintf(buffer, sizeof buffer, " [%.3f]\n", t1 - t0);
    out += buffer;
  }
  return out;
}

nlohmann::json summary_json(const SystemResult& result) {
  nlohmann::json j;
  j["status"] = result.status == SystemResult::Status::Planned ? "planned" : "infeasible";
  if (result.status != SystemResult::Status::Planned) {
    j["explanation"] = result.explanation;
    j["planning_time_s"] = result.planning_time_s;
    return j;
  }
  const Realisation& r = *result.final;
  const auto t = operation_time_s(r);
  j["operation_time_s"] = t ? nlohmann::json(*t) : nlohmann::json(nullptr);
  const PlanCounts c = count(result.plan);
  j["legs"] = c.legs;
  std::map<std::string, int> actions;
  for (const verify::PlanStep& s : r.steps) ++actions[s.action];
  j["actions"] = actions;
  j["planning_time_s"] = result.planning_time_s;
  j["iterations"] = result.iterations;
  j["valid"] = r.validation && r.validation->valid;
  return j;
}

}  // namespace auvplan::system
