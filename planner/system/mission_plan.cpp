#include "planner/system/mission_plan.hpp"

#include <map>

#include "model/error.hpp"

namespace auvplan::system {

std::string to_string(MoveKind kind) {
  switch (kind) {
    case MoveKind::Transit: return "transit";
    case MoveKind::Gps: return "transit_gps";
    case MoveKind::Revisit: return "transit_revisit";
    case MoveKind::Comm: return "transit_comm";
  }
  return "?";
}

bool reduces_uncertainty(MoveKind kind) { return kind == MoveKind::Gps || kind == MoveKind::Revisit; }

MissionPlan to_mission_plan(const std::vector<verify::PlanStep>& steps, const generator::SurveyLayout& layout) {
  MissionPlan plan;
  std::map<std::string, int> leg_index;  // layout leg index -> plan leg index
  const auto leg_of = [&](const std::string& waypoint, const verify::PlanStep& step) {
    for (std::size_t i = 0; i < layout.legs.size(); ++i) {
      const generator::Leg& l = layout.legs[i];
      if (l.a == waypoint || l.b == waypoint) {
        auto [it, added] = leg_index.emplace(l.a, static_cast<int>(plan.leg_across.size()));
        if (added) {
          plan.leg_across.push_back(l.across_m);
          plan.layout_leg.push_back(static_cast<int>(i));
        }
        return std::make_pair(it->second, l.a == waypoint);
      }
    }
    throw model::InputError("plan step " + step.to_string() + ": " + waypoint + " is not the end of a survey leg");
  };
  bool expect_move = true;
  for (const verify::PlanStep& s : steps) {
    if (s.action == "survey") {
      if (expect_move || s.arguments.size() != 2 || plan.visits.empty())
        throw model::InputError("plan step " + s.to_string() + ": a survey must follow a move");
      Visit& v = plan.visits.back();
      const auto [leg, at_a] = leg_of(s.arguments[0], s);
      if (leg != v.leg || at_a != v.forward)
        throw model::InputError("plan step " + s.to_string() + ": the survey does not start where the move ended");
      v.surveyed = true;
      expect_move = true;
      continue;
    }
    Visit v;
    if (s.action == "transit") v.move = MoveKind::Transit;
    else if (s.action == "transit_gps") v.move = MoveKind::Gps;
    else if (s.action == "transit_revisit") v.move = MoveKind::Revisit;
    else if (s.action == "transit_comm") v.move = MoveKind::Comm;
    else throw model::InputError("plan step " + s.to_string() + ": not an action of the survey domain");
    const std::size_t arity = v.move == MoveKind::Revisit || v.move == MoveKind::Comm ? 3 : 2;
    if (!expect_move || s.arguments.size() != arity)
      throw model::InputError("plan step " + s.to_string() + ": a move must follow a survey");
    if (arity == 3) v.via = s.arguments[2];
    const auto [leg, at_a] = leg_of(s.arguments[1], s);
    v.leg = leg;
    v.forward = at_a;
    v.surveyed = false;
    plan.visits.push_back(v);
    expect_move = false;
  }
  return plan;
}

MissionPlan concatenate(const MissionPlan& head, const MissionPlan& tail) {
  MissionPlan out = head;
  const int offset = static_cast<int>(head.leg_across.size());
  out.leg_across.insert(out.leg_across.end(), tail.leg_across.begin(), tail.leg_across.end());
  // The two plans' layouts differ (a sub-problem's legs are its own): the combined legs have no one layout.
  out.layout_leg.assign(out.leg_across.size(), -1);
  for (Visit v : tail.visits) {
    v.leg += offset;
    out.visits.push_back(v);
  }
  return out;
}

PlanCounts count(const MissionPlan& plan) {
  PlanCounts c;
  for (const Visit& v : plan.visits) {
    if (v.surveyed) ++c.legs;
    switch (v.move) {
      case MoveKind::Transit: ++c.transits; break;
      case MoveKind::Gps: ++c.gps_fixes; break;
      case MoveKind::Revisit: ++c.revisits; break;
      case MoveKind::Comm: ++c.comms; break;
    }
  }
  return c;
}

}  // namespace auvplan::system
