#pragma once
// Plans DUNE refuses at start (../shared/dune/README.md), each made from a good plan by one change. imc_tool sent
// them to DUNE (tests/generator/imc/data/README.md) and codec_dune_test checks that auvplan's own checks refuse them too.
#include <string>
#include <utility>
#include <vector>

#include "generator/imc/message.hpp"

namespace auvplan::imc::testing {

inline std::vector<std::pair<std::string, PlanSpecification>> refused_plans(const PlanSpecification& good) {
  std::vector<std::pair<std::string, PlanSpecification>> out;
  const auto variant = [&](const std::string& name) -> PlanSpecification& {
    out.emplace_back(name, good);
    out.back().second.plan_id = good.plan_id + "_" + name;
    return out.back().second;
  };
  PlanSpecification& none = variant("no_maneuvers");
  none.maneuvers.clear();
  none.transitions.clear();
  none.start_man_id.clear();
  variant("bad_start").start_man_id = "99";
  variant("duplicate_id").maneuvers.at(1).maneuver_id = "1";
  PlanSpecification& orphan = variant("no_incoming");
  orphan.transitions.erase(orphan.transitions.begin());
  PlanSpecification& deep = variant("too_deep");
  FollowPath f = *deep.maneuvers.at(1).data->get_if<FollowPath>();
  f.z = 200.0f;
  deep.maneuvers.at(1).data = Message(f);
  return out;
}

}  // namespace auvplan::imc::testing
