#include "planner/heuristic.hpp"

#include <algorithm>

#include "model/error.hpp"
#include "planner/goal_rate_heuristic.hpp"
#include "planner/operator_counting.hpp"
#include "planner/relaxation_heuristic.hpp"

namespace auvplan::planner {

std::unique_ptr<Heuristic> make_heuristic(std::string_view name, const CompiledTask& task, const Interrupt& interrupt) {
  using Kind = RelaxationHeuristic::Kind;
  auto relaxation = [&](Kind kind, double offset) {
    return std::make_unique<RelaxationHeuristic>(task, kind, offset, interrupt);
  };
  if (name == "blind") return std::make_unique<BlindHeuristic>();
  if (name == "goalrate") return std::make_unique<GoalRateHeuristic>(task);
  if (name == "hmax") return relaxation(Kind::Max, 0.0);
  if (name == "hadd") return relaxation(Kind::Add, 0.0);
  if (name == "hmrp") return relaxation(Kind::RelaxedPlan, 0.0);
  if (name == "hadd1") return relaxation(Kind::Add, 1.0);
  if (name == "hmrp1") return relaxation(Kind::RelaxedPlan, 1.0);
  if (name == "oc") return std::make_unique<OperatorCountingHeuristic>(task, interrupt);
  std::string known;
  for (const auto& n : heuristic_names()) known += " " + n;
  throw model::InputError("unknown heuristic '" + std::string(name) + "' (known:" + known + ")");
}

bool heuristic_admissible(std::string_view name) {
  if (name == "blind" || name == "hmax" || name == "oc" || name == "goalrate") return true;
  const auto names = heuristic_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return false;
  std::string known;
  for (const auto& n : names) known += " " + n;
  throw model::InputError("unknown heuristic '" + std::string(name) + "' (known:" + known + ")");
}

std::vector<std::string> heuristic_names() {
  return {"blind", "hmax", "hadd", "hmrp", "hadd1", "hmrp1", "oc", "goalrate"};
}

}  // namespace auvplan::planner
