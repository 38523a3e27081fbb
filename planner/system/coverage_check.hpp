#pragma once
// Geometric coverage check of a realised plan: does the union of the legs' uncertainty-shrunk swaths contain the
// survey polygon, or the mission's real region (every area minus its holes minus the no-go zones grown by their
// clearance, generator/area_decomposition.hpp)? Computed exactly with CGAL's Boolean set operations behind the
// generator's region interface (area_region.cpp, exact predicates and constructions kernel). The shrunk swath of a
// surveyed leg is the rectangle of the credited band r - u across, centred on the leg, and the rectangle's full length
// l along (the run-in and run-out of u compensate the along-track uncertainty, figure 3-1).
#include <optional>
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "generator/path.hpp"
#include "planner/system/full_model.hpp"

namespace auvplan::system {

struct CoverageCheck {
  double area_m2 = 0.0;
  double uncovered_m2 = 0.0;
  bool covered = false;                     // uncovered area below 1e-6 m^2 (rounding of the inputs only)
  std::vector<generator::Polygon2> swaths;  // the shrunk swaths, for drawings
};

CoverageCheck check_coverage(const generator::Polygon2& area, const Realisation& realisation);
CoverageCheck check_coverage(const generator::Mission& mission, const Realisation& realisation);

// Whether a planned path keeps out of the mission's no-go zones grown by their clearance (generator/no_go_check.hpp:
// strictly inside a grown zone is a violation, its boundary is not), sampled every `step_m` along every segment.
struct NoGoPathCheck {
  std::size_t zones = 0;    // pieces of the grown zones
  std::size_t samples = 0;  // path samples checked
  bool clear = true;
  struct Inside {
    std::size_t segment = 0;
    std::string action;
    generator::Point2 position;
  };
  std::optional<Inside> first_inside;  // the first sample inside a grown zone
};

NoGoPathCheck check_no_go(const generator::Mission& mission, const generator::Path& path, double step_m = 1.0);

}  // namespace auvplan::system
