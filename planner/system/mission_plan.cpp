#include "planner/system/mission_plan.hpp"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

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

namespace {

std::vector<verify::PlanStep> as_steps(const std::vector<std::pair<std::string, std::string>>& legs) {
  std::vector<verify::PlanStep> steps;
  std::string at = "start";
  for (const auto& [entry, exit] : legs) {
    for (const auto& [action, from, to] : {std::tuple{"transit", at, entry}, std::tuple{"survey", entry, exit}}) {
      verify::PlanStep step;
      step.action = action;
      step.arguments = {from, to};
      step.line = static_cast<int>(steps.size()) + 1;
      steps.push_back(std::move(step));
    }
    at = exit;
  }
  return steps;
}

// The depth-first search of every_leg_steps over waypoint indices.
class EveryLeg {
 public:
  enum class Order { Layout, Fewest, FewestShortest, Shortest };

  explicit EveryLeg(const generator::SurveyLayout& layout) : layout_(layout) {
    const std::size_t n = layout.waypoints.size();
    leg_.assign(n, -1);
    other_.assign(n, 0);
    lawnmower_entry_.assign(n, false);
    out_.resize(n);
    in_.resize(n);
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < n; ++i) index[layout.waypoints[i].name] = i;
    for (std::size_t k = 0; k < layout.legs.size(); ++k) {
      const auto a = index.find(layout.legs[k].a), b = index.find(layout.legs[k].b);
      if (a == index.end() || b == index.end()) continue;
      leg_[a->second] = leg_[b->second] = static_cast<int>(k);
      other_[a->second] = b->second;
      other_[b->second] = a->second;
      lawnmower_entry_[k % 2 == 0 ? a->second : b->second] = true;
    }
    for (const generator::Move& m : layout.transits) {
      const auto from = index.find(m.from), to = index.find(m.to);
      if (from == index.end() || to == index.end() || leg_[to->second] < 0) continue;
      out_[from->second].push_back({to->second, m.time_s});
      in_[to->second].push_back(from->second);
    }
    const auto s = index.find("start");
    start_ = s == index.end() ? n : s->second;
  }

  // The legs' (entry, exit) in the order flown, or empty.
  std::vector<std::pair<std::string, std::string>> find(Order order, std::size_t node_limit) {
    order_ = order;
    node_limit_ = node_limit;
    nodes_ = 0;
    surveyed_.assign(layout_.legs.size(), false);
    path_.clear();
    std::vector<std::pair<std::string, std::string>> legs;
    if (start_ >= leg_.size() || layout_.legs.empty() || !search(start_)) return legs;
    for (std::size_t entry : path_)
      legs.emplace_back(layout_.waypoints[entry].name, layout_.waypoints[other_[entry]].name);
    return legs;
  }

 private:
  struct Edge {
    std::size_t to;
    double time_s;
  };
  bool open(std::size_t w) const { return leg_[w] >= 0 && !surveyed_[static_cast<std::size_t>(leg_[w])]; }
  // Every leg not yet surveyed still has a transit into one of its ends from `at` or from another open leg's end.
  bool enterable(std::size_t at) const {
    for (std::size_t w = 0; w < leg_.size(); ++w) {
      if (!open(w) || other_[w] < w) continue;  // each open leg once, at its lower-numbered end
      bool ok = false;
      for (std::size_t e : {w, other_[w]}) {
        for (std::size_t f : in_[e]) {
          if (f == at || (open(f) && leg_[f] != leg_[w])) {
            ok = true;
            break;
          }
        }
        if (ok) break;
      }
      if (!ok) return false;
    }
    return true;
  }
  bool search(std::size_t at) {
    if (path_.size() == layout_.legs.size()) return true;
    if (++nodes_ > node_limit_) return false;
    struct Candidate {
      double key1, key2, key3;
      std::size_t entry;
    };
    std::vector<Candidate> candidates;
    for (const Edge& e : out_[at]) {
      if (!open(e.to)) continue;
      const int k = leg_[e.to];
      double onward = 0.0;
      for (const Edge& f : out_[other_[e.to]]) onward += open(f.to) && leg_[f.to] != k ? 1.0 : 0.0;
      const double lawn = lawnmower_entry_[e.to] ? 0.0 : 1.0;
      switch (order_) {
        case Order::Layout:
          candidates.push_back({static_cast<double>(k), lawn, 0.0, e.to});
          break;
        case Order::Fewest:
          candidates.push_back({onward, static_cast<double>(k), lawn, e.to});
          break;
        case Order::FewestShortest:
          candidates.push_back({onward, e.time_s, 0.0, e.to});
          break;
        case Order::Shortest:
          candidates.push_back({e.time_s, 0.0, 0.0, e.to});
          break;
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return std::tie(x.key1, x.key2, x.key3) < std::tie(y.key1, y.key2, y.key3);
    });
    for (const Candidate& c : candidates) {
      const auto k = static_cast<std::size_t>(leg_[c.entry]);
      surveyed_[k] = true;
      path_.push_back(c.entry);
      if (enterable(other_[c.entry]) && search(other_[c.entry])) return true;
      surveyed_[k] = false;
      path_.pop_back();
      if (nodes_ > node_limit_) return false;
    }
    return false;
  }

  const generator::SurveyLayout& layout_;
  std::vector<int> leg_;               // per waypoint: its leg, -1 for "start"
  std::vector<std::size_t> other_;     // per leg end: the leg's other end
  std::vector<bool> lawnmower_entry_;  // per leg end: where the no-fix lawnmower enters its leg
  std::vector<std::vector<Edge>> out_;
  std::vector<std::vector<std::size_t>> in_;
  std::size_t start_ = 0;
  Order order_ = Order::Layout;
  std::size_t node_limit_ = 0, nodes_ = 0;
  std::vector<bool> surveyed_;
  std::vector<std::size_t> path_;  // the entries flown
};

}  // namespace

std::vector<verify::PlanStep> every_leg_steps(const generator::SurveyLayout& layout, std::size_t node_limit) {
  EveryLeg search(layout);
  for (EveryLeg::Order order :
       {EveryLeg::Order::Layout, EveryLeg::Order::Fewest, EveryLeg::Order::FewestShortest, EveryLeg::Order::Shortest}) {
    const auto legs = search.find(order, node_limit);
    if (!legs.empty()) return as_steps(legs);
  }
  return {};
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
