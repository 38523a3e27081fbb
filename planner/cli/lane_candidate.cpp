#include "planner/cli/lane_candidate.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"
#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::cli {

const char* const kLanePlanBasis =
    "a plan of the lane model (model/survey_lanes.hpp): validated against its problem by the exact validator, every "
    "lane closed under the neighbour-relative 3-sigma, the problem's overlaps measured against its layout; the "
    "domain's invariants proven (proofs/survey_lanes), its optimality claim checked by the certificate checker where "
    "the search made one";

namespace {

// Why no layout has a plan: proven for every layout tried, or some stopped by the time limit.
std::string no_plan_reason(const system::LanePlan& plan) {
  std::size_t unsolvable = 0, stopped = 0;
  int fewest = 0, most = 0;
  for (const system::LaneLayoutTried& t : plan.tried) {
    unsolvable += t.status == system::TaskPlanResult::Status::Unsolvable;
    stopped += t.status == system::TaskPlanResult::Status::Timeout;
    fewest = fewest == 0 ? t.legs : std::min(fewest, t.legs);
    most = std::max(most, t.legs);
  }
  const std::string tried = std::to_string(plan.tried.size()) + " layouts of " + std::to_string(fewest) + "-" +
                            std::to_string(most) + " legs tried";
  if (stopped == 0 && unsolvable == plan.tried.size())
    return "no layout of the lane model has a plan: the " + tried + " are proven unsolvable by the search";
  return "no layout of the lane model has a plan within its planning time (" + tried + ", " + std::to_string(stopped) +
         " stopped by the time limit)";
}

}  // namespace

std::optional<system::LanePlan> add_lane_candidate(const generator::Mission& mission, double time_limit_s,
                                                   std::vector<CertifiedPath>& certified,
                                                   std::vector<CandidateNotApplicable>& not_applicable) {
  const std::string name = "lane_plan";
  try {
    system::LanePlan plan = system::plan_lanes(mission, time_limit_s);
    if (!plan.solved) {
      not_applicable.push_back({name, no_plan_reason(plan)});
      return std::nullopt;
    }
    if (!plan.geometry.holds) {  // a generator error: the problem's overlaps are not the layout's
      not_applicable.push_back(
          {name, "the lane problem's overlaps do not hold against its layout: " + plan.geometry.first_violation});
      return std::nullopt;
    }
    certified.push_back({name, plan.path.path, kLanePlanBasis});
    return plan;
  } catch (const model::InputError& e) {
    not_applicable.push_back({name, std::string("the lane model does not cover the mission: ") + e.what()});
    return std::nullopt;
  }
}

namespace {

std::string step_text(const generator::PlanStep& s) {
  std::string text = "(" + s.schema;
  for (const std::string& a : s.arguments) text += " " + a;
  return text + ")";
}

}  // namespace

nlohmann::json lane_geometry_json(const system::LaneGeometryCheck& c) {
  return {{"holds", c.holds},
          {"overlaps_checked", c.overlaps_checked},
          {"least_margin_m", c.least_margin_m},
          {"first_violation", c.first_violation},
          {"method",
           "each stated lane_overlap_* / lane_edge_* against the overlap measured from the layout's waypoints "
           "(planner/system/lane_geometry_check.hpp)"}};
}

nlohmann::json lane_error_json(const system::LaneErrorCheck& c) {
  if (!c.applicable) return {{"applicable", false}, {"why", c.not_applicable}};
  return {{"applicable", true},
          {"holds", c.holds},
          {"sections_checked", c.sections_checked},
          {"violations", c.violations},
          {"least_margin_m", c.least_margin_m},
          {"least_margin_at", c.least_margin_at},
          {"largest_lane_three_sigma_m", c.largest_lane_three_sigma_m},
          {"gps_readings", c.fixes},
          {"method",
           "the flown path's lanes, edges and ends under the vehicle's error-state model (the simulated filter's), "
           "neighbours' errors jointly: a second opinion on the growth numbers, not part of the certificate "
           "(planner/system/lane_error_check.hpp)"}};
}

std::string lane_error_text(const system::LaneErrorCheck& c) {
  if (!c.applicable) return "not applicable (" + c.not_applicable + ")";
  char margin[64];
  std::snprintf(margin, sizeof margin, "%.2f m", c.least_margin_m);
  return (c.holds
              ? "holds at all " + std::to_string(c.sections_checked) + " places"
              : "FAILS at " + std::to_string(c.violations) + " of " + std::to_string(c.sections_checked) + " places") +
         "; least margin " + margin + " (" + c.least_margin_at + ")";
}

nlohmann::json lane_plan_json(const system::LanePlan& l) {
  nlohmann::json tried = nlohmann::json::array();
  for (const system::LaneLayoutTried& t : l.tried) {
    tried.push_back(
        {{"split", t.layout.split == generator::LaneLayoutOptions::Split::Joined ? "joined" : "parallel"},
         {"legs", t.legs},
         {"legs_along",
          t.legs_along == generator::GeneratorParameters::LegsAlong::LongestEdge ? "longest_edge" : "shortest_edge"},
         {"mid_leg_fixes", t.layout.mid_leg_fixes},
         {"status", system::to_string(t.status)},
         {"cost", t.cost},
         {"optimal", t.optimal},
         {"certificate", t.certificate},
         {"time_s", t.time_s}});
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const generator::PlanStep& s : l.steps) steps.push_back(step_text(s));
  return {{"solved", true},
          {"cost", l.cost},
          {"validated", true},
          {"chosen", l.chosen},
          {"legs", l.problem.data.legs.size()},
          {"fixes_mid_leg", l.fixes_mid_leg},
          {"fixes_in_turns", l.fixes_in_turns},
          {"revisits", l.revisits},
          {"lane_geometry", lane_geometry_json(l.geometry)},
          {"error_model_check", lane_error_json(l.error_model)},
          {"path_duration_s", l.path.path.duration_s()},
          {"layouts", tried},
          {"plan", steps}};
}

LanePlanFiles lane_plan_files(const system::LanePlan& l) {
  LanePlanFiles files;
  const model::Domain domain = model::survey_domain(l.problem.options);
  files.domain = model::write_domain(domain);
  files.problem = model::write_problem(l.problem.problem, domain);
  std::string body;
  for (const generator::PlanStep& s : l.steps) body += step_text(s) + "\n";
  // The text written is the text validated: the three files parsed back, not the structures in memory.
  const model::Domain read = model::read_domain(files.domain, "selected_domain.pddl");
  verify::ValidationOptions options;
  options.keep_trace = false;
  const verify::ValidationResult v =
      verify::validate(read, model::read_problem(files.problem, read, "selected_problem.pddl"),
                       verify::parse_plan(body, "selected_plan.pddl"), options);
  files.valid = v.valid;
  files.validation = v.summary();
  files.plan = "; lane-model plan for problem " + l.problem.problem.name + " (" + files.validation + ")\n" + body;
  return files;
}

}  // namespace auvplan::cli
