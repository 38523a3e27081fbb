#pragma once
// The lane model's geometric numbers checked against the layout they describe (issue 15). The Problem Generator
// states each leg's across-track overlap with the leg before it (the near edge for the first) at the leg's start,
// middle and end (lane_overlap_*), and the last leg's swath beyond the far edge (lane_edge_*), from its arithmetic of
// sharing the spare swath, rounded down. This check measures the same overlaps from the waypoints the layout writes,
// in the rectangle's frame: the swaths are the legs' lines widened by the sonar range on each side, so the overlap of
// two neighbours at an along-track position is 2 r minus the distance across between their lines there, and an edge's
// is r minus the distance from the line to the edge. Every stated value must be at most the measured one, and every
// leg must run the rectangle's full length (its ends at along 0 and L), or the lanes' ends would not be the area's.
// With the exact validator's verdict on the plan (each lane closed under the stated overlaps), this is what makes the
// lane plan's coverage a statement about the area and not only about the problem's numbers.
#include <cstddef>
#include <string>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"

namespace auvplan::system {

struct LaneGeometryCheck {
  bool holds = false;
  std::size_t overlaps_checked = 0;  // stated values compared with the measured ones
  double least_margin_m = 0.0;       // the least measured - stated
  std::string first_violation;       // e.g. "leg wp3 -> wp2: overlap at its start 9.98 m measured < 10.00 m stated"
};

LaneGeometryCheck check_lane_geometry(const generator::Mission& mission, const generator::GeneratedProblem& problem);

}  // namespace auvplan::system
