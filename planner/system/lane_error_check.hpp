#pragma once
// The lane model's error bounds checked against the vehicle's own error model (issue 15). The lane problem states
// the navigation error as linear growth numbers and the plan closes every lane under them; this check asks the
// error-state model the simulated vehicle's filter carries (generator/path_error.hpp) what the flown path does to
// the same lanes. At sections along each lane it takes the instants the two neighbouring legs image that place
// (a leg with a mid-leg fix may image it twice: the better pass counts), the 3-sigma of the difference of their
// across-track errors, and compares it with the overlap the flown track leaves there (2 r minus the distance across
// between the two tracks); at the outer edges the absolute across-track 3-sigma against the swath beyond the edge;
// at the rectangle's two ends each leg's imaging beyond the end against its along-track 3-sigma there (eq. 4-2).
// It is a second, independent opinion on the linear model's claim, from the vehicle's description, not a proof:
// a 3-sigma bound is a statement of confidence, and the simulator measures what it yields.
#include <cstddef>
#include <string>
#include <vector>

#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::system {

// One place checked: what the swaths leave there and what the error model asks.
struct LaneErrorSection {
  enum class Kind { Lane, Edge, End };
  Kind kind = Kind::Lane;
  std::string where;  // e.g. "lane wp0 -> wp1 / wp3 -> wp2 at along 600.00 m"
  double along_m = 0.0;
  double overlap_m = 0.0;      // lane: 2 r minus the tracks' distance across; edge: swath beyond it; end: imaging
  double three_sigma_m = 0.0;  // of the relative (lane) or absolute (edge: across, end: along) error
};

struct LaneErrorCheck {
  bool applicable = false;
  std::string not_applicable;  // why not (a decomposed area, no leg surveyed)
  bool holds = false;
  std::size_t sections_checked = 0;  // lane, edge and end sections compared
  std::size_t fixes = 0;             // GPS readings fused along the path
  double least_margin_m = 0.0;       // the least (overlap - 3-sigma) over all sections
  std::string least_margin_at;       // where, e.g. "lane wp2 -> wp3 / wp5 -> wp4 at along 600.0 m: ..."
  std::size_t violations = 0;        // sections where the 3-sigma exceeds the overlap
  double largest_lane_three_sigma_m = 0.0;
  std::vector<LaneErrorSection> sections;
};

// `sections` along the rectangle per lane, evenly from end to end (>= 2). The lanes are between the path's surveyed
// lines ordered across the rectangle of `layout` (any plan over it: the lane model's, or the thesis model's with its
// legs re-spaced); a decomposed area is not applicable.
LaneErrorCheck check_lane_errors(const generator::Mission& mission, const generator::SurveyLayout& layout,
                                 const generator::Path& path, int sections = 9);

}  // namespace auvplan::system
