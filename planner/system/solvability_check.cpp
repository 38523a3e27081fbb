#include "planner/system/solvability_check.hpp"

#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"

namespace auvplan::system {

std::string to_string(SolvabilityCheck::Result result) {
  switch (result) {
    case SolvabilityCheck::Result::Solvable:
      return "solvable";
    case SolvabilityCheck::Result::Unsolvable:
      return "unsolvable";
    case SolvabilityCheck::Result::Undecided:
      return "undecided";
    case SolvabilityCheck::Result::Skipped:
      return "skipped";
  }
  return "?";
}

SolvabilityCheck check_solvable(const generator::GeneratedProblem& g, double limit_s) {
  SolvabilityCheck c;
  c.limit_s = limit_s;
  if (!(limit_s > 0.0)) return c;
  const TaskPlanResult r = plan_task(model::survey_domain(g.options), g.problem, limit_s);
  c.time_s = r.time_s;
  switch (r.status) {
    case TaskPlanResult::Status::Solved:
      c.result = SolvabilityCheck::Result::Solvable;
      c.cost = r.cost;
      c.optimal = r.optimal;
      c.steps = r.steps.size();
      return c;
    case TaskPlanResult::Status::Unsolvable: {
      c.result = SolvabilityCheck::Result::Unsolvable;
      c.reason = r.reason;
      const std::string loss = model::known_loss(model::variant_of(g.options), g.data.require_data_handover);
      if (!loss.empty()) c.reason += "; " + loss;
      return c;
    }
    case TaskPlanResult::Status::Timeout:
    case TaskPlanResult::Status::Invalid:  // a plan the exact validator rejects proves nothing either way
      c.result = SolvabilityCheck::Result::Undecided;
      c.reason = r.reason;
      return c;
  }
  return c;
}

}  // namespace auvplan::system
