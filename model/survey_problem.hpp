#pragma once
// Survey problems for the survey domain (model/survey_domain.hpp), from plain data: what the Problem Generator
// computes (generator/) and what benchmarks and tests write by hand. Names of predicates and functions live only in
// the domain definition and here.
#include <optional>
#include <string>
#include <vector>

#include "model/number.hpp"
#include "model/problem.hpp"
#include "model/survey_domain.hpp"

namespace auvplan::model {

struct SurveyProblemData {
  std::string name = "survey_task";
  std::string start = "start";         // the waypoint the vehicle starts at (also listed in `waypoints`)
  std::vector<std::string> waypoints;  // every waypoint object, "start" included
  std::vector<std::string> areas;      // revisit and communication areas

  Number sonar_range = Number::from_integer(100);
  Number survey_speed = Number::parse("1.2");
  Number area_width;
  Number leg_length;
  Number uncertainty_survey;
  Number survey_data = Number::from_integer(0);
  Number data_threshold = Number::from_integer(1000000);
  Number initial_uncertainty = Number::from_integer(0);
  Number max_uncertainty = Number::from_integer(1000000);  // the horizon's cap (survey_domain.hpp); default: none

  // The lane model (options.lanes, model/survey_lanes.hpp): a leg's overlap with the leg before it [m], and
  // its mid-leg fix if it allows one.
  struct LaneLeg {
    Number overlap_start, overlap_mid, overlap_end;
    bool fix_mid = false;
    Number fix_mid_time_s, fix_mid_uncertainty_m;
    Number fix_mid_slope = Number::from_integer(1);
  };
  struct Leg {  // a survey leg, flyable in both directions; with lanes only from a to b
    std::string a, b;
    // With SurveyDomainOptions::per_leg: the leg's own length and growth, written for both directions (and each
    // end's (uncertainty_survey_from ?wp), the largest growth of its legs); when absent, leg_length and
    // uncertainty_survey above (which the domain without per_leg reads for every leg).
    std::optional<Number> length_m = std::nullopt, uncertainty_m = std::nullopt;
    LaneLeg lane{};
  };
  struct LaneEdge {  // the last leg's outer swath beyond the far edge, at its start, middle and end [m]
    Number start, mid, end;
  };
  LaneEdge lane_far_edge{};
  struct Move {  // a transit or GPS transit from -> to
    std::string from, to;
    Number time_s, uncertainty_m;
    Number lane_slope = Number::from_integer(1);  // lanes, GPS transits: the reset's slope (survey_lanes.hpp)
  };
  struct MoveVia {  // a revisit or communication transit from -> to via an area
    std::string from, to, via;
    Number time_s, uncertainty_m;
    Number lane_slope = Number::from_integer(1);  // lanes, revisits: the reset's slope
  };
  struct AreaValue {
    std::string area;
    Number value;
  };
  std::vector<Leg> legs;
  std::vector<Move> transits;
  std::vector<Move> gps_transits;
  std::vector<MoveVia> revisits;
  std::vector<MoveVia> comms;
  std::vector<AreaValue> bit_rates;   // byte/s per communication area
  std::vector<AreaValue> comm_radii;  // m per communication area (used with comm_guard)
  bool require_data_handover = true;  // goal (<= (total_data) 0), as in the thesis
  // Issue 16 (cells): every leg is needed for its own cell (the width sum alone let a plan skip a wide cell's legs
  // while narrow cells' legs credited more than their width): the goal adds (not (has_survey ?wp)) at every leg
  // end. Only with options.has_survey() and without lanes (whose goal already names every leg).
  bool require_every_leg = false;
};

// The problem in the domain's vocabulary: init facts, numeric values, goal (>= total_width area_width) and
// (<= total_data 0), metric minimize total_time. With options.has_survey() every leg end gets (has_survey ?wp), and
// with require_every_leg the goal asks for (not (has_survey ?wp)) at each.
Problem survey_problem(const SurveyProblemData& data, const SurveyDomainOptions& options = {});

}  // namespace auvplan::model
